// Sphere: algebraic (Kåsa) fit |p|² + b·p + c = 0 from moments up to 3rd order; the error is the
// algebraic distance (|p-x0|² - r²)/(2r), integrated from moments up to 4th order.
#include <cmath>

#include <Eigen/Dense>

#include "primitive_fitter.h"

namespace primseg {
namespace {

class SphereFitter final : public PrimitiveFitter {
 public:
  PrimitiveType type() const override { return PrimitiveType::kSphere; }
  double priority() const override { return 1.0; }

  PrimitiveFit fit(const ClusterStats& stats) const override {
    PrimitiveFit result;
    const PositionMoments& m = stats.positions;
    const NormalMoments& nm = stats.normals;
    if (!mayBeCurved(stats)) return result;
    // Normals must spread in two directions: a sphere patch is curved both ways.
    // Speed: a cluster curved one way only (λ0 ≈ 0) is rejected without the eigen-solver.
    if (nm.smallestEigenvalueClearlyBelow(fit_limits::kMinNormalSpread)) return result;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> normalEigen;  // closed form: see fit_plane.cpp
    normalEigen.computeDirect(nm.n2 / nm.area, Eigen::EigenvaluesOnly);
    if (normalEigen.eigenvalues()[1] < fit_limits::kMinNormalSpread ||
        normalEigen.eigenvalues()[0] < fit_limits::kMinNormalSpread)
      return result;

    Eigen::Matrix4d lhs;
    lhs.topLeftCorner<3, 3>() = m.s2;
    lhs.topRightCorner<3, 1>() = m.s1;
    lhs.bottomLeftCorner<1, 3>() = m.s1.transpose();
    lhs(3, 3) = m.s0;
    Eigen::Vector4d rhs;
    for (int i = 0; i < 3; ++i) rhs[i] = -(m.third(0, 0, i) + m.third(1, 1, i) + m.third(2, 2, i));
    rhs[3] = -m.s2.trace();
    const Eigen::Vector4d solution = lhs.ldlt().solve(rhs);
    if (!solution.allFinite()) return result;
    const Eigen::Vector3d centre = -0.5 * solution.head<3>();
    const double radiusSquared = centre.squaredNorm() - solution[3];
    if (!(radiusSquared > 0.0)) return result;
    const double radius = std::sqrt(radiusSquared);
    if (radius > fit_limits::kMaxRadius) return result;

    const double algebraic = m.quadricSquaredSum(Eigen::Matrix3d::Identity(), -2.0 * centre,
                                                 centre.squaredNorm() - radiusSquared);
    result.valid = true;
    result.errorSum = std::max(0.0, algebraic) / (4.0 * radiusSquared);
    result.primitive.type = PrimitiveType::kSphere;
    result.primitive.point = stats.anchor + centre;
    result.primitive.radius = radius;
    return result;
  }
};

}  // namespace

const PrimitiveFitter& sphereFitter() {
  static const SphereFitter fitter;
  return fitter;
}

}  // namespace primseg
