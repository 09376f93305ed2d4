// Boundary smoothness of eq. 7: the change in the sum of boundary turning angles caused by a
// merge, evaluated locally — only vertices on the boundary shared by the two clusters change,
// so the cost is O(shared boundary length), not O(cluster size).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "primseg/mesh.h"

namespace primseg {

class BoundaryTurning {
 public:
  explicit BoundaryTurning(const Mesh& mesh);

  /// Turning angle of the boundary of a face set at vertex `v`: pi minus the angle between the
  /// two boundary edges that meet there (0 on a straight boundary, large on a zigzag). A vertex
  /// where the set touches itself (more than two boundary edges) counts pi/2 per edge.
  /// `inSet(face)` tells whether a face belongs to the set.
  template <class InSet>
  double turningAt(uint32_t v, const InSet& inSet) const {
    uint32_t ends[2] = {0, 0};
    int boundaryEdges = 0;
    for (uint32_t k = vertexEdgeOffsets_[v]; k < vertexEdgeOffsets_[v + 1]; ++k) {
      const uint32_t e = vertexEdges_[k];
      int inside = 0, outside = 0;
      for (uint32_t i = mesh_.edgeFaceOffsets[e]; i < mesh_.edgeFaceOffsets[e + 1]; ++i)
        (inSet(mesh_.edgeFaceList[i]) ? inside : outside)++;
      if (inside == 0 || (outside == 0 && inside > 1)) continue;
      if (boundaryEdges < 2) {
        const auto& ev = mesh_.edgeVertices[e];
        ends[boundaryEdges] = ev[0] == v ? ev[1] : ev[0];
      }
      ++boundaryEdges;
    }
    if (boundaryEdges == 0) return 0.0;
    if (boundaryEdges != 2) return boundaryEdges * kHalfPi;
    const auto a = (mesh_.vertices[ends[0]] - mesh_.vertices[v]).normalized();
    const auto b = (mesh_.vertices[ends[1]] - mesh_.vertices[v]).normalized();
    const double cosine = std::max(-1.0, std::min(1.0, a.dot(b)));
    return kPi - std::acos(cosine);
  }

  /// turningAt(v, A∪B) - turningAt(v, A) - turningAt(v, B) in one walk over the edges around
  /// `v` (the per-vertex term of eq. 7 for merging A and B), with exactly the arithmetic of three
  /// turningAt calls. `clusterOf(face)` gives a face's cluster; A and B are cluster ids.
  template <class ClusterOf>
  double mergeTurningChangeAt(uint32_t v, uint32_t a, uint32_t b,
                              const ClusterOf& clusterOf) const {
    // Sets: 0 = A∪B, 1 = A, 2 = B.
    uint32_t ends[3][2] = {{0, 0}, {0, 0}, {0, 0}};
    int boundaryEdges[3] = {0, 0, 0};
    for (uint32_t k = vertexEdgeOffsets_[v]; k < vertexEdgeOffsets_[v + 1]; ++k) {
      const uint32_t e = vertexEdges_[k];
      int inA = 0, inB = 0, total = 0;
      for (uint32_t i = mesh_.edgeFaceOffsets[e]; i < mesh_.edgeFaceOffsets[e + 1]; ++i) {
        const uint32_t c = clusterOf(mesh_.edgeFaceList[i]);
        inA += c == a;
        inB += c == b;
        ++total;
      }
      const int inside[3] = {inA + inB, inA, inB};
      for (int set = 0; set < 3; ++set) {
        const int outside = total - inside[set];
        if (inside[set] == 0 || (outside == 0 && inside[set] > 1)) continue;
        if (boundaryEdges[set] < 2) {
          const auto& ev = mesh_.edgeVertices[e];
          ends[set][boundaryEdges[set]] = ev[0] == v ? ev[1] : ev[0];
        }
        ++boundaryEdges[set];
      }
    }
    double turning[3];
    for (int set = 0; set < 3; ++set) {
      if (boundaryEdges[set] == 0) {
        turning[set] = 0.0;
      } else if (boundaryEdges[set] != 2) {
        turning[set] = boundaryEdges[set] * kHalfPi;
      } else if (set == 2 && boundaryEdges[1] == 2 && ends[2][0] == ends[1][0] &&
                 ends[2][1] == ends[1][1]) {
        // Inside a shared boundary A and B turn along the same two edges: the same angle.
        turning[set] = turning[1];
      } else {
        const auto x = (mesh_.vertices[ends[set][0]] - mesh_.vertices[v]).normalized();
        const auto y = (mesh_.vertices[ends[set][1]] - mesh_.vertices[v]).normalized();
        const double cosine = std::max(-1.0, std::min(1.0, x.dot(y)));
        turning[set] = kPi - std::acos(cosine);
      }
    }
    return turning[0] - turning[1] - turning[2];
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  static constexpr double kHalfPi = kPi / 2.0;
  const Mesh& mesh_;
  std::vector<uint32_t> vertexEdgeOffsets_;
  std::vector<uint32_t> vertexEdges_;
};

}  // namespace primseg
