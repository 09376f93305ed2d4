// buildMesh: welding, edge table (with non-manifold edges), components, degenerate and
// duplicate faces, consistent orientation, and the repair report.
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "primseg/mesh.h"
#include "primseg/status.h"

namespace primseg {
namespace {

/// Unit cube corners: corner i = (i & 1, i >> 1 & 1, i >> 2 & 1).
Eigen::Vector3d cubeCorner(uint32_t i) {
  return Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1);
}

/// Twelve outward-wound triangles of the unit cube, two per side.
const std::vector<Triangle> kCubeTriangles = {
    {0, 2, 3}, {0, 3, 1},  // z = 0
    {4, 5, 7}, {4, 7, 6},  // z = 1
    {0, 1, 5}, {0, 5, 4},  // y = 0
    {2, 6, 7}, {2, 7, 3},  // y = 1
    {0, 4, 6}, {0, 6, 2},  // x = 0
    {1, 3, 7}, {1, 7, 5},  // x = 1
};

/// The cube as STL has it: three fresh positions per facet, nothing shared.
TriangleSoup cubeAsStlSoup() {
  TriangleSoup soup;
  for (const Triangle& t : kCubeTriangles) {
    const uint32_t first = static_cast<uint32_t>(soup.positions.size());
    for (const uint32_t corner : t) soup.positions.push_back(cubeCorner(corner));
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  return soup;
}

TriangleSoup indexedCube() {
  TriangleSoup soup;
  for (uint32_t i = 0; i < 8; ++i) soup.positions.push_back(cubeCorner(i));
  soup.triangles = kCubeTriangles;
  return soup;
}

Mesh buildOrFail(const TriangleSoup& soup, const WeldOptions& options = WeldOptions{}) {
  auto result = buildMesh(soup, options, "test.mesh");
  EXPECT_TRUE(result.ok()) << result.error().message;
  return result.ok() ? std::move(result.value()) : Mesh{};
}

Eigen::Vector3d cubeCentre() {
  return Eigen::Vector3d(0.5, 0.5, 0.5);
}

TEST(BuildMesh, StlCubeWeldsToEightVerticesAndEighteenEdges) {
  const Mesh mesh = buildOrFail(cubeAsStlSoup());
  EXPECT_EQ(mesh.faceCount(), 12u);
  EXPECT_EQ(mesh.vertexCount(), 8u);
  EXPECT_EQ(mesh.edgeVertices.size(), 18u);
  EXPECT_EQ(mesh.componentCount, 1u);
  EXPECT_EQ(mesh.repairs.inputVertices, 36u);
  EXPECT_EQ(mesh.repairs.weldedVertices, 28u);
  EXPECT_EQ(mesh.repairs.unusedVertices, 0u);
  EXPECT_EQ(mesh.repairs.boundaryEdges, 0u);
  EXPECT_EQ(mesh.repairs.nonManifoldEdges, 0u);
  EXPECT_EQ(mesh.repairs.degenerateFaces, 0u);
  EXPECT_EQ(mesh.repairs.duplicateFaces, 0u);
  EXPECT_EQ(mesh.repairs.flippedFaces, 0u);
  EXPECT_NEAR(mesh.bboxDiagonal(), std::sqrt(3.0), 1e-12);
  double totalArea = 0;
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    totalArea += mesh.faceAreas[f];
    // Outward: the normal points away from the centre.
    const Eigen::Vector3d outward = mesh.vertices[mesh.faces[f][0]] - cubeCentre();
    EXPECT_GT(mesh.faceNormals[f].dot(outward), 0.0) << "face " << f;
    EXPECT_NEAR(mesh.faceNormals[f].norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR(totalArea, 6.0, 1e-12);
}

TEST(BuildMesh, EdgeTableIsConsistentWithFaces) {
  const Mesh mesh = buildOrFail(cubeAsStlSoup());
  ASSERT_EQ(mesh.edgeFaceOffsets.size(), mesh.edgeVertices.size() + 1);
  ASSERT_EQ(mesh.edgeFaceOffsets.back(), mesh.edgeFaceList.size());
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t e = mesh.faceEdges[f][k];
      ASSERT_LT(e, mesh.edgeVertices.size());
      const uint32_t a = mesh.faces[f][k];
      const uint32_t b = mesh.faces[f][(k + 1) % 3];
      EXPECT_EQ(mesh.edgeVertices[e][0], std::min(a, b));
      EXPECT_EQ(mesh.edgeVertices[e][1], std::max(a, b));
      bool listed = false;
      for (uint32_t i = mesh.edgeFaceOffsets[e]; i < mesh.edgeFaceOffsets[e + 1]; ++i) {
        listed = listed || mesh.edgeFaceList[i] == f;
      }
      EXPECT_TRUE(listed) << "face " << f << " missing from edge " << e;
    }
  }
  for (size_t e = 0; e < mesh.edgeVertices.size(); ++e) {
    EXPECT_EQ(mesh.edgeFaceOffsets[e + 1] - mesh.edgeFaceOffsets[e], 2u);
  }
}

TEST(BuildMesh, FacesKeepInputOrderAndWinding) {
  const TriangleSoup soup = indexedCube();
  const Mesh mesh = buildOrFail(soup);
  ASSERT_EQ(mesh.faceCount(), soup.triangles.size());
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(mesh.vertices[mesh.faces[f][k]], soup.positions[soup.triangles[f][k]]);
    }
  }
}

