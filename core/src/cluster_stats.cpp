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
  const Triangle& t = mesh.faces[face];
  stats.anchor =
      (frame.toNormalized(mesh.vertices[t[0]]) + frame.toNormalized(mesh.vertices[t[1]]) +
       frame.toNormalized(mesh.vertices[t[2]])) /
      3.0;
  stats.addFace(mesh, face, frame);
  return stats;
}

void ClusterStats::addFace(const Mesh& mesh, uint32_t face, const NormalizedFrame& frame) {
  ++faceCount;
  if (mesh.faceIsDegenerate[face]) return;
  const Triangle& t = mesh.faces[face];
  const Eigen::Vector3d a = frame.toNormalized(mesh.vertices[t[0]]) - anchor;
  const Eigen::Vector3d b = frame.toNormalized(mesh.vertices[t[1]]) - anchor;
  const Eigen::Vector3d c = frame.toNormalized(mesh.vertices[t[2]]) - anchor;
  const double area = 0.5 * (b - a).cross(c - a).norm();
  if (!(area > 0.0)) return;
  // Degree-3 rule: vertices 1/20, edge midpoints 2/15, barycentre 9/20 of the area (eq. 3's
  // samples, weighted so the sums are integrals over the surface).
  const Eigen::Vector3d centroid = (a + b + c) / 3.0;
  const double wVertex = area / 20.0, wMid = area * 2.0 / 15.0, wCentre = area * 9.0 / 20.0;
  positions.addPoint(a, wVertex);
  positions.addPoint(b, wVertex);
  positions.addPoint(c, wVertex);
  positions.addPoint(0.5 * (a + b), wMid);
  positions.addPoint(0.5 * (b + c), wMid);
  positions.addPoint(0.5 * (c + a), wMid);
  positions.addPoint(centroid, wCentre);
  normals.addFace(mesh.faceNormals[face], centroid, area);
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
