#include "boundary_smoothness.h"

namespace primseg {

BoundaryTurning::BoundaryTurning(const Mesh& mesh) : mesh_(mesh) {
  vertexEdgeOffsets_.assign(mesh.vertices.size() + 1, 0);
  for (const auto& ev : mesh.edgeVertices) {
    ++vertexEdgeOffsets_[ev[0] + 1];
    ++vertexEdgeOffsets_[ev[1] + 1];
  }
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    vertexEdgeOffsets_[v + 1] += vertexEdgeOffsets_[v];
  vertexEdges_.resize(vertexEdgeOffsets_.back());
  std::vector<uint32_t> cursor(vertexEdgeOffsets_.begin(), vertexEdgeOffsets_.end() - 1);
  for (uint32_t e = 0; e < mesh.edgeVertices.size(); ++e) {
    vertexEdges_[cursor[mesh.edgeVertices[e][0]]++] = e;
    vertexEdges_[cursor[mesh.edgeVertices[e][1]]++] = e;
  }
}

}  // namespace primseg
