#include "merge_tree_cut.h"

#include <algorithm>
#include <numeric>

namespace primseg {
namespace {

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

}  // namespace

TreeCut cutTree(const MergeTree& tree, uint32_t clusterCount) {
  const uint32_t faceCount = tree.faceCount;
  clusterCount = std::max(tree.minClusterCount(), std::min(clusterCount, faceCount));
  const uint32_t mergesToReplay = faceCount - clusterCount;

  std::vector<uint32_t> parent(faceCount);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<uint32_t> representative(faceCount + mergesToReplay);  // node -> a face in it
  std::iota(representative.begin(), representative.begin() + faceCount, 0u);
  std::vector<PrimitiveType> typeOfRoot(faceCount, PrimitiveType::kPlane);
  for (uint32_t i = 0; i < mergesToReplay; ++i) {
    const MergeStep& step = tree.steps[i];
    const uint32_t left = findRoot(parent, representative[step.left]);
    const uint32_t right = findRoot(parent, representative[step.right]);
    const uint32_t root = std::min(left, right);
    parent[std::max(left, right)] = root;
    typeOfRoot[root] = step.type;
    representative[faceCount + i] = root;
  }

  TreeCut cut;
  cut.clusterCount = clusterCount;
  cut.faceLabels.resize(faceCount);
  std::vector<uint32_t> labelOfRoot(faceCount, UINT32_MAX);
  for (uint32_t f = 0; f < faceCount; ++f) {
    const uint32_t root = findRoot(parent, f);
    if (labelOfRoot[root] == UINT32_MAX) {
      labelOfRoot[root] = static_cast<uint32_t>(cut.clusterTypes.size());
      cut.clusterTypes.push_back(typeOfRoot[root]);
    }
    cut.faceLabels[f] = labelOfRoot[root];
  }
  return cut;
}

}  // namespace primseg
