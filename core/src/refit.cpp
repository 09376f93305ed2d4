#include "refit.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Dense>

namespace primseg {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Orthogonal regression: the least-squares plane on true distances is the PCA plane.
Primitive refitPlane(const Primitive& initial, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance.noalias() += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  Primitive plane = initial;
  plane.point = mean;
  plane.axis = eigen.eigenvectors().col(0).normalized();
  if (plane.axis.dot(initial.axis) < 0.0) plane.axis = -plane.axis;
  return plane;
}

/// The primitive as a parameter vector around `base` (axes as a small tilt of the base axis,
/// so the parametrisation has no singularity near the start).
struct Parametrisation {
  Primitive base;
  Eigen::Vector3d u, v;  // orthonormal to base.axis

  explicit Parametrisation(const Primitive& primitive) : base(primitive) {
    u = base.axis.unitOrthogonal();
    v = base.axis.cross(u);
  }

  Eigen::VectorXd initialParameters() const {
    switch (base.type) {
      case PrimitiveType::kSphere: {
        Eigen::VectorXd x(4);
        x << base.point, base.radius;
        return x;
      }
      case PrimitiveType::kCylinder:
        return Eigen::VectorXd::Zero(5);  // (du, dv, tu, tv, dr)
      case PrimitiveType::kCone:
        return Eigen::VectorXd::Zero(6);  // (apex 3, tu, tv, dθ)
      case PrimitiveType::kPlane:
        break;
    }
    return Eigen::VectorXd();
  }

  Primitive primitiveOf(const Eigen::VectorXd& x) const {
    Primitive p = base;
    switch (base.type) {
      case PrimitiveType::kSphere:
        p.point = x.head<3>();
        p.radius = std::abs(x[3]);
        break;
      case PrimitiveType::kCylinder:
        p.axis = (base.axis + x[2] * u + x[3] * v).normalized();
        p.point = base.point + x[0] * u + x[1] * v;
        p.radius = std::abs(base.radius + x[4]);
        break;
      case PrimitiveType::kCone:
        p.point = base.point + x.head<3>();
        p.axis = (base.axis + x[3] * u + x[4] * v).normalized();
        p.halfAngle = std::min(kPi / 2.0 - 1e-6, std::max(1e-6, base.halfAngle + x[5]));
        break;
      case PrimitiveType::kPlane:
        break;
    }
    return p;
  }
};

Primitive levenbergMarquardt(const Primitive& initial, const std::vector<Eigen::Vector3d>& points,
                             int maxIterations) {
  const Parametrisation parametrisation(initial);
  Eigen::VectorXd x = parametrisation.initialParameters();
  const int n = static_cast<int>(x.size());
  const int m = static_cast<int>(points.size());
  const auto residuals = [&](const Eigen::VectorXd& params) {
    const Primitive p = parametrisation.primitiveOf(params);
    Eigen::VectorXd r(m);
    for (int i = 0; i < m; ++i) r[i] = signedDistanceToPrimitive(p, points[i]);
    return r;
  };
  Eigen::VectorXd r = residuals(x);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  Eigen::MatrixXd jacobian(m, n);
  for (int iteration = 0; iteration < maxIterations; ++iteration) {
    for (int j = 0; j < n; ++j) {  // forward differences: the distances are cheap
      Eigen::VectorXd shifted = x;
      const double step = 1e-7 * std::max(1.0, std::abs(x[j]));
      shifted[j] += step;
      jacobian.col(j) = (residuals(shifted) - r) / step;
    }
    const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    const Eigen::VectorXd gradient = jacobian.transpose() * r;
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += lambda * (normal.diagonal().array() + 1e-12).matrix();
      const Eigen::VectorXd delta = damped.ldlt().solve(-gradient);
      if (!delta.allFinite()) break;
      const Eigen::VectorXd candidate = x + delta;
      const Eigen::VectorXd candidateResiduals = residuals(candidate);
      const double candidateCost = candidateResiduals.squaredNorm();
      if (candidateCost < cost) {
        const double relativeGain = (cost - candidateCost) / std::max(cost, 1e-300);
        x = candidate;
        r = candidateResiduals;
        cost = candidateCost;
        lambda = std::max(1e-9, lambda * 0.3);
        improved = true;
        if (relativeGain < 1e-10) return parametrisation.primitiveOf(x);
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return parametrisation.primitiveOf(x);
}

}  // namespace

double sumOfSquaredDistances(const Primitive& primitive,
                             const std::vector<Eigen::Vector3d>& points) {
  double sum = 0.0;
  for (const auto& p : points) {
    const double d = distanceToPrimitive(primitive, p);
    sum += d * d;
  }
  return sum;
}

Primitive refitPrimitive(const Primitive& initial, const std::vector<Eigen::Vector3d>& points,
                         int maxIterations) {
  if (points.size() < 3) return initial;
  const Primitive candidate = initial.type == PrimitiveType::kPlane
                                  ? refitPlane(initial, points)
                                  : levenbergMarquardt(initial, points, maxIterations);
  return sumOfSquaredDistances(candidate, points) <= sumOfSquaredDistances(initial, points)
             ? candidate
             : initial;
}

}  // namespace primseg
