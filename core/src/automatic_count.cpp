#include "automatic_count.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace primseg {
namespace {

// Merge costs below this are float noise on exact data.
constexpr double kCostFloor = 1e-12;
// A jump of the running-maximum cost by this factor is a surface boundary being crossed.
constexpr double kSignificantJump = 10.0;
// Merges whose union RMS exceeds this multiple of the typical same-surface RMS, and at least
// kMinCrossingRms of the diagonal, cross surfaces.
constexpr double kRmsOverLevel = 5.0;
constexpr double kMinCrossingRms = 1e-3;

}  // namespace

uint32_t automaticClusterCount(const MergeTree& tree) {
  const size_t steps = tree.steps.size();
  if (steps == 0) return tree.faceCount;
  // Only cuts leaving on average two or more faces per cluster are candidates: the first
  // merges of single triangles are not the structure of the part.
  const size_t firstCandidate = std::min<size_t>(steps, tree.faceCount - tree.faceCount / 2);

  // The same-surface level: merges in the second quarter of the run join pieces of one surface,
  // so their RMS is the tessellation (or noise) level of this mesh.
  std::vector<float> middleRms;
  for (size_t i = firstCandidate / 2; i < firstCandidate; ++i)
    middleRms.push_back(tree.steps[i].relativeRms);
  double level = 1e-6;
  if (!middleRms.empty()) {
    const size_t at = middleRms.size() * 3 / 4;
    std::nth_element(middleRms.begin(), middleRms.begin() + at, middleRms.end());
    level = std::max(level, static_cast<double>(middleRms[at]));
  }
  size_t rmsLimit = firstCandidate;
  const double crossingRms = std::max(kMinCrossingRms, kRmsOverLevel * level);
  while (rmsLimit < steps && tree.steps[rmsLimit].relativeRms <= crossingRms) ++rmsLimit;

  // Within that range, the costs stay at their tessellation level while pieces of one surface
  // join and jump by orders of magnitude at the first merge across a boundary. Costs are not
  // monotone, so the jump is taken on their running maximum, on a log scale.
  double runningMax = kCostFloor;
  for (size_t i = 0; i < firstCandidate; ++i)
    runningMax = std::max(runningMax, static_cast<double>(tree.steps[i].cost));
  double bestRatio = kSignificantJump;
  size_t cutStep = rmsLimit;
  for (size_t i = firstCandidate; i < steps && i <= rmsLimit; ++i) {
    const double cost = std::max(kCostFloor, static_cast<double>(tree.steps[i].cost));
    if (cost / runningMax >= bestRatio) {
      bestRatio = cost / runningMax;
      cutStep = i;
    }
    runningMax = std::max(runningMax, cost);
  }
  return std::max<uint32_t>(tree.minClusterCount(),
                            tree.faceCount - static_cast<uint32_t>(std::min(cutStep, steps)));
}

}  // namespace primseg
