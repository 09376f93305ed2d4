#include "refine.h"

#include <algorithm>
#include <cmath>

namespace primseg {
namespace {

/// How badly primitive `p` explains face `f`: mean squared distance of its corners and centroid,
/// plus a normal disagreement term scaled by the face's size (a face can sit on a surface with
/// the wrong orientation, e.g. across a sharp edge).
double faceMisfit(const Mesh& mesh, const NormalizedFrame& frame, uint32_t f, const Primitive& p) {
  const Triangle& t = mesh.faces[f];
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double sum = 0.0;
  for (uint32_t v : t) {
    const Eigen::Vector3d q = frame.toNormalized(mesh.vertices[v]);
    centroid += q;
    const double d = distanceToPrimitive(p, q);
    sum += d * d;
  }
  centroid /= 3.0;
  const double dc = distanceToPrimitive(p, centroid);
  sum = (sum + dc * dc) / 4.0;
  const double size2 = mesh.faceAreas[f] / (frame.diagonal * frame.diagonal);
  const double agreement = std::abs(mesh.faceNormals[f].dot(primitiveNormalAt(p, centroid)));
  return sum + (1.0 - agreement) * size2;
}

}  // namespace

bool refineBoundaries(const Mesh& mesh, const NormalizedFrame& frame,
                      const std::vector<Primitive>& primitives, std::vector<uint32_t>& labels) {
  constexpr int kPasses = 2;
  constexpr double kClearlyBetter = 0.25;
  constexpr double kExactFit = 1e-14;  // misfits this small are float noise on exact data
  std::vector<uint32_t> clusterSize(primitives.size(), 0);
  for (uint32_t label : labels) ++clusterSize[label];
  // A boundary clean-up, not a re-segmentation: no cluster gives away more than half of its
  // faces (else a poorly fitting cluster dissolves into its neighbours and leaves a stray
  // face or two behind as a "cluster").
  std::vector<uint32_t> minimumSize(clusterSize.size());
  for (size_t c = 0; c < clusterSize.size(); ++c)
    minimumSize[c] = std::max<uint32_t>(1, clusterSize[c] / 2);
  bool anyMoved = false;
  for (int pass = 0; pass < kPasses; ++pass) {
    bool moved = false;
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
      const uint32_t own = labels[f];
      if (clusterSize[own] <= minimumSize[own] || mesh.faceIsDegenerate[f]) continue;
      double ownMisfit = -1.0, bestMisfit = 0.0;
      uint32_t best = own;
      for (uint32_t e : mesh.faceEdges[f])
        for (uint32_t i = mesh.edgeFaceOffsets[e]; i < mesh.edgeFaceOffsets[e + 1]; ++i) {
          const uint32_t neighbour = labels[mesh.edgeFaceList[i]];
          if (neighbour == own || neighbour == best) continue;
          if (ownMisfit < 0.0) {
            ownMisfit = faceMisfit(mesh, frame, f, primitives[own]);
            if (ownMisfit <= kExactFit) break;
            bestMisfit = ownMisfit;
          }
          const double misfit = faceMisfit(mesh, frame, f, primitives[neighbour]);
          if (misfit < bestMisfit) {
            bestMisfit = misfit;
            best = neighbour;
          }
        }
      if (best != own && bestMisfit < kClearlyBetter * ownMisfit) {
        labels[f] = best;
        --clusterSize[own];
        ++clusterSize[best];
        moved = true;
      }
    }
    anyMoved = anyMoved || moved;
    if (!moved) break;
  }
  if (anyMoved) makeClustersConnected(mesh, primitives.size(), labels);
  return anyMoved;
}

void makeClustersConnected(const Mesh& mesh, size_t clusterCount, std::vector<uint32_t>& labels) {
  const uint32_t faceCount = static_cast<uint32_t>(mesh.faceCount());
  for (int round = 0; round < 4; ++round) {
    // Pieces: connected components of faces with equal labels.
    std::vector<uint32_t> piece(faceCount, UINT32_MAX), pieceSize, pieceLabel;
    std::vector<uint32_t> stack;
    for (uint32_t seed = 0; seed < faceCount; ++seed) {
      if (piece[seed] != UINT32_MAX) continue;
      const uint32_t id = static_cast<uint32_t>(pieceSize.size());
      pieceSize.push_back(0);
      pieceLabel.push_back(labels[seed]);
      piece[seed] = id;
      stack.push_back(seed);
      while (!stack.empty()) {
        const uint32_t f = stack.back();
        stack.pop_back();
        ++pieceSize[id];
        for (uint32_t e : mesh.faceEdges[f])
          for (uint32_t i = mesh.edgeFaceOffsets[e]; i < mesh.edgeFaceOffsets[e + 1]; ++i) {
            const uint32_t g = mesh.edgeFaceList[i];
            if (piece[g] == UINT32_MAX && labels[g] == labels[f]) {
              piece[g] = id;
              stack.push_back(g);
            }
          }
      }
    }
    std::vector<uint32_t> largestPiece(clusterCount, UINT32_MAX);
    for (uint32_t p = 0; p < pieceSize.size(); ++p) {
      uint32_t& largest = largestPiece[pieceLabel[p]];
      if (largest == UINT32_MAX || pieceSize[p] > pieceSize[largest]) largest = p;
    }
    if (pieceSize.size() == clusterCount) return;
    // Every stray piece joins the neighbouring label it shares most edges with.
    std::vector<std::vector<std::pair<uint32_t, uint32_t>>> contacts(pieceSize.size());
    for (size_t e = 0; e < mesh.edgeVertices.size(); ++e)
      for (uint32_t i = mesh.edgeFaceOffsets[e]; i < mesh.edgeFaceOffsets[e + 1]; ++i)
        for (uint32_t j = mesh.edgeFaceOffsets[e]; j < mesh.edgeFaceOffsets[e + 1]; ++j) {
          const uint32_t f = mesh.edgeFaceList[i], g = mesh.edgeFaceList[j];
          if (labels[f] == labels[g] || largestPiece[labels[f]] == piece[f]) continue;
          auto& list = contacts[piece[f]];
          auto it = std::find_if(list.begin(), list.end(),
                                 [&](const auto& c) { return c.first == labels[g]; });
          if (it == list.end())
            list.push_back({labels[g], 1});
          else
            ++it->second;
        }
    bool changed = false;
    for (uint32_t f = 0; f < faceCount; ++f) {
      const auto& list = contacts[piece[f]];
      if (list.empty()) continue;
      const auto best =
          std::max_element(list.begin(), list.end(), [](const auto& x, const auto& y) {
            return x.second < y.second || (x.second == y.second && x.first > y.first);
          });
      labels[f] = best->first;
      changed = true;
    }
    if (!changed) return;
  }
}

}  // namespace primseg
