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

  double third(int i, int j, int k) const;
  double fourth(int i, int j, int k, int l) const;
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
};

}  // namespace primseg
