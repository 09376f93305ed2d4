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
// Merges over which the typical RMS is taken.
constexpr size_t kRmsWindow = 8;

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
  // The range ends where merges typically (the median of the last few) have left that level:
  // one odd merge (a sliver, a noisy patch) does not end it.
  std::vector<double> window;
  const auto typicalRmsUpTo = [&](size_t i) {
    window.clear();
    for (size_t k = std::max(firstCandidate, i + 1 >= kRmsWindow ? i + 1 - kRmsWindow : 0); k <= i;
         ++k)
      window.push_back(tree.steps[k].relativeRms);
    std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
    return static_cast<double>(window[window.size() / 2]);
  };
  while (rmsLimit < steps && typicalRmsUpTo(rmsLimit) <= crossingRms) ++rmsLimit;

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
    // A boundary crossing is followed by more of them; a lone expensive merge (noise) is not:
    // the jump counts only as far as the low quarter of the next merges keeps it.
    window.clear();
    const size_t length = std::max<size_t>(1, std::min<size_t>(kRmsWindow, (steps - i + 1) / 2));
    for (size_t k = i; k < i + length; ++k)
      window.push_back(std::max(kCostFloor, static_cast<double>(tree.steps[k].cost)));
    std::nth_element(window.begin(), window.begin() + window.size() / 4, window.end());
    const double sustained = std::min(cost, static_cast<double>(window[window.size() / 4]));
    if (sustained / runningMax >= bestRatio) {
      bestRatio = sustained / runningMax;
      cutStep = i;
    }
    runningMax = std::max(runningMax, cost);
  }
  return std::max<uint32_t>(tree.minClusterCount(),
                            tree.faceCount - static_cast<uint32_t>(std::min(cutStep, steps)));
}

}  // namespace primseg
