// Cylinder: the axis is the direction most orthogonal to the face normals (smallest eigenvector
// of Σa·n nᵀ), then an algebraic circle fit of the samples projected on the plane orthogonal to
// the axis; error = algebraic distance (|P(p-x0)|² - r²)/(2r) integrated from the moments.
#include <cmath>

#include <Eigen/Dense>

#include "primitive_fitter.h"

namespace primseg {
namespace {

class CylinderFitter final : public PrimitiveFitter {
 public:
  PrimitiveType type() const override { return PrimitiveType::kCylinder; }
  double priority() const override { return 0.9; }

  PrimitiveFit fit(const ClusterStats& stats) const override {
    PrimitiveFit result;
    const PositionMoments& m = stats.positions;
    const NormalMoments& nm = stats.normals;
    if (!mayBeCurved(stats)) return result;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> normalEigen;  // closed form: see fit_plane.cpp
    normalEigen.computeDirect(nm.n2 / nm.area);
    // Normals must turn around the axis, or the cluster is flat (a plane's job).
    if (normalEigen.eigenvalues()[1] < fit_limits::kMinNormalSpread) return result;
    // ... and be orthogonal to it: a cone's normals are not.
    if (normalEigen.eigenvalues()[0] > fit_limits::kMaxNormalDeviation) return result;
    const Eigen::Vector3d axis = normalEigen.eigenvectors().col(0).normalized();
    const Eigen::Vector3d u = axis.unitOrthogonal();
    const Eigen::Vector3d v = axis.cross(u);

    // Kåsa circle fit in (x, y) = (u·p, v·p): minimise Σ(x²+y² + D x + E y + F)².
    const double sxx = u.dot(m.s2 * u), sxy = u.dot(m.s2 * v), syy = v.dot(m.s2 * v);
    const double sx = u.dot(m.s1), sy = v.dot(m.s1);
    const double szx = m.contract3(u, u, u) + m.contract3(v, v, u);
    const double szy = m.contract3(u, u, v) + m.contract3(v, v, v);
    Eigen::Matrix3d lhs;
    lhs << sxx, sxy, sx, sxy, syy, sy, sx, sy, m.s0;
    const Eigen::Vector3d rhs(-szx, -szy, -(sxx + syy));
    const Eigen::Vector3d solution = lhs.ldlt().solve(rhs);
    if (!solution.allFinite()) return result;
    const double cx = -0.5 * solution[0], cy = -0.5 * solution[1];
    const double radiusSquared = cx * cx + cy * cy - solution[2];
    if (!(radiusSquared > 0.0)) return result;
    const double radius = std::sqrt(radiusSquared);
    if (radius > fit_limits::kMaxRadius) return result;

    const Eigen::Vector3d centre = cx * u + cy * v;  // on the axis, orthogonal to it
    const Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - axis * axis.transpose();
    const double algebraic =
        m.quadricSquaredSum(projector, -2.0 * centre, centre.squaredNorm() - radiusSquared);
    result.valid = true;
    result.errorSum = std::max(0.0, algebraic) / (4.0 * radiusSquared);
    result.primitive.type = PrimitiveType::kCylinder;
    result.primitive.point = stats.anchor + centre;
    result.primitive.axis = axis;
    result.primitive.radius = radius;
    return result;
  }
};

}  // namespace

const PrimitiveFitter& cylinderFitter() {
  static const CylinderFitter fitter;
  return fitter;
}

}  // namespace primseg