TEST(BuildMesh, NegativeZeroWeldsWithZero) {
  TriangleSoup soup;
  soup.positions = {{0.0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.0, -0.0, 0}, {0, 1, 0}, {-1, 0, 0}};
  soup.triangles = {{0, 1, 2}, {3, 4, 5}};
  const Mesh mesh = buildOrFail(soup);
  EXPECT_EQ(mesh.vertexCount(), 4u);
  EXPECT_EQ(mesh.componentCount, 1u);
}

TEST(BuildMesh, ThreeFacesOnOneEdgeAreNonManifold) {
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  soup.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const Mesh mesh = buildOrFail(soup);
  EXPECT_EQ(mesh.repairs.nonManifoldEdges, 1u);
  EXPECT_EQ(mesh.repairs.boundaryEdges, 6u);
  EXPECT_EQ(mesh.edgeVertices.size(), 7u);
  const uint32_t shared = mesh.faceEdges[0][0];
  EXPECT_EQ(mesh.faceEdges[1][0], shared);
  EXPECT_EQ(mesh.faceEdges[2][0], shared);
  ASSERT_EQ(mesh.edgeFaceOffsets[shared + 1] - mesh.edgeFaceOffsets[shared], 3u);
  EXPECT_EQ(mesh.edgeFaceList[mesh.edgeFaceOffsets[shared]], 0u);
  EXPECT_EQ(mesh.edgeFaceList[mesh.edgeFaceOffsets[shared] + 2], 2u);
  EXPECT_EQ(mesh.componentCount, 1u);
}

TEST(BuildMesh, SeparatePartsAreSeparateComponents) {
  TriangleSoup soup = indexedCube();
  const size_t offset = soup.positions.size();
  for (uint32_t i = 0; i < 8; ++i)
    soup.positions.push_back(cubeCorner(i) + Eigen::Vector3d(3, 0, 0));
  // The second cube's faces interleave with the first's: components follow connectivity only.
  std::vector<Triangle> triangles;
  for (const Triangle& t : kCubeTriangles) {
    triangles.push_back(t);
    triangles.push_back({static_cast<uint32_t>(t[0] + offset), static_cast<uint32_t>(t[1] + offset),
                         static_cast<uint32_t>(t[2] + offset)});
  }
  soup.triangles = triangles;
  const Mesh mesh = buildOrFail(soup);
  EXPECT_EQ(mesh.componentCount, 2u);
  for (size_t f = 0; f < mesh.faceCount(); ++f) EXPECT_EQ(mesh.faceComponent[f], f % 2);
  EXPECT_EQ(mesh.edgeVertices.size(), 36u);
  EXPECT_NEAR(mesh.bboxDiagonal(), std::sqrt(16.0 + 1 + 1), 1e-12);
}

