// Post-pass on a cut of the merge tree: faces on a cluster boundary move to the neighbouring
// cluster whose primitive fits them clearly better; then every cluster is made connected again.
#pragma once

#include <cstdint>
#include <vector>

#include "cluster_stats.h"
#include "primseg/mesh.h"
#include "primseg/primitive.h"

namespace primseg {

/// `primitives` are in the normalized frame, one per label. Keeps the number of clusters.
/// Returns whether any face changed cluster.
bool refineBoundaries(const Mesh& mesh, const NormalizedFrame& frame,
                      const std::vector<Primitive>& primitives, std::vector<uint32_t>& labels);

/// Reassigns every piece of a cluster but its largest to the neighbouring cluster it shares
/// most edges with, so each cluster is one connected region (paper §3: R_i are connected).
void makeClustersConnected(const Mesh& mesh, size_t clusterCount, std::vector<uint32_t>& labels);

}  // namespace primseg
