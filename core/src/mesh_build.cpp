// From a triangle soup to an indexed mesh: weld, validate, face geometry, edge table with the
// faces around every edge (non-manifold ones too), components, consistent orientation, and a
// report of everything that was found or repaired.
//
// Faces are never reordered and their winding is never changed (the face order contract and
// the evaluators depend on it); only `faceNormals` are made consistent per component.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "primseg/mesh.h"

namespace primseg {
namespace {

constexpr uint32_t kNone = UINT32_MAX;

// A face is degenerate when its area is this small relative to the squared bounding-box
// diagonal (zero up to rounding for any real model), or relative to its own longest edge
// squared (a needle so thin that its normal is rounding noise).
constexpr double kDegenerateAreaPerDiagonalSquared = 1e-14;
constexpr double kDegenerateAreaPerEdgeSquared = 1e-12;

uint64_t mixBits(uint64_t value) {  // splitmix64 finaliser: spreads nearby doubles apart
  value ^= value >> 30;
  value *= 0xbf58476d1ce4e5b9ULL;
  value ^= value >> 27;
  value *= 0x94d049bb133111ebULL;
  value ^= value >> 31;
  return value;
}

uint64_t doubleBits(double value) {
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

/// -0.0 becomes +0.0 so that both weld together (they compare equal but differ in bits).
Eigen::Vector3d withoutNegativeZero(const Eigen::Vector3d& p) {
  return Eigen::Vector3d(p.x() + 0.0, p.y() + 0.0, p.z() + 0.0);
}

uint64_t hashPosition(const Eigen::Vector3d& p) {
  uint64_t hash = mixBits(doubleBits(p.x()));
  hash = mixBits(hash ^ doubleBits(p.y()));
  return mixBits(hash ^ doubleBits(p.z()));
}

/// Merges exactly identical positions among the used ones, in order of first appearance.
/// Returns the new index of every position (kNone for unused ones). The hash table holds the
/// distinct vertices only and grows with them: an STL soup has six times more positions than
/// distinct vertices, and untouched table memory is not free.
std::vector<uint32_t> weldExact(const std::vector<Eigen::Vector3d>& positions,
                                const std::vector<uint8_t>& used,
                                std::vector<Eigen::Vector3d>* vertices) {
  std::vector<uint32_t> table(1024, kNone);  // open addressing, linear probing, load <= 1/2
  size_t mask = table.size() - 1;
  std::vector<uint32_t> newIndex(positions.size(), kNone);
  vertices->clear();
  vertices->reserve(positions.size());  // address space only; pages are touched as filled
  for (size_t i = 0; i < positions.size(); ++i) {
    if (!used[i]) continue;
    const Eigen::Vector3d p = withoutNegativeZero(positions[i]);
    size_t slot = hashPosition(p) & mask;
    for (;;) {
      const uint32_t candidate = table[slot];
      if (candidate == kNone) break;
      if ((*vertices)[candidate] == p) break;
      slot = (slot + 1) & mask;
    }
    if (table[slot] != kNone) {
      newIndex[i] = table[slot];
      continue;
    }
    newIndex[i] = static_cast<uint32_t>(vertices->size());
    table[slot] = newIndex[i];
    vertices->push_back(p);
    if (2 * vertices->size() > table.size()) {
      table.assign(2 * table.size(), kNone);
      mask = table.size() - 1;
      for (uint32_t v = 0; v < vertices->size(); ++v) {
        size_t rehashed = hashPosition((*vertices)[v]) & mask;
        while (table[rehashed] != kNone) rehashed = (rehashed + 1) & mask;
        table[rehashed] = v;
      }
    }
  }
  vertices->shrink_to_fit();  // the wasm heap would keep the reserve for good
  return newIndex;
}

struct GridCell {
  int64_t x, y, z;
  bool operator<(const GridCell& other) const {
    if (x != other.x) return x < other.x;
    if (y != other.y) return y < other.y;
    return z < other.z;
  }
  bool operator==(const GridCell& other) const {
    return x == other.x && y == other.y && z == other.z;
  }
};

/// Merges vertices closer than `radius` into the earliest such vertex (greedy, in index order;
/// a vertex joins a representative, never a chain, so clusters cannot drift). Grid cells of
/// side `radius` make the search local: only the 27 cells around a vertex can hold a partner.
std::vector<uint32_t> weldWithinRadius(const std::vector<Eigen::Vector3d>& vertices,
                                       const Eigen::Vector3d& origin, double radius,
                                       std::vector<Eigen::Vector3d>* welded) {
  const size_t count = vertices.size();
  std::vector<GridCell> cellOf(count);
  for (size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d scaled = (vertices[i] - origin) / radius;
    cellOf[i] = {static_cast<int64_t>(std::floor(scaled.x())),
                 static_cast<int64_t>(std::floor(scaled.y())),
                 static_cast<int64_t>(std::floor(scaled.z()))};
  }
  std::vector<uint32_t> byCell(count);
  for (size_t i = 0; i < count; ++i) byCell[i] = static_cast<uint32_t>(i);
  std::sort(byCell.begin(), byCell.end(), [&](uint32_t a, uint32_t b) {
    return cellOf[a] == cellOf[b] ? a < b : cellOf[a] < cellOf[b];
  });

  std::vector<uint32_t> representative(count, kNone);
  const double radiusSquared = radius * radius;
  for (size_t i = 0; i < count; ++i) {
    uint32_t best = static_cast<uint32_t>(i);
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        for (int64_t dz = -1; dz <= 1; ++dz) {
          const GridCell cell{cellOf[i].x + dx, cellOf[i].y + dy, cellOf[i].z + dz};
          auto it = std::lower_bound(byCell.begin(), byCell.end(), cell,
                                     [&](uint32_t v, const GridCell& c) { return cellOf[v] < c; });
          for (; it != byCell.end() && cellOf[*it] == cell && *it < best; ++it) {
            const uint32_t other = *it;
            if (representative[other] == other &&
                (vertices[other] - vertices[i]).squaredNorm() <= radiusSquared) {
              best = other;
              break;  // cells list vertices in index order: the first hit is the earliest
            }
          }
        }
      }
    }
    representative[i] = best;
  }
  std::vector<uint32_t> newIndex(count, kNone);
  welded->clear();
  for (size_t i = 0; i < count; ++i) {
    if (representative[i] == i) {
      newIndex[i] = static_cast<uint32_t>(welded->size());
      welded->push_back(vertices[i]);
    }
  }
  for (size_t i = 0; i < count; ++i) newIndex[i] = newIndex[representative[i]];
  return newIndex;
}

bool isCollapsed(const Triangle& t) {
  return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
}

void computeBoundingBox(Mesh* mesh) {
  mesh->bboxMin = mesh->vertices.front();
  mesh->bboxMax = mesh->vertices.front();
  for (const Eigen::Vector3d& v : mesh->vertices) {
    mesh->bboxMin = mesh->bboxMin.cwiseMin(v);
    mesh->bboxMax = mesh->bboxMax.cwiseMax(v);
  }
}

/// Areas, unit normals (as wound in the input) and degeneracy.
void computeFaceGeometry(Mesh* mesh, const std::vector<uint8_t>& collapsed) {
  const size_t faceCount = mesh->faces.size();
  const double diagonal = mesh->bboxDiagonal();
  const double minimumArea = kDegenerateAreaPerDiagonalSquared * diagonal * diagonal;
  mesh->faceNormals.assign(faceCount, Eigen::Vector3d::Zero());
  mesh->faceAreas.assign(faceCount, 0.0);
  mesh->faceIsDegenerate.assign(faceCount, 0);
  for (size_t f = 0; f < faceCount; ++f) {
    const Triangle& t = mesh->faces[f];
    const Eigen::Vector3d& a = mesh->vertices[t[0]];
    const Eigen::Vector3d& b = mesh->vertices[t[1]];
    const Eigen::Vector3d& c = mesh->vertices[t[2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double area = 0.5 * cross.norm();
    const double longestEdgeSquared =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    mesh->faceAreas[f] = area;
    if (collapsed[f] || area <= minimumArea ||
        area <= kDegenerateAreaPerEdgeSquared * longestEdgeSquared) {
      mesh->faceIsDegenerate[f] = 1;
      ++mesh->repairs.degenerateFaces;
    } else {
      mesh->faceNormals[f] = cross / (2.0 * area);
    }
  }
}

/// Faces with the same three vertices (in any order or winding) as an earlier face. Such a face
/// shares its first edge with the earlier one, so only that edge's few faces need comparing.
size_t countDuplicateFaces(const Mesh& mesh) {
  size_t duplicates = 0;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    Triangle sorted = mesh.faces[f];
    std::sort(sorted.begin(), sorted.end());
    const uint32_t e = mesh.faceEdges[f][0];
    for (uint32_t i = mesh.edgeFaceOffsets[e]; i < mesh.edgeFaceOffsets[e + 1]; ++i) {
      const uint32_t g = mesh.edgeFaceList[i];
      if (g >= f) break;  // the list is ascending: only earlier faces count
      Triangle other = mesh.faces[g];
      std::sort(other.begin(), other.end());
      if (other == sorted) {
        ++duplicates;
        break;
      }
    }
  }
  return duplicates;
}

/// Undirected edges numbered in (lower vertex, higher vertex) order, each with the ascending
/// list of distinct faces around it. Bucketing by the lower vertex keeps this linear: each
/// bucket holds only the few edges of one vertex.
void buildEdgeTable(Mesh* mesh) {
  const size_t faceCount = mesh->faces.size();
  const size_t vertexCount = mesh->vertices.size();
  std::vector<uint32_t> bucketStart(vertexCount + 1, 0);
  for (const Triangle& t : mesh->faces) {
    for (int k = 0; k < 3; ++k) ++bucketStart[std::min(t[k], t[(k + 1) % 3]) + 1];
  }
  for (size_t v = 0; v < vertexCount; ++v) bucketStart[v + 1] += bucketStart[v];
  // Entry = higher vertex << 32 | corner slot (3f + k): sorting a bucket groups each edge and
  // lists its faces in ascending order.
  std::vector<uint64_t> entries(3 * faceCount);
  std::vector<uint32_t> fill(bucketStart.begin(), bucketStart.end() - 1);
  for (size_t f = 0; f < faceCount; ++f) {
    const Triangle& t = mesh->faces[f];
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k];
      const uint32_t b = t[(k + 1) % 3];
      entries[fill[std::min(a, b)]++] =
          (static_cast<uint64_t>(std::max(a, b)) << 32) | static_cast<uint64_t>(3 * f + k);
    }
  }
  mesh->faceEdges.assign(faceCount, {kNone, kNone, kNone});
  mesh->edgeVertices.clear();
  mesh->edgeFaceOffsets.assign(1, 0);
  mesh->edgeFaceList.clear();
  mesh->edgeVertices.reserve(3 * faceCount / 2 + 1);
  mesh->edgeFaceOffsets.reserve(3 * faceCount / 2 + 2);
  mesh->edgeFaceList.reserve(3 * faceCount);
  for (size_t lower = 0; lower < vertexCount; ++lower) {
    const auto begin = entries.begin() + bucketStart[lower];
    const auto end = entries.begin() + bucketStart[lower + 1];
    std::sort(begin, end);
    for (auto it = begin; it != end;) {
      const uint32_t higher = static_cast<uint32_t>(*it >> 32);
      const uint32_t edge = static_cast<uint32_t>(mesh->edgeVertices.size());
      mesh->edgeVertices.push_back({static_cast<uint32_t>(lower), higher});
      uint32_t lastFace = kNone;
      for (; it != end && static_cast<uint32_t>(*it >> 32) == higher; ++it) {
        const uint32_t slot = static_cast<uint32_t>(*it & 0xffffffffu);
        const uint32_t face = slot / 3;
        mesh->faceEdges[face][slot % 3] = edge;
        if (face != lastFace) mesh->edgeFaceList.push_back(face);
        lastFace = face;
      }
      mesh->edgeFaceOffsets.push_back(static_cast<uint32_t>(mesh->edgeFaceList.size()));
    }
  }
}

