#include "primitive_fitter.h"

namespace primseg {

bool mayBeCurved(const ClusterStats& stats) {
  if (stats.positions.s0 <= 0.0 || stats.normals.area <= 0.0) return false;
  const double spreadBound = stats.normals.middleSpreadUpperBound();
  return !(spreadBound >= 0.0 && spreadBound < 0.999 * fit_limits::kMinNormalSpread);
}

const std::array<const PrimitiveFitter*, kPrimitiveTypeCount>& primitiveFitters() {
  static const std::array<const PrimitiveFitter*, kPrimitiveTypeCount> fitters = {
      &planeFitter(), &cylinderFitter(), &sphereFitter(), &coneFitter()};
  return fitters;
}

}  // namespace primseg
