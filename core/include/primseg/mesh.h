// Triangle meshes: reading STL/OBJ/OFF into a soup, then welding it into an indexed mesh with
// face adjacency, components and a repair report.
//
// Face order contract: every per-face array (here and in every result) is in the input's
// triangle order; an OBJ/OFF polygon with n corners becomes n-2 consecutive triangles in place.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "primseg/status.h"

namespace primseg {

using Triangle = std::array<uint32_t, 3>;

/// What a reader produces: positions and triangles exactly as the file has them, in file order.
/// STL gives three fresh positions per facet; OBJ/OFF give their indexed vertices.
struct TriangleSoup {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Triangle> triangles;
};

enum class MeshFormat { kStl, kObj, kOff };

/// Format from a file name's extension (case-insensitive .stl/.obj/.off).
Expected<MeshFormat> meshFormatFromName(const std::string& fileName);

/// Read a mesh file. Errors name the file and, where it applies, the line or byte offset.
Expected<TriangleSoup> readMeshFile(const std::string& path);

/// Read a mesh from bytes in memory (the wasm build hands bytes). `nameForMessages` is used in
/// error messages and, when `format` is not given, to pick the format by extension.
Expected<TriangleSoup> readMeshBytes(const uint8_t* bytes, size_t size, MeshFormat format,
                                     const std::string& nameForMessages);
Expected<TriangleSoup> readMeshBytes(const uint8_t* bytes, size_t size,
                                     const std::string& nameForMessages);

/// What building the mesh found and fixed. Counts, never silent.
struct RepairReport {
  size_t inputVertices = 0;   // positions in the file
  size_t weldedVertices = 0;  // positions merged into an identical (or, with a tolerance, near) one
  size_t unusedVertices = 0;  // vertices no triangle refers to
  size_t degenerateFaces = 0;   // zero-area triangles (kept in place, labelled with a neighbour)
  size_t duplicateFaces = 0;    // same three vertices as an earlier triangle (kept, flagged)
  size_t nonManifoldEdges = 0;  // edges with three or more faces
  size_t boundaryEdges = 0;     // edges with one face
  size_t flippedFaces = 0;      // faces whose orientation disagrees with their component's
};

struct WeldOptions {
  /// 0 = weld exactly identical positions only; > 0 = also weld positions closer than
  /// `tolerance * bbox diagonal`.
  double relativeTolerance = 0.0;
};

/// An indexed triangle mesh with face adjacency. Built once, read-only afterwards.
struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> faces;               // input order
  std::vector<Eigen::Vector3d> faceNormals;  // unit, orientation made consistent per component
                                             // where the surface is orientable; zero if degenerate
  std::vector<double> faceAreas;
  std::vector<uint8_t> faceIsDegenerate;  // 1 for zero-area faces

  /// Undirected edges: `edgeVertices[e]` (sorted pair) and the faces around each edge in CSR
  /// form: faces of edge e are `edgeFaceList[edgeFaceOffsets[e] .. edgeFaceOffsets[e+1])`.
  std::vector<std::array<uint32_t, 2>> edgeVertices;
  std::vector<uint32_t> edgeFaceOffsets;
  std::vector<uint32_t> edgeFaceList;
  /// `faceEdges[f][k]` is the edge from corner k to corner (k+1)%3 of face f.
  std::vector<std::array<uint32_t, 3>> faceEdges;

  std::vector<uint32_t> faceComponent;  // connected component id per face (through shared edges)
  uint32_t componentCount = 0;

  Eigen::Vector3d bboxMin = Eigen::Vector3d::Zero();
  Eigen::Vector3d bboxMax = Eigen::Vector3d::Zero();
  double bboxDiagonal() const { return (bboxMax - bboxMin).norm(); }

  RepairReport repairs;

  size_t faceCount() const { return faces.size(); }
  size_t vertexCount() const { return vertices.size(); }
};

/// Weld, validate and build adjacency. Fails on non-finite coordinates (naming the vertex),
/// out-of-range indices, or when no non-degenerate face remains.
Expected<Mesh> buildMesh(const TriangleSoup& soup, const WeldOptions& options,
                         const std::string& nameForMessages);

}  // namespace primseg
