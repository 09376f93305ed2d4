// Cutting the merge tree at a cluster count: a replay of its first merges (union-find), so
// another count never re-runs the clustering.
#pragma once

#include <cstdint>
#include <vector>

#include "primseg/segment.h"

namespace primseg {

struct TreeCut {
  uint32_t clusterCount = 0;
  std::vector<uint32_t> faceLabels;         // 0..clusterCount-1, numbered by first face
  std::vector<PrimitiveType> clusterTypes;  // type chosen by the merge that made each cluster
};

/// `clusterCount` is clamped to [tree.minClusterCount(), tree.faceCount].
TreeCut cutTree(const MergeTree& tree, uint32_t clusterCount);

}  // namespace primseg
