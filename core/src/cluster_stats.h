// Sufficient statistics of a cluster of faces: everything the fitters need, additive under
// merging (paper §4.1; DESIGN "Fitting").
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "moments.h"
#include "primseg/mesh.h"

namespace primseg {

/// Maps model coordinates to a unit-diagonal frame centred on the bounding box, so that errors
/// and tolerances are scale-free (DESIGN "Clustering": E_fit divided by the squared diagonal).
struct NormalizedFrame {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double diagonal = 1.0;

  static NormalizedFrame ofMesh(const Mesh& mesh);
  Eigen::Vector3d toNormalized(const Eigen::Vector3d& p) const { return (p - center) / diagonal; }
  Eigen::Vector3d toModel(const Eigen::Vector3d& q) const { return center + q * diagonal; }
};

struct ClusterStats {
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // normalized coordinates
  PositionMoments positions;                         // quadrature samples, relative to anchor
  NormalMoments normals;                             // face normals, centroids relative to anchor
  uint32_t faceCount = 0;

  /// Statistics of one face (7-point quadrature, exact for cubics over the triangle).
  static ClusterStats ofFace(const Mesh& mesh, uint32_t face, const NormalizedFrame& frame);

  /// Adds one face's samples straight to these sums, relative to the current anchor (no
  /// re-anchoring: for summing many faces into one cluster in a single pass).
  void addFace(const Mesh& mesh, uint32_t face, const NormalizedFrame& frame);

  /// Add `other` (re-anchored onto this cluster's anchor).
  void absorb(const ClusterStats& other);
  /// The union of two clusters, anchored at the anchor of the one with more faces.
  static ClusterStats merged(const ClusterStats& a, const ClusterStats& b);

  double area() const { return positions.s0; }
  Eigen::Vector3d centroid() const;  // normalized coordinates
};

}  // namespace primseg
