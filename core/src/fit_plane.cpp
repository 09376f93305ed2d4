// Plane: weighted PCA of the quadrature samples; the smallest eigenvalue times the area is the
// exact integral of the squared distance (eq. 3 for the plane).
#include <Eigen/Eigenvalues>

#include "primitive_fitter.h"

namespace primseg {
namespace {

class PlaneFitter final : public PrimitiveFitter {
 public:
  PrimitiveType type() const override { return PrimitiveType::kPlane; }
  double priority() const override { return 0.8; }

  PrimitiveFit fit(const ClusterStats& stats) const override {
    PrimitiveFit result;
    result.valid = true;
    result.primitive.type = PrimitiveType::kPlane;
    const PositionMoments& m = stats.positions;
    if (m.s0 <= 0.0) {  // only degenerate faces: any plane through them fits
      result.errorSum = 0.0;
      result.primitive.point = stats.anchor;
      return result;
    }
    const Eigen::Vector3d mean = m.s1 / m.s0;
    const Eigen::Matrix3d covariance = m.s2 / m.s0 - mean * mean.transpose();
    // Speed: the closed-form 3x3 solver (the plane is fitted for every candidate merge). Its
    // smallest eigenvalue is accurate to round-off of the largest one, far below the
    // zero-increase level of merge_cost.h; labels differ from the iterative solver only on
    // ill-posed near-ties, and bench/quality did not drop (bench/RESULTS.md, Speed notes).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(covariance);
    Eigen::Vector3d normal = eigen.eigenvectors().col(0);
    if (normal.dot(stats.normals.n1) < 0.0) normal = -normal;
    result.errorSum = std::max(0.0, eigen.eigenvalues()[0]) * m.s0;
    result.primitive.point = stats.anchor + mean;
    result.primitive.axis = normal.normalized();
    return result;
  }
};

}  // namespace

const PrimitiveFitter& planeFitter() {
  static const PlaneFitter fitter;
  return fitter;
}

}  // namespace primseg
