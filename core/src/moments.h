// Additive moment statistics of a cluster, so that merging two clusters and fitting their union
// costs O(1) whatever their size (DESIGN "Fitting"). Positions are sampled by an area-weighted
// quadrature rule on each triangle (the vertices, edge midpoints and barycentre of eq. 3).
//
// Moments are taken about a per-cluster anchor point rather than a global origin: raw 4th-order
// moments about a far origin cancel catastrophically for small clusters.
#pragma once

#include <array>

#include <Eigen/Core>

namespace primseg {

namespace moments_detail {

/// Index tables of the symmetric-compressed 3rd and 4th orders, built at compile time so that
/// the hot accessors are a plain table load (no function-local static guard per access).
struct SymmetricTables {
  int entries3[10][3] = {};
  int entries4[15][4] = {};
  int order3[27] = {};  // (i*3+j)*3+k -> entry
  int order4[81] = {};  // ((i*3+j)*3+k)*3+l -> entry
};

constexpr SymmetricTables makeSymmetricTables() {
  SymmetricTables t;
  int n = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j)
      for (int k = j; k < 3; ++k) {
        t.entries3[n][0] = i;
        t.entries3[n][1] = j;
        t.entries3[n][2] = k;
        ++n;
      }
  n = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j)
      for (int k = j; k < 3; ++k)
        for (int l = k; l < 3; ++l) {
          t.entries4[n][0] = i;
          t.entries4[n][1] = j;
          t.entries4[n][2] = k;
          t.entries4[n][3] = l;
          ++n;
        }
  // A multi-index's entry depends only on how many of its indices are 0, 1 and 2.
  for (int e = 0; e < 10; ++e)
    for (int x = 0; x < 27; ++x) {
      const int idx[3] = {x / 9, (x / 3) % 3, x % 3};
      int same = 0;
      for (int c = 0; c < 3; ++c) {
        int countEntry = 0, countIndex = 0;
        for (int q = 0; q < 3; ++q) {
          countEntry += t.entries3[e][q] == c;
          countIndex += idx[q] == c;
        }
        same += countEntry == countIndex;
      }
      if (same == 3) t.order3[x] = e;
    }
  for (int e = 0; e < 15; ++e)
    for (int x = 0; x < 81; ++x) {
      const int idx[4] = {x / 27, (x / 9) % 3, (x / 3) % 3, x % 3};
      int same = 0;
      for (int c = 0; c < 3; ++c) {
        int countEntry = 0, countIndex = 0;
        for (int q = 0; q < 4; ++q) {
          countEntry += t.entries4[e][q] == c;
          countIndex += idx[q] == c;
        }
        same += countEntry == countIndex;
      }
      if (same == 3) t.order4[x] = e;
    }
  return t;
}

inline constexpr SymmetricTables kSymmetricTables = makeSymmetricTables();

}  // namespace moments_detail

/// Σw, Σw·p, Σw·p⊗p, Σw·p⊗p⊗p, Σw·p⊗p⊗p⊗p of points p relative to `anchor`.
/// 3rd and 4th orders are stored symmetric-compressed (10 and 15 entries).
struct PositionMoments {
  double s0 = 0.0;
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();
  std::array<double, 10> s3{};
  std::array<double, 15> s4{};

  void addPoint(const Eigen::Vector3d& q, double weight);
  void add(const PositionMoments& other);
  /// The same moments taken about a point displaced by `offset` from the current origin
  /// (q' = q - offset).
  PositionMoments shifted(const Eigen::Vector3d& offset) const;

  double third(int i, int j, int k) const {
    return s3[moments_detail::kSymmetricTables.order3[(i * 3 + j) * 3 + k]];
  }
  double fourth(int i, int j, int k, int l) const {
    return s4[moments_detail::kSymmetricTables.order4[((i * 3 + j) * 3 + k) * 3 + l]];
  }
  /// Σw·(x·p)(y·p)(z·p) for three directions.
  double contract3(const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                   const Eigen::Vector3d& z) const;
  /// Σw·F(p)^2 for the quadric F(p) = pᵀMp + b·p + c (M symmetric): the algebraic error of a
  /// sphere, cylinder or cone, integrated over the samples.
  double quadricSquaredSum(const Eigen::Matrix3d& m, const Eigen::Vector3d& b, double c) const;
};

/// Moments of unit face normals n weighted by face area a, with the face centroid c relative to
/// the same anchor: Σa·n, Σa·n⊗n, Σa·(n·c)·n. Enough for cylinder/cone axes (smallest
/// eigenvector of the normal covariance) and the cone apex (least-squares meet of the tangent
/// planes).
struct NormalMoments {
  double area = 0.0;
  Eigen::Vector3d n1 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d n2 = Eigen::Matrix3d::Zero();
  Eigen::Vector3d tangentOffset = Eigen::Vector3d::Zero();  // Σa·(n·c)·n

  void addFace(const Eigen::Vector3d& normal, const Eigen::Vector3d& centroid, double weight);
  void add(const NormalMoments& other);
  NormalMoments shifted(const Eigen::Vector3d& offset) const;

  /// An upper bound of the middle eigenvalue of n2/area, and of the centred normal covariance
  /// n2/area - m mᵀ (m = n1/area): both are at most trace - vᵀ(n2/area)v with v = m/|m|
  /// (the largest eigenvalue is at least that Rayleigh quotient). Lets the curved fitters
  /// reject a flat cluster without an eigen-solver; negative when it cannot say (no mean
  /// normal).
  double middleSpreadUpperBound() const {
    const double norm = n1.norm();
    if (!(area > 0.0) || !(norm > 0.0)) return -1.0;
    const Eigen::Vector3d v = n1 / norm;
    return (n2.trace() - v.dot(n2 * v)) / area;
  }

  /// True when the smallest eigenvalue of n2/area is certainly below `x` (> 0): the
  /// characteristic polynomial p(x) = (x-λ0)(x-λ1)(x-λ2) is positive only when λ0 < x < λ1 or
  /// x > λ2. The margin 1e-13 is far above the round-off of p (~1e-20) and of a 3x3 eigen-solver
  /// (~1e-16), and since λ1, λ2 <= 1, p(x) > 1e-13 means x - λ0 > 1e-13: an eigen-solver gives
  /// the same answer. False says nothing (ask the eigen-solver).
  bool smallestEigenvalueClearlyBelow(double x) const {
    if (!(area > 0.0)) return false;
    const Eigen::Matrix3d m = n2 / area;
    const double trace = m.trace();
    const double minors = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0) + m(0, 0) * m(2, 2) -
                          m(0, 2) * m(2, 0) + m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1);
    const double p = ((x - trace) * x + minors) * x - m.determinant();
    return p > 1e-13;
  }
};

}  // namespace primseg
