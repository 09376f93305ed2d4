// Bottom-up hierarchical face clustering (paper §3): every face starts as a cluster; the
// adjacent pair with the cheapest merge cost (eq. 1) is merged until no merge is possible, and
// every merge is recorded in the merge tree.
#pragma once

#include "primseg/mesh.h"
#include "primseg/segment.h"
#include "primseg/status.h"

namespace primseg {

struct ClusteringOptions {
  PrimitiveTypeMask allowedTypes = kAllPrimitiveTypes;
  bool boundarySmoothness = true;
};

/// Builds the full merge tree of `mesh` (down to one cluster per connected component where the
/// allowed types permit). `progress` is called every percent of the merges; returning false
/// cancels with kCancelled. The tree's automaticClusterCount is left for the caller.
Expected<MergeTree> buildMergeTree(const Mesh& mesh, const ClusteringOptions& options,
                                   const ProgressCallback& progress);

}  // namespace primseg
