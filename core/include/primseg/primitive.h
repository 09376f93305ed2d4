// The four primitive surfaces and their true (Euclidean) point distances.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace primseg {

enum class PrimitiveType : uint8_t { kPlane = 0, kCylinder = 1, kSphere = 2, kCone = 3 };
constexpr int kPrimitiveTypeCount = 4;

/// Bit set of allowed types: bit t is PrimitiveType t.
using PrimitiveTypeMask = uint8_t;
constexpr PrimitiveTypeMask kAllPrimitiveTypes = 0x0F;
constexpr PrimitiveTypeMask typeBit(PrimitiveType t) {
  return static_cast<PrimitiveTypeMask>(1u << static_cast<unsigned>(t));
}

const char* primitiveTypeName(PrimitiveType type);  // "plane", "cylinder", "sphere", "cone"
std::optional<PrimitiveType> primitiveTypeFromName(const std::string& name);

/// One fitted surface, in model units. Unused fields are zero.
///  plane:    point on the plane, unit normal in `axis`
///  cylinder: point on the axis, unit `axis`, `radius`
///  sphere:   centre in `point`, `radius`
///  cone:     apex in `point`, unit `axis` pointing from the apex into the cone, `halfAngle`
///            in radians, 0 < halfAngle < pi/2
/// `axialMin/axialMax` (cylinder, cone): extent of the cluster along the axis, measured from
/// `point`; for a plane they are unused.
struct Primitive {
  PrimitiveType type = PrimitiveType::kPlane;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double radius = 0.0;
  double halfAngle = 0.0;
  double axialMin = 0.0;
  double axialMax = 0.0;
};

/// Unsigned Euclidean distance from `p` to the (infinite) surface.
double distanceToPrimitive(const Primitive& primitive, const Eigen::Vector3d& p);

/// Signed distance (positive on the side the outward normal of a convex primitive points to;
/// for a plane, the side of `axis`).
double signedDistanceToPrimitive(const Primitive& primitive, const Eigen::Vector3d& p);

/// Unit surface normal of the primitive at the foot point nearest `p` (same sign convention).
Eigen::Vector3d primitiveNormalAt(const Primitive& primitive, const Eigen::Vector3d& p);

}  // namespace primseg
