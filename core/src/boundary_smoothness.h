// Boundary smoothness of eq. 7: the change in the sum of boundary turning angles caused by a
// merge, evaluated locally — only vertices on the boundary shared by the two clusters change,
// so the cost is O(shared boundary length), not O(cluster size).
#pragma once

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

 private:
  static constexpr double kPi = 3.14159265358979323846;
  static constexpr double kHalfPi = kPi / 2.0;
  const Mesh& mesh_;
  std::vector<uint32_t> vertexEdgeOffsets_;
  std::vector<uint32_t> vertexEdges_;
};

}  // namespace primseg
