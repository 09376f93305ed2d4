// Final nonlinear least-squares refit of an output primitive on true point-to-surface
// distances (Levenberg–Marquardt with Eigen), after the moment-based fit of the clustering.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "primseg/primitive.h"

namespace primseg {

/// Σ dist(p, P)² over `points` (true distances).
double sumOfSquaredDistances(const Primitive& primitive,
                             const std::vector<Eigen::Vector3d>& points);

/// Returns the primitive minimising Σ dist(p, P)² over `points`, starting from `initial`;
/// returns `initial` unchanged when the refit does not lower the error. Points and primitive
/// share one frame (the caller uses the unit-diagonal frame for conditioning).
/// `maxIterations` bounds the Levenberg–Marquardt iterations (a quick ranking needs few).
Primitive refitPrimitive(const Primitive& initial, const std::vector<Eigen::Vector3d>& points,
                         int maxIterations = 40);

}  // namespace primseg