/// Faces of each edge that are real triangles (not collapsed to a segment or a point).
std::vector<uint32_t> countProperFacesPerEdge(const Mesh& mesh,
                                              const std::vector<uint8_t>& collapsed) {
  const size_t edgeCount = mesh.edgeVertices.size();
  std::vector<uint32_t> properFaces(edgeCount, 0);
  for (size_t e = 0; e < edgeCount; ++e) {
    for (uint32_t i = mesh.edgeFaceOffsets[e]; i < mesh.edgeFaceOffsets[e + 1]; ++i) {
      properFaces[e] += collapsed[mesh.edgeFaceList[i]] ? 0 : 1;
    }
  }
  return properFaces;
}

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];  // path halving
    x = parent[x];
  }
  return x;
}

/// Components through shared edges, numbered in order of their first face.
void computeComponents(Mesh* mesh) {
  const size_t faceCount = mesh->faces.size();
  std::vector<uint32_t> parent(faceCount);
  for (size_t f = 0; f < faceCount; ++f) parent[f] = static_cast<uint32_t>(f);
  for (size_t e = 0; e + 1 < mesh->edgeFaceOffsets.size(); ++e) {
    const uint32_t begin = mesh->edgeFaceOffsets[e];
    for (uint32_t i = begin + 1; i < mesh->edgeFaceOffsets[e + 1]; ++i) {
      const uint32_t a = findRoot(parent, mesh->edgeFaceList[begin]);
      const uint32_t b = findRoot(parent, mesh->edgeFaceList[i]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<uint32_t> componentOfRoot(faceCount, kNone);
  mesh->faceComponent.assign(faceCount, 0);
  mesh->componentCount = 0;
  for (size_t f = 0; f < faceCount; ++f) {
    const uint32_t root = findRoot(parent, static_cast<uint32_t>(f));
    if (componentOfRoot[root] == kNone) componentOfRoot[root] = mesh->componentCount++;
    mesh->faceComponent[f] = componentOfRoot[root];
  }
}

/// True when face f runs along edge e from its lower to its higher vertex.
bool runsUpward(const Mesh& mesh, uint32_t f, uint32_t e) {
  for (int k = 0; k < 3; ++k) {
    if (mesh.faceEdges[f][k] == e) return mesh.faces[f][k] < mesh.faces[f][(k + 1) % 3];
  }
  return true;
}

/// Consistent orientation: breadth-first across manifold edges (two neighbours that traverse
/// their shared edge in the same direction disagree). In each region the majority keeps its
/// winding and the minority's normals are flipped; a non-orientable region keeps the first
/// assignment. Non-manifold edges do not propagate: which side is "consistent" there is
/// undefined.
void orientNormals(Mesh* mesh, const std::vector<uint8_t>& collapsed,
                   const std::vector<uint32_t>& properFaces) {
  const size_t faceCount = mesh->faces.size();
  std::vector<int8_t> sign(faceCount, 0);
  std::vector<uint32_t> region;
  for (size_t seed = 0; seed < faceCount; ++seed) {
    if (sign[seed] != 0 || collapsed[seed]) continue;
    region.clear();
    region.push_back(static_cast<uint32_t>(seed));
    sign[seed] = 1;
    size_t flipped = 0;
    for (size_t next = 0; next < region.size(); ++next) {
      const uint32_t f = region[next];
      for (int k = 0; k < 3; ++k) {
        const uint32_t e = mesh->faceEdges[f][k];
        if (properFaces[e] != 2) continue;
        uint32_t neighbour = kNone;
        for (uint32_t i = mesh->edgeFaceOffsets[e]; i < mesh->edgeFaceOffsets[e + 1]; ++i) {
          const uint32_t g = mesh->edgeFaceList[i];
          if (g != f && !collapsed[g]) neighbour = g;
        }
        if (neighbour == kNone || sign[neighbour] != 0) continue;
        const bool agrees = runsUpward(*mesh, f, e) != runsUpward(*mesh, neighbour, e);
        sign[neighbour] = static_cast<int8_t>(agrees ? sign[f] : -sign[f]);
        flipped += sign[neighbour] < 0 ? 1 : 0;
        region.push_back(neighbour);
      }
    }
    const bool invertRegion = 2 * flipped > region.size();
    for (const uint32_t f : region) {
      if (invertRegion) sign[f] = static_cast<int8_t>(-sign[f]);
      if (sign[f] < 0) {
        mesh->faceNormals[f] = -mesh->faceNormals[f];
        ++mesh->repairs.flippedFaces;
      }
    }
  }
}

}  // namespace

Expected<Mesh> buildMesh(const TriangleSoup& soup, const WeldOptions& options,
                         const std::string& nameForMessages) {
  const std::string& name = nameForMessages;
  if (!std::isfinite(options.relativeTolerance) || options.relativeTolerance < 0.0) {
    return Error{ErrorCode::kInvalidOption,
                 name + ": weld tolerance must be a finite number >= 0, got " +
                     std::to_string(options.relativeTolerance)};
  }
  if (soup.triangles.empty()) return Error{ErrorCode::kNoFaces, name + ": the mesh has no faces"};
  const size_t positionCount = soup.positions.size();
  if (positionCount >= kNone || soup.triangles.size() >= kNone / 3) {
    return Error{ErrorCode::kInvalidOption, name + ": mesh too large (more than 2^32 elements)"};
  }
  for (size_t i = 0; i < positionCount; ++i) {
    if (!soup.positions[i].allFinite()) {
      return Error{ErrorCode::kNonFiniteCoordinate,
                   name + ": vertex " + std::to_string(i) + " has a non-finite coordinate"};
    }
  }
  std::vector<uint8_t> used(positionCount, 0);
  for (size_t t = 0; t < soup.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t index = soup.triangles[t][k];
      if (index >= positionCount) {
        return Error{ErrorCode::kIndexOutOfRange, name + ": triangle " + std::to_string(t) +
                                                      " refers to vertex " + std::to_string(index) +
                                                      " but there are only " +
                                                      std::to_string(positionCount) + " vertices"};
      }
      used[index] = 1;
    }
  }

  Mesh mesh;
  mesh.repairs.inputVertices = positionCount;
  std::vector<uint32_t> newIndex = weldExact(soup.positions, used, &mesh.vertices);
  size_t usedCount = 0;
  for (const uint8_t u : used) usedCount += u;
  mesh.repairs.unusedVertices = positionCount - usedCount;
  computeBoundingBox(&mesh);
  const double weldRadius = options.relativeTolerance * mesh.bboxDiagonal();
  if (weldRadius > 0.0) {
    std::vector<Eigen::Vector3d> welded;
    const std::vector<uint32_t> nearIndex =
        weldWithinRadius(mesh.vertices, mesh.bboxMin, weldRadius, &welded);
    for (uint32_t& index : newIndex) {
      if (index != kNone) index = nearIndex[index];
    }
    mesh.vertices = std::move(welded);
    computeBoundingBox(&mesh);
  }
  mesh.repairs.weldedVertices = usedCount - mesh.vertices.size();

  mesh.faces.resize(soup.triangles.size());
  std::vector<uint8_t> collapsed(soup.triangles.size(), 0);
  for (size_t f = 0; f < soup.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) mesh.faces[f][k] = newIndex[soup.triangles[f][k]];
    collapsed[f] = isCollapsed(mesh.faces[f]) ? 1 : 0;
  }

  computeFaceGeometry(&mesh, collapsed);
  if (mesh.repairs.degenerateFaces == mesh.faces.size()) {
    return Error{ErrorCode::kNoFaces, name + ": all " + std::to_string(mesh.faces.size()) +
                                          " faces are degenerate (zero area)"};
  }
  buildEdgeTable(&mesh);
  mesh.repairs.duplicateFaces = countDuplicateFaces(mesh);
  const std::vector<uint32_t> properFaces = countProperFacesPerEdge(mesh, collapsed);
  for (size_t e = 0; e < properFaces.size(); ++e) {
    if (mesh.edgeVertices[e][0] == mesh.edgeVertices[e][1]) continue;  // from collapsed faces
    if (properFaces[e] == 1) ++mesh.repairs.boundaryEdges;
    if (properFaces[e] >= 3) ++mesh.repairs.nonManifoldEdges;
  }
  computeComponents(&mesh);
  orientNormals(&mesh, collapsed, properFaces);
  return mesh;
}

}  // namespace primseg
