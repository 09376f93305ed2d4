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
// the crossing RMS of the diagonal, cross surfaces: 0.1 % on CAD tessellations, 0.5 % on
// noisy scans and organic shapes.
constexpr double kRmsOverLevel = 5.0;
constexpr double kCadCrossingRms = 1e-3;
constexpr double kNoisyCrossingRms = 5e-3;
// Same-surface RMS levels above this are noise, not tessellation round-off (measured: exact CAD
// tessellations <= 2e-6, scans and organic meshes >= 3e-5).
constexpr double kNoisyLevel = 1e-5;
// Merges over which the typical RMS is taken.
constexpr size_t kRmsWindow = 8;

/// The same-surface level: merges in the second quarter of the run join pieces of one surface,
/// so (the upper quartile of) their RMS is the tessellation or noise level of this mesh.
double sameSurfaceRmsLevel(const MergeTree& tree, size_t firstCandidate) {
  std::vector<float> rms;
  for (size_t i = firstCandidate / 2; i < firstCandidate; ++i)
    rms.push_back(tree.steps[i].relativeRms);
  if (rms.empty()) return 1e-6;
  const size_t at = rms.size() * 3 / 4;
  std::nth_element(rms.begin(), rms.begin() + at, rms.end());
  return std::max(1e-6, static_cast<double>(rms[at]));
}

/// The first step at which merges typically (the median of the last few) exceed
/// `crossingRms`: one odd merge (a sliver, a noisy patch) does not end the range.
size_t endOfSameSurfaceRange(const MergeTree& tree, size_t firstCandidate, double crossingRms) {
  std::vector<float> window;
  size_t i = firstCandidate;
  for (; i < tree.steps.size(); ++i) {
    window.clear();
    for (size_t k = std::max(firstCandidate, i + 1 >= kRmsWindow ? i + 1 - kRmsWindow : 0); k <= i;
         ++k)
      window.push_back(tree.steps[k].relativeRms);
    std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
    if (window[window.size() / 2] > crossingRms) break;
  }
  return i;
}

/// Within [firstCandidate, rangeEnd], the costs stay at their tessellation level while pieces
/// of one surface join and jump by orders of magnitude at the first merge across a boundary.
/// Costs are not monotone, so the jump is taken over their running maximum, on a log scale; and
/// a crossing is followed by more of them while a lone expensive merge (noise) is not, so the
/// jump counts only as far as the low quarter of the next merges keeps it. Returns the step of
/// the largest such jump of at least kSignificantJump, or the number of steps if there is none.
size_t largestSustainedCostJump(const MergeTree& tree, size_t firstCandidate, size_t rangeEnd) {
  const size_t steps = tree.steps.size();
  const auto costAt = [&](size_t k) {
    return std::max(kCostFloor, static_cast<double>(tree.steps[k].cost));
  };
  double runningMax = kCostFloor;
  for (size_t i = 0; i < firstCandidate; ++i) runningMax = std::max(runningMax, costAt(i));
  double bestRatio = kSignificantJump;
  size_t best = steps;
  std::vector<double> window;
  for (size_t i = firstCandidate; i < steps && i <= rangeEnd; ++i) {
    window.clear();
    const size_t length = std::max<size_t>(1, std::min<size_t>(kRmsWindow, (steps - i + 1) / 2));
    for (size_t k = i; k < i + length; ++k) window.push_back(costAt(k));
    std::nth_element(window.begin(), window.begin() + window.size() / 4, window.end());
    const double sustained = std::min(costAt(i), window[window.size() / 4]);
    if (sustained / runningMax >= bestRatio) {
      bestRatio = sustained / runningMax;
      best = i;
    }
    runningMax = std::max(runningMax, costAt(i));
  }
  return best;
}

}  // namespace

uint32_t automaticClusterCount(const MergeTree& tree) {
  const size_t steps = tree.steps.size();
  if (steps == 0) return tree.faceCount;
  // Only cuts leaving on average two or more faces per cluster are candidates: the first
  // merges of single triangles are not the structure of the part.
  const size_t firstCandidate = std::min<size_t>(steps, tree.faceCount - tree.faceCount / 2);
  const double level = sameSurfaceRmsLevel(tree, firstCandidate);

  // An exact CAD tessellation joins pieces of one surface at float-noise RMS; a scan or an
  // organic shape at its noise level, orders of magnitude higher. The latter needs a wider
  // tolerance before a merge counts as crossing surfaces.
  const double minimumCrossing = level > kNoisyLevel ? kNoisyCrossingRms : kCadCrossingRms;
  const double crossingRms = std::max(minimumCrossing, kRmsOverLevel * level);
  const size_t rangeEnd = endOfSameSurfaceRange(tree, firstCandidate, crossingRms);
  const size_t knee = largestSustainedCostJump(tree, firstCandidate, rangeEnd);
  const size_t cutStep = knee < steps ? knee : rangeEnd;
  return std::max<uint32_t>(tree.minClusterCount(),
                            tree.faceCount - static_cast<uint32_t>(std::min(cutStep, steps)));
}

}  // namespace primseg
