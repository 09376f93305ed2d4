// Cone: its normals make a constant angle with the axis, so the axis is the smallest
// eigenvector of the centred normal covariance; every tangent plane passes through the apex, so
// the apex is their least-squares meet (Σa·n nᵀ)·A = Σa·(n·c)·n; the half-angle then fits the
// quadric ((p-A)·a)² = cos²θ·|p-A|² to the samples. Error: algebraic distance over its gradient
// norm 2|q| sinθ cosθ, with |q|² taken at its cluster mean.
#include <cmath>

#include <Eigen/Dense>

#include "primitive_fitter.h"

namespace primseg {
namespace {

class ConeFitter final : public PrimitiveFitter {
 public:
  PrimitiveType type() const override { return PrimitiveType::kCone; }
  double priority() const override { return 1.0; }

  PrimitiveFit fit(const ClusterStats& stats) const override {
    PrimitiveFit result;
    const PositionMoments& m = stats.positions;
    const NormalMoments& nm = stats.normals;
    if (!mayBeCurved(stats)) return result;
    const Eigen::Vector3d meanNormal = nm.n1 / nm.area;
    const Eigen::Matrix3d normalSecond = nm.n2 / nm.area;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> centredEigen;  // closed form: see fit_plane.cpp
    centredEigen.computeDirect(normalSecond - meanNormal * meanNormal.transpose());
    if (centredEigen.eigenvalues()[1] < fit_limits::kMinNormalSpread) return result;
    if (centredEigen.eigenvalues()[0] > fit_limits::kMaxNormalDeviation) return result;
    Eigen::Vector3d axis = centredEigen.eigenvectors().col(0).normalized();

    // Tangent planes meet at the apex; a near-singular system means parallel-ish planes
    // (a cylinder) and no apex.
    if (nm.smallestEigenvalueClearlyBelow(fit_limits::kMinApexConditioning)) return result;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> secondEigen;
    secondEigen.computeDirect(normalSecond, Eigen::EigenvaluesOnly);
    if (secondEigen.eigenvalues()[0] < fit_limits::kMinApexConditioning) return result;
    const Eigen::Vector3d apex = nm.n2.ldlt().solve(nm.tangentOffset);
    if (!apex.allFinite()) return result;
    const Eigen::Vector3d mean = m.s1 / m.s0;
    if ((mean - apex).norm() > fit_limits::kMaxApexDistance) return result;
    if (axis.dot(mean - apex) < 0.0) axis = -axis;

    const PositionMoments q = m.shifted(apex);
    // Minimise Σ(h² - k|q|²)² over k = cos²θ, with h = q·axis.
    double sumH2Q2 = 0.0, sumQ4 = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        sumQ4 += q.fourth(i, i, j, j);
        for (int k = 0; k < 3; ++k) sumH2Q2 += axis[i] * axis[j] * q.fourth(i, j, k, k);
      }
    if (!(sumQ4 > 0.0)) return result;
    const double cosSquared = sumH2Q2 / sumQ4;
    if (!(cosSquared > 0.0 && cosSquared < 1.0)) return result;
    const double halfAngle = std::acos(std::sqrt(cosSquared));
    if (halfAngle < fit_limits::kMinConeHalfAngle || halfAngle > fit_limits::kMaxConeHalfAngle)
      return result;

    const Eigen::Matrix3d form = axis * axis.transpose() - cosSquared * Eigen::Matrix3d::Identity();
    const double algebraic = q.quadricSquaredSum(form, Eigen::Vector3d::Zero(), 0.0);
    const double meanQ2 = q.s2.trace() / q.s0;
    const double gradientSquared = 4.0 * cosSquared * (1.0 - cosSquared) * meanQ2;
    if (!(gradientSquared > 0.0)) return result;
    result.valid = true;
    result.errorSum = std::max(0.0, algebraic) / gradientSquared;
    result.primitive.type = PrimitiveType::kCone;
    result.primitive.point = stats.anchor + apex;
    result.primitive.axis = axis;
    result.primitive.halfAngle = halfAngle;
    return result;
  }
};

}  // namespace

const PrimitiveFitter& coneFitter() {
  static const ConeFitter fitter;
  return fitter;
}

}  // namespace primseg
