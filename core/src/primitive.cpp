#include "primseg/primitive.h"

#include <cmath>

#include <Eigen/Geometry>

namespace primseg {

const char* primitiveTypeName(PrimitiveType type) {
  switch (type) {
    case PrimitiveType::kPlane:
      return "plane";
    case PrimitiveType::kCylinder:
      return "cylinder";
    case PrimitiveType::kSphere:
      return "sphere";
    case PrimitiveType::kCone:
      return "cone";
  }
  return "unknown";
}

std::optional<PrimitiveType> primitiveTypeFromName(const std::string& name) {
  for (int t = 0; t < kPrimitiveTypeCount; ++t) {
    const auto type = static_cast<PrimitiveType>(t);
    if (name == primitiveTypeName(type)) return type;
  }
  return std::nullopt;
}

namespace {

// Radial unit vector of q around `axis` (any orthogonal direction when q is on the axis).
Eigen::Vector3d radialDirection(const Eigen::Vector3d& q, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d radial = q - q.dot(axis) * axis;
  const double length = radial.norm();
  return length > 0.0 ? Eigen::Vector3d(radial / length) : axis.unitOrthogonal();
}

}  // namespace

double signedDistanceToPrimitive(const Primitive& primitive, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = p - primitive.point;
  switch (primitive.type) {
    case PrimitiveType::kPlane:
      return q.dot(primitive.axis);
    case PrimitiveType::kSphere:
      return q.norm() - primitive.radius;
    case PrimitiveType::kCylinder: {
      const Eigen::Vector3d radial = q - q.dot(primitive.axis) * primitive.axis;
      return radial.norm() - primitive.radius;
    }
    case PrimitiveType::kCone: {
      // In the half-plane (h along the axis, rho away from it) the cone is the ray at angle
      // halfAngle from the axis; behind the apex the nearest point is the apex itself.
      const double h = q.dot(primitive.axis);
      const double rho = (q - h * primitive.axis).norm();
      const double c = std::cos(primitive.halfAngle), s = std::sin(primitive.halfAngle);
      const double across = rho * c - h * s;
      const double along = h * c + rho * s;
      if (along >= 0.0) return across;
      return across >= 0.0 ? q.norm() : -q.norm();
    }
  }
  return 0.0;
}

double distanceToPrimitive(const Primitive& primitive, const Eigen::Vector3d& p) {
  return std::abs(signedDistanceToPrimitive(primitive, p));
}

Eigen::Vector3d primitiveNormalAt(const Primitive& primitive, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = p - primitive.point;
  switch (primitive.type) {
    case PrimitiveType::kPlane:
      return primitive.axis;
    case PrimitiveType::kSphere: {
      const double length = q.norm();
      return length > 0.0 ? Eigen::Vector3d(q / length) : primitive.axis;
    }
    case PrimitiveType::kCylinder:
      return radialDirection(q, primitive.axis);
    case PrimitiveType::kCone: {
      const Eigen::Vector3d radial = radialDirection(q, primitive.axis);
      return std::cos(primitive.halfAngle) * radial -
             std::sin(primitive.halfAngle) * primitive.axis;
    }
  }
  return primitive.axis;
}

}  // namespace primseg
