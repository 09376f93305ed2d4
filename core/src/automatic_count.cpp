#include "automatic_count.h"

#include <algorithm>

namespace primseg {

uint32_t automaticClusterCount(const MergeTree& tree) {
  // Merges whose union stays within this RMS (relative to the diagonal) are taken as one
  // surface; the first one above it crosses a boundary.
  constexpr float kSurfaceRms = 2e-3f;
  size_t merges = 0;
  while (merges < tree.steps.size() && tree.steps[merges].relativeRms <= kSurfaceRms) ++merges;
  return std::max<uint32_t>(tree.minClusterCount(), tree.faceCount - static_cast<uint32_t>(merges));
}

}  // namespace primseg
