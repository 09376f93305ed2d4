// From face labels to the reported clusters: moment fit of each cluster's primitive, final
// nonlinear refit on true distances, and the true RMS / max distances the user sees.
#pragma once

#include <cstdint>
#include <vector>

#include "cluster_stats.h"
#include "primseg/segment.h"

namespace primseg {

/// Moment-based fits of one final cluster (normalized frame): the primitive of the type the
/// merge tree recorded for it, and the valid fits of the other allowed types.
struct ClusterFits {
  Primitive recorded;
  std::vector<Primitive> alternatives;
};

/// Moment-based fit of each cluster with its recorded type (falling back to the best allowed
/// type when that type cannot fit the cluster as labelled), plus the alternatives.
/// With `previous` and `changed` (one flag per cluster), only the changed clusters are fitted
/// again; the others keep their previous fits.
std::vector<ClusterFits> fitClusterPrimitives(const Mesh& mesh, const NormalizedFrame& frame,
                                              const std::vector<uint32_t>& faceLabels,
                                              const std::vector<PrimitiveType>& clusterTypes,
                                              PrimitiveTypeMask allowedTypes,
                                              const std::vector<ClusterFits>* previous = nullptr,
                                              const std::vector<uint8_t>* changed = nullptr);

/// Refits every primitive on its cluster's vertices (true distances), settles the type of each
/// cluster on those distances, converts to model units and measures rms / max distance,
/// per-vertex error, areas, axial extents and boundary length.
Segmentation finishSegmentation(const Mesh& mesh, const NormalizedFrame& frame,
                                std::vector<uint32_t> faceLabels,
                                const std::vector<ClusterFits>& fits);

}  // namespace primseg
