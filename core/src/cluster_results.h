// From face labels to the reported clusters: moment fit of each cluster's primitive, final
// nonlinear refit on true distances, and the true RMS / max distances the user sees.
#pragma once

#include <cstdint>
#include <vector>

#include "cluster_stats.h"
#include "primseg/segment.h"

namespace primseg {

/// Moment-based fit of each cluster with its recorded type (normalized frame). Falls back to
/// the best allowed type when that type cannot fit the cluster as labelled.
std::vector<Primitive> fitClusterPrimitives(const Mesh& mesh, const NormalizedFrame& frame,
                                            const std::vector<uint32_t>& faceLabels,
                                            const std::vector<PrimitiveType>& clusterTypes,
                                            PrimitiveTypeMask allowedTypes);

/// Refits every primitive on its cluster's vertices, converts to model units and measures
/// rms / max distance, per-vertex error, areas, axial extents and boundary length.
Segmentation finishSegmentation(const Mesh& mesh, const NormalizedFrame& frame,
                                std::vector<uint32_t> faceLabels,
                                const std::vector<Primitive>& normalizedPrimitives);

}  // namespace primseg