TEST(BuildMesh, DegenerateFacesAreCountedAndKept) {
  TriangleSoup soup = indexedCube();
  soup.positions.push_back({2, 0, 0});
  soup.positions.push_back({3, 0, 0});
  soup.triangles.push_back({1, 8, 9});  // collinear: zero area, three distinct vertices
  soup.triangles.push_back({0, 0, 1});  // collapsed: a repeated vertex
  const Mesh mesh = buildOrFail(soup);
  EXPECT_EQ(mesh.faceCount(), 14u);
  EXPECT_EQ(mesh.repairs.degenerateFaces, 2u);
  EXPECT_TRUE(mesh.faceIsDegenerate[12]);
  EXPECT_TRUE(mesh.faceIsDegenerate[13]);
  EXPECT_FALSE(mesh.faceIsDegenerate[0]);
  EXPECT_EQ(mesh.faceNormals[12], Eigen::Vector3d::Zero());
  EXPECT_EQ(mesh.faceNormals[13], Eigen::Vector3d::Zero());
  // The collapsed face does not make the cube edge 0-1 non-manifold, nor does it flip anything.
  EXPECT_EQ(mesh.repairs.nonManifoldEdges, 0u);
  EXPECT_EQ(mesh.repairs.flippedFaces, 0u);
}

TEST(BuildMesh, AllDegenerateIsNoFaces) {
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  soup.triangles = {{0, 1, 2}, {0, 0, 1}};
  auto result = buildMesh(soup, WeldOptions{}, "line.obj");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kNoFaces);
  EXPECT_EQ(result.error().message.rfind("line.obj", 0), 0u);
}

TEST(BuildMesh, DuplicateFacesAreCounted) {
  TriangleSoup soup = indexedCube();
  soup.triangles.push_back({3, 0, 2});  // face 0 again, rotated
  soup.triangles.push_back({0, 3, 2});  // face 0 again, opposite winding
  const Mesh mesh = buildOrFail(soup);
  EXPECT_EQ(mesh.repairs.duplicateFaces, 2u);
  EXPECT_EQ(mesh.faceCount(), 14u);
}

TEST(BuildMesh, FlippedFaceGetsAConsistentNormalButKeepsItsWinding) {
  TriangleSoup soup = indexedCube();
  std::swap(soup.triangles[5][1], soup.triangles[5][2]);  // wound inward now
  const Mesh mesh = buildOrFail(soup);
  EXPECT_EQ(mesh.repairs.flippedFaces, 1u);
  EXPECT_EQ(mesh.faces[5], (Triangle{0, 4, 5}));  // the stored winding is the input's
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d outward = mesh.vertices[mesh.faces[f][0]] - cubeCentre();
    EXPECT_GT(mesh.faceNormals[f].dot(outward), 0.0) << "face " << f;
  }
}

TEST(BuildMesh, MajorityWindingWinsPerComponent) {
  TriangleSoup soup = indexedCube();
  for (size_t f = 0; f < 11; ++f) std::swap(soup.triangles[f][1], soup.triangles[f][2]);
  const Mesh mesh = buildOrFail(soup);
  EXPECT_EQ(mesh.repairs.flippedFaces, 1u);
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d outward = mesh.vertices[mesh.faces[f][0]] - cubeCentre();
    EXPECT_LT(mesh.faceNormals[f].dot(outward), 0.0) << "face " << f;  // the inward majority
  }
}

TEST(BuildMesh, OpenSquareHasFourBoundaryEdges) {
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {5, 5, 5}};  // one unused
  soup.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Mesh mesh = buildOrFail(soup);
  EXPECT_EQ(mesh.edgeVertices.size(), 5u);
  EXPECT_EQ(mesh.repairs.boundaryEdges, 4u);
  EXPECT_EQ(mesh.repairs.unusedVertices, 1u);
  EXPECT_EQ(mesh.vertexCount(), 4u);
  EXPECT_NEAR(mesh.bboxDiagonal(), std::sqrt(2.0), 1e-12);  // the unused vertex is not in it
}

