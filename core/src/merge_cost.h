// The merge cost of the paper, eq. 1-8, for a pair of adjacent clusters.
#pragma once

#include "cluster_stats.h"
#include "primitive_fitter.h"

namespace primseg {

/// What the cost needs to know of each of the two clusters.
struct ClusterSummary {
  PrimitiveType type = PrimitiveType::kPlane;  // primitive currently approximating it
  double errorSum = 0.0;                       // its Σw·dist² (normalized frame)
  double area = 0.0;                           // normalized frame
};

/// The primitive chosen for the union: eq. 2, E_pri = min_P alpha_P·E_fit(P), with
/// alpha_P = alpha_pri·alpha_fide (eq. 4-6).
struct PrimitiveChoice {
  bool valid = false;  // false when every allowed type is an undesired case
  PrimitiveFit fit;
  double alpha = 0.0;
};

/// eq. 6: infinite when the union's type has lower priority than the pair's on average and the
/// two areas are very unequal — a small fillet next to a large plane must not turn the plane
/// into a cylinder (paper Fig. 3). Read literally, the rule would also stop a two-triangle
/// strip (a "plane" only because it is too small to be anything else) from joining the large
/// cylinder it belongs to; so it applies only when the union's type differs from the type of
/// the larger cluster — the case the paper describes.
bool fidelityForbids(const ClusterSummary& a, const ClusterSummary& b, PrimitiveType unionType,
                     double unionPriority);

PrimitiveChoice choosePrimitive(const ClusterStats& unionStats, const ClusterSummary& a,
                                const ClusterSummary& b, PrimitiveTypeMask allowedTypes);

/// The fitting term of a merge before alpha: how much worse the union's primitive explains the
/// two clusters than their own primitives did, per unit area of the smaller one (see mergeCost).
double fitIncrease(double unionErrorSum, const ClusterSummary& a, const ClusterSummary& b);

/// eq. 1 with beta = E_pri/(4 pi) (eq. 8): E = E_pri + beta·E_smth.
///
/// E_pri here is alpha times the *increase* of the integrated squared error caused by the
/// merge (E_fit(i∪j)·A(i∪j) - E_fit(i)·A(i) - E_fit(j)·A(j)), divided by the smaller area,
/// rather than the union's mean error. With the mean, a small badly fitting patch is absorbed
/// almost for free by a large cluster (its error is diluted by the large area), which is how
/// fillets leak into planes; with the raw increase, small features (a boss, a small hole) are
/// cheap to erase just for being small. The increase per smaller area is the mean squared
/// misfit forced on the smaller part: zero for two pieces of one exact surface, so CAD surfaces
/// are completed before any boundary is crossed, and independent of feature size after that.
double mergeCost(double weightedFitIncrease, double smoothness);

/// Increases below this (relative mean square, i.e. an RMS change under 1e-6 of the diagonal)
/// are float noise on exact data and count as zero, so ties are broken by smoothness and size.
constexpr double kZeroIncreasePerArea = 1e-12;

}  // namespace primseg
