// One interface for every primitive fitter (STYLE: one file per fitter). The clustering driver
// iterates over `primitiveFitters()` and never names a type.
#pragma once

#include <array>
#include <limits>

#include "cluster_stats.h"
#include "primseg/primitive.h"

namespace primseg {

struct PrimitiveFit {
  bool valid = false;  // false = the paper's "undesired case" (alpha = infinity, eq. 5)
  /// Σ w·dist² over the cluster's quadrature samples, in the normalized frame (area·length²,
  /// both relative to the bbox diagonal): E_fit of eq. 3 times the cluster's area.
  double errorSum = std::numeric_limits<double>::infinity();
  Primitive primitive;  // in the normalized frame (global, not anchor-relative)
};

class PrimitiveFitter {
 public:
  virtual ~PrimitiveFitter() = default;
  virtual PrimitiveType type() const = 0;
  /// alpha_pri of eq. 5: plane 0.8, cylinder 0.9, sphere and cone 1.0.
  virtual double priority() const = 0;
  virtual PrimitiveFit fit(const ClusterStats& stats) const = 0;
};

/// Whether a curved type may claim the cluster at all: it has area, and its normals are not
/// certainly flat. Speed: a flat cluster is rejected without an eigen-solver when even an upper
/// bound of the middle normal eigenvalue is clearly under kMinNormalSpread (the same answer as
/// the fitters' own test, see NormalMoments::middleSpreadUpperBound; the 0.999 keeps solver
/// round-off out of it).
bool mayBeCurved(const ClusterStats& stats);

const PrimitiveFitter& planeFitter();
const PrimitiveFitter& cylinderFitter();
const PrimitiveFitter& sphereFitter();
const PrimitiveFitter& coneFitter();

/// Every fitter, indexed by PrimitiveType.
const std::array<const PrimitiveFitter*, kPrimitiveTypeCount>& primitiveFitters();

/// Limits shared by the fitters, relative to the bbox diagonal (normalized frame).
namespace fit_limits {
/// A cylinder or sphere wider than this is really a plane (undesired case).
constexpr double kMaxRadius = 1.0;
/// Minimal spread of face normals (eigenvalue of the area-weighted normal covariance, ~ the
/// squared angular spread) before a curved type may claim a cluster.
constexpr double kMinNormalSpread = 1e-4;
/// The largest normal deviation a curved type accepts: mean sin² of the angle between the face
/// normals and the surface's own normal direction constraint (normals orthogonal to a cylinder's
/// axis; at a constant angle to a cone's axis). sin²(12°): well above tessellation and scan
/// noise, well below the 45° of a chamfer that a cylinder would otherwise swallow.
constexpr double kMaxNormalDeviation = 0.043;
/// Smallest eigenvalue of the normal second moment for the tangent planes to meet in a
/// well-defined apex (a short arc of a cone has nearly coplanar normals, so this is far below
/// the spread needed to claim curvature).
constexpr double kMinApexConditioning = 1e-7;
/// A cone apex further than this from the cluster is a cylinder in disguise.
constexpr double kMaxApexDistance = 10.0;
/// Cone half-angles outside [min, max] are cylinders (near 0) or planes (near 90 degrees).
constexpr double kMinConeHalfAngle = 3.0 * 3.14159265358979323846 / 180.0;
constexpr double kMaxConeHalfAngle = 86.0 * 3.14159265358979323846 / 180.0;
}  // namespace fit_limits

}  // namespace primseg