TEST(BuildMesh, ToleranceWeldClosesAHairlineGap) {
  TriangleSoup soup;
  const double gap = 1e-9;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1 + gap, 0, 0}, {1, 1, 0}, {0, 1 - gap, 0}};
  soup.triangles = {{0, 1, 2}, {5, 3, 4}};
  const Mesh exact = buildOrFail(soup);
  EXPECT_EQ(exact.vertexCount(), 6u);
  EXPECT_EQ(exact.componentCount, 2u);
  WeldOptions options;
  options.relativeTolerance = 1e-6;
  const Mesh welded = buildOrFail(soup, options);
  EXPECT_EQ(welded.vertexCount(), 4u);
  EXPECT_EQ(welded.componentCount, 1u);
  EXPECT_EQ(welded.repairs.weldedVertices, 2u);
  EXPECT_EQ(welded.repairs.boundaryEdges, 4u);
  // The earlier vertex is the one kept.
  EXPECT_EQ(welded.vertices[welded.faces[1][1]], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(welded.repairs.flippedFaces, 0u);
}

TEST(BuildMesh, ToleranceWeldLeavesDistinctVerticesAlone) {
  WeldOptions options;
  options.relativeTolerance = 1e-6;
  const Mesh mesh = buildOrFail(cubeAsStlSoup(), options);
  EXPECT_EQ(mesh.vertexCount(), 8u);
  EXPECT_EQ(mesh.edgeVertices.size(), 18u);
}

TEST(BuildMesh, RejectsBadInputWithNamedErrors) {
  TriangleSoup soup = indexedCube();
  WeldOptions negative;
  negative.relativeTolerance = -1;
  auto result = buildMesh(soup, negative, "cube.stl");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kInvalidOption);

  TriangleSoup outOfRange = indexedCube();
  outOfRange.triangles[3][1] = 8;
  result = buildMesh(outOfRange, WeldOptions{}, "cube.stl");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kIndexOutOfRange);
  EXPECT_NE(result.error().message.find("triangle 3"), std::string::npos);

  TriangleSoup notFinite = indexedCube();
  notFinite.positions[6].y() = std::numeric_limits<double>::infinity();
  result = buildMesh(notFinite, WeldOptions{}, "cube.stl");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kNonFiniteCoordinate);
  EXPECT_NE(result.error().message.find("vertex 6"), std::string::npos);
  EXPECT_EQ(result.error().message.rfind("cube.stl", 0), 0u);

  result = buildMesh(TriangleSoup{}, WeldOptions{}, "empty.obj");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kNoFaces);
}

TEST(BuildMesh, StlBytesOfACubeGiveTheSameMeshAsTheIndexedCube) {
  // End to end through the binary STL reader.
  std::vector<uint8_t> bytes(84, 0);
  const uint32_t count = static_cast<uint32_t>(kCubeTriangles.size());
  std::memcpy(bytes.data() + 80, &count, 4);
  for (const Triangle& t : kCubeTriangles) {
    float values[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) values[3 + 3 * k + c] = static_cast<float>(cubeCorner(t[k])[c]);
    }
    const size_t start = bytes.size();
    bytes.resize(start + 50, 0);
    std::memcpy(bytes.data() + start, values, sizeof(values));
  }
  auto soup = readMeshBytes(bytes.data(), bytes.size(), "cube.stl");
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  const Mesh mesh = buildOrFail(soup.value());
  EXPECT_EQ(mesh.vertexCount(), 8u);
  EXPECT_EQ(mesh.edgeVertices.size(), 18u);
  EXPECT_EQ(mesh.componentCount, 1u);
  EXPECT_EQ(mesh.repairs.boundaryEdges, 0u);
}

}  // namespace
}  // namespace primseg
