#include "cluster_stats.h"

#include <Eigen/Geometry>

namespace primseg {

NormalizedFrame NormalizedFrame::ofMesh(const Mesh& mesh) {
  NormalizedFrame frame;
  frame.center = 0.5 * (mesh.bboxMin + mesh.bboxMax);
  const double diagonal = mesh.bboxDiagonal();
  frame.diagonal = diagonal > 0.0 ? diagonal : 1.0;
  return frame;
}

ClusterStats ClusterStats::ofFace(const Mesh& mesh, uint32_t face, const NormalizedFrame& frame) {
  ClusterStats stats;
  stats.faceCount = 1;
  const Triangle& t = mesh.faces[face];
  const Eigen::Vector3d a = frame.toNormalized(mesh.vertices[t[0]]);
  const Eigen::Vector3d b = frame.toNormalized(mesh.vertices[t[1]]);
  const Eigen::Vector3d c = frame.toNormalized(mesh.vertices[t[2]]);
  const Eigen::Vector3d centroid = (a + b + c) / 3.0;
  stats.anchor = centroid;
  const double area = 0.5 * (b - a).cross(c - a).norm();
  if (area <= 0.0 || mesh.faceIsDegenerate[face]) return stats;
  // Degree-3 rule: vertices 1/20, edge midpoints 2/15, barycentre 9/20 of the area (eq. 3's
  // samples, weighted so the sums are integrals over the surface).
  const Eigen::Vector3d qa = a - centroid, qb = b - centroid, qc = c - centroid;
  const double wVertex = area / 20.0, wMid = area * 2.0 / 15.0, wCentre = area * 9.0 / 20.0;
  stats.positions.addPoint(qa, wVertex);
  stats.positions.addPoint(qb, wVertex);
  stats.positions.addPoint(qc, wVertex);
  stats.positions.addPoint(0.5 * (qa + qb), wMid);
  stats.positions.addPoint(0.5 * (qb + qc), wMid);
  stats.positions.addPoint(0.5 * (qc + qa), wMid);
  stats.positions.addPoint(Eigen::Vector3d::Zero(), wCentre);
  stats.normals.addFace(mesh.faceNormals[face], Eigen::Vector3d::Zero(), area);
  return stats;
}

void ClusterStats::absorb(const ClusterStats& other) {
  const Eigen::Vector3d offset = anchor - other.anchor;
  positions.add(other.positions.shifted(offset));
  normals.add(other.normals.shifted(offset));
  faceCount += other.faceCount;
}

ClusterStats ClusterStats::merged(const ClusterStats& a, const ClusterStats& b) {
  ClusterStats out = a.faceCount >= b.faceCount ? a : b;
  out.absorb(a.faceCount >= b.faceCount ? b : a);
  return out;
}

Eigen::Vector3d ClusterStats::centroid() const {
  if (positions.s0 <= 0.0) return anchor;
  return anchor + positions.s1 / positions.s0;
}

}  // namespace primseg
