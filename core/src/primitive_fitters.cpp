#include "primitive_fitter.h"

namespace primseg {

const std::array<const PrimitiveFitter*, kPrimitiveTypeCount>& primitiveFitters() {
  static const std::array<const PrimitiveFitter*, kPrimitiveTypeCount> fitters = {
      &planeFitter(), &cylinderFitter(), &sphereFitter(), &coneFitter()};
  return fitters;
}

}  // namespace primseg
