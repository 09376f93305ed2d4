#include "merge_cost.h"

#include <algorithm>
#include <cmath>

namespace primseg {

bool fidelityForbids(const ClusterSummary& a, const ClusterSummary& b, PrimitiveType unionType,
                     double unionPriority) {
  const PrimitiveType largerType = a.area >= b.area ? a.type : b.type;
  if (unionType == largerType) return false;
  const auto& fitters = primitiveFitters();
  const double priorityA = fitters[static_cast<int>(a.type)]->priority();
  const double priorityB = fitters[static_cast<int>(b.type)]->priority();
  const double unionArea = a.area + b.area;
  return priorityA + priorityB < 2.0 * unionPriority &&
         std::abs(a.area - b.area) >= 0.75 * unionArea;
}

PrimitiveChoice choosePrimitive(const ClusterStats& unionStats, const ClusterSummary& a,
                                const ClusterSummary& b, PrimitiveTypeMask allowedTypes) {
  PrimitiveChoice best;
  double bestWeighted = 0.0;
  for (const PrimitiveFitter* fitter : primitiveFitters()) {
    if (!(allowedTypes & typeBit(fitter->type()))) continue;
    if (fidelityForbids(a, b, fitter->type(), fitter->priority())) continue;
    PrimitiveFit fit = fitter->fit(unionStats);
    if (!fit.valid || !std::isfinite(fit.errorSum)) continue;
    const double weighted = fitter->priority() * fit.errorSum;
    if (!best.valid || weighted < bestWeighted) {
      best.valid = true;
      best.fit = fit;
      best.alpha = fitter->priority();
      bestWeighted = weighted;
    }
  }
  return best;
}

double fitIncrease(double unionErrorSum, const ClusterSummary& a, const ClusterSummary& b) {
  const double increase = unionErrorSum - a.errorSum - b.errorSum;
  const double unionArea = a.area + b.area;
  if (!(increase > kZeroIncreasePerArea * unionArea)) return 0.0;
  const double smallerArea = std::min(a.area, b.area);
  return smallerArea > 0.0 ? increase / std::sqrt(smallerArea) : 0.0;
}

double mergeCost(double weightedFitIncrease, double smoothness) {
  constexpr double kFourPi = 4.0 * 3.14159265358979323846;
  const double beta = weightedFitIncrease / kFourPi;  // eq. 8
  // eq. 1. A merge that smooths the boundary a lot may lower the cost, never below a tenth of
  // the fitting term, so fit quality always keeps a say.
  return std::max(0.1 * weightedFitIncrease, weightedFitIncrease + beta * smoothness);
}

}  // namespace primseg
