// Mesh input: every format variant, the face order contract, and every bad input of issue #2
// giving the right error code and a message that names the file (and line or byte offset).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "primseg/mesh.h"
#include "primseg/status.h"

namespace primseg {
namespace {

namespace fs = std::filesystem;

Expected<TriangleSoup> readText(const std::string& text, const std::string& name) {
  return readMeshBytes(reinterpret_cast<const uint8_t*>(text.data()), text.size(), name);
}

Expected<TriangleSoup> readData(const std::vector<uint8_t>& bytes, const std::string& name) {
  return readMeshBytes(bytes.data(), bytes.size(), name);
}

/// Checks a failure's code and that its message starts with the file name (and `position`,
/// e.g. ":4:", when given).
void expectError(const Expected<TriangleSoup>& result, ErrorCode code, const std::string& name,
                 const std::string& position = "") {
  ASSERT_FALSE(result.ok()) << "expected " << errorCodeName(code) << " for " << name;
  EXPECT_EQ(result.error().code, code)
      << "got " << errorCodeName(result.error().code) << ": " << result.error().message;
  EXPECT_EQ(result.error().message.rfind(name + position, 0), 0u)
      << "message should start with '" << name + position << "': " << result.error().message;
}

using Facet = std::array<std::array<float, 3>, 3>;

std::vector<uint8_t> binaryStl(const std::vector<Facet>& facets, const std::string& header = "",
                               int64_t claimedCount = -1) {
  std::vector<uint8_t> bytes(84, ' ');
  std::memcpy(bytes.data(), header.data(), std::min<size_t>(header.size(), 80));
  const uint32_t count =
      claimedCount < 0 ? static_cast<uint32_t>(facets.size()) : static_cast<uint32_t>(claimedCount);
  for (int i = 0; i < 4; ++i) bytes[80 + i] = static_cast<uint8_t>(count >> (8 * i));
  for (const Facet& facet : facets) {
    float values[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) values[3 + 3 * k + c] = facet[k][c];
    }
    const size_t start = bytes.size();
    bytes.resize(start + 50, 0);
    std::memcpy(bytes.data() + start, values, sizeof(values));  // little-endian host
  }
  return bytes;
}

const std::vector<Facet> kTwoFacets = {
    Facet{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
    Facet{{{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}},
};

// ---------------------------------------------------------------------------------------------
// Error codes and format detection

TEST(ErrorCodeName, StableDistinctSnakeCaseNames) {
  EXPECT_STREQ(errorCodeName(ErrorCode::kFileNotFound), "file_not_found");
  EXPECT_STREQ(errorCodeName(ErrorCode::kTruncated), "truncated");
  EXPECT_STREQ(errorCodeName(ErrorCode::kIndexOutOfRange), "index_out_of_range");
  EXPECT_STREQ(errorCodeName(ErrorCode::kNonFiniteCoordinate), "non_finite_coordinate");
  EXPECT_STREQ(errorCodeName(ErrorCode::kInvalidTruth), "invalid_truth");
  std::map<std::string, int> seen;
  for (int code = static_cast<int>(ErrorCode::kFileNotFound);
       code <= static_cast<int>(ErrorCode::kInvalidTruth); ++code) {
    const std::string name = errorCodeName(static_cast<ErrorCode>(code));
    EXPECT_EQ(seen.count(name), 0u) << name;
    seen[name] = code;
    for (const char c : name) EXPECT_TRUE((c >= 'a' && c <= 'z') || c == '_') << name;
  }
}

TEST(MeshFormatFromName, ExtensionsCaseInsensitive) {
  EXPECT_EQ(meshFormatFromName("part.stl").value(), MeshFormat::kStl);
  EXPECT_EQ(meshFormatFromName("dir/PART.STL").value(), MeshFormat::kStl);
  EXPECT_EQ(meshFormatFromName("a.b/model.Obj").value(), MeshFormat::kObj);
  EXPECT_EQ(meshFormatFromName("joint.off").value(), MeshFormat::kOff);
  EXPECT_EQ(meshFormatFromName("model.ply").error().code, ErrorCode::kUnknownFormat);
  EXPECT_EQ(meshFormatFromName("a.stl/model").error().code, ErrorCode::kUnknownFormat);
  EXPECT_EQ(meshFormatFromName("model.").error().code, ErrorCode::kUnknownFormat);
}

TEST(ReadMeshBytes, UnknownExtensionNamesTheFile) {
  expectError(readText("v 0 0 0\n", "scan.ply"), ErrorCode::kUnknownFormat, "scan.ply");
}

TEST(ReadMeshBytes, EmptyBufferIsEmptyFile) {
  expectError(readText("", "empty.obj"), ErrorCode::kEmptyFile, "empty.obj");
  expectError(readMeshBytes(nullptr, 0, MeshFormat::kStl, "null.stl"), ErrorCode::kEmptyFile,
              "null.stl");
}

// ---------------------------------------------------------------------------------------------
// STL

TEST(StlReader, BinaryGivesThreePositionsPerFacetInOrder) {
  auto result = readData(binaryStl(kTwoFacets, "exported by a tool"), "two.stl");
  ASSERT_TRUE(result.ok()) << result.error().message;
  const TriangleSoup& soup = result.value();
  ASSERT_EQ(soup.triangles.size(), 2u);
  ASSERT_EQ(soup.positions.size(), 6u);
  EXPECT_EQ(soup.triangles[1], (Triangle{3, 4, 5}));
  EXPECT_EQ(soup.positions[4], Eigen::Vector3d(1, 1, 0));
}

TEST(StlReader, BinaryWhoseHeaderStartsWithSolidIsStillBinary) {
  auto result = readData(binaryStl(kTwoFacets, "solid part exported as binary"), "solid.stl");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result.value().triangles.size(), 2u);
}

TEST(StlReader, AsciiWithMixedCaseCrlfAndTwoSolids) {
  const std::string text =
      "solid first\r\n"
      "  facet normal 0 0 1\r\n"
      "    outer loop\r\n"
      "      vertex 0 0 0\r\n"
      "      vertex 1 0 0\r\n"
      "      vertex 0 1 0\r\n"
      "    endloop\r\n"
      "  endfacet\r\n"
      "endsolid first\r\n"
      "SOLID second\n"
      "FACET NORMAL nan nan nan\n"
      "OUTER LOOP\n"
      "VERTEX 1.5e0 -2.25 3\n"
      "VERTEX 1 1 0\n"
      "VERTEX 0 1 0\n"
      "ENDLOOP\n"
      "ENDFACET\n"
      "ENDSOLID second\n";
  auto result = readText(text, "ascii.stl");
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result.value().triangles.size(), 2u);
  EXPECT_EQ(result.value().positions[3], Eigen::Vector3d(1.5, -2.25, 3));
}

TEST(StlReader, AsciiPolygonFacetIsFannedInPlace) {
  const std::string text =
      "solid quad\nfacet normal 0 0 1\nouter loop\n"
      "vertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid\n";
  auto result = readText(text, "quad.stl");
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result.value().triangles.size(), 2u);
  EXPECT_EQ(result.value().triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(result.value().triangles[1], (Triangle{0, 2, 3}));
}

TEST(StlReader, AsciiGarbageNumberIsParseErrorNamingTheLine) {
  const std::string text =
      "solid bad\nfacet normal 0 0 1\nouter loop\n"
      "vertex 0 0 0\nvertex 1 0x 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n";
  auto result = readText(text, "garbage.stl");
  expectError(result, ErrorCode::kParseError, "garbage.stl", ":5:");
  EXPECT_NE(result.error().message.find("'0x'"), std::string::npos) << result.error().message;
}

TEST(StlReader, AsciiNonFiniteVertexNamesTheLine) {
  const std::string text =
      "solid bad\nfacet normal 0 0 1\nouter loop\n"
      "vertex 0 0 0\nvertex 1 0 0\nvertex 0 inf 0\nendloop\nendfacet\nendsolid\n";
  expectError(readText(text, "inf.stl"), ErrorCode::kNonFiniteCoordinate, "inf.stl", ":6:");
}

TEST(StlReader, AsciiEndingInsideAFacetIsTruncated) {
  const std::string text = "solid cut\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1";
  expectError(readText(text, "cut.stl"), ErrorCode::kTruncated, "cut.stl", ":5:");
}

TEST(StlReader, AsciiWithoutFacetsHasNoFaces) {
  expectError(readText("solid nothing\nendsolid nothing\n", "nothing.stl"), ErrorCode::kNoFaces,
              "nothing.stl");
}

TEST(StlReader, TruncatedBinaryNamesExpectedAndActualSize) {
  std::vector<uint8_t> bytes = binaryStl(kTwoFacets);
  bytes.resize(bytes.size() - 20);  // 164 of 184 bytes
  auto result = readData(bytes, "cut.stl");
  expectError(result, ErrorCode::kTruncated, "cut.stl");
  EXPECT_NE(result.error().message.find("184"), std::string::npos) << result.error().message;
  EXPECT_NE(result.error().message.find("164"), std::string::npos) << result.error().message;
}

TEST(StlReader, CountClaimingMoreTrianglesThanTheFileHoldsIsTruncated) {
  auto result = readData(binaryStl(kTwoFacets, "", 1000000), "liar.stl");
  expectError(result, ErrorCode::kTruncated, "liar.stl");
  EXPECT_NE(result.error().message.find("1000000 triangles"), std::string::npos)
      << result.error().message;
}

TEST(StlReader, SolidHeaderBinaryOfWrongSizeIsTruncatedNotAParseError) {
  auto result = readData(binaryStl(kTwoFacets, "solid looks ascii", 5), "solidcut.stl");
  expectError(result, ErrorCode::kTruncated, "solidcut.stl");
  EXPECT_NE(result.error().message.find("solid"), std::string::npos) << result.error().message;
}

TEST(StlReader, BinaryWithTrailingBytesIsRejected) {
  std::vector<uint8_t> bytes = binaryStl(kTwoFacets);
  bytes.resize(bytes.size() + 7, 0);
  expectError(readData(bytes, "tail.stl"), ErrorCode::kParseError, "tail.stl");
}

TEST(StlReader, ShorterThanTheHeaderIsTruncated) {
  expectError(readText("abc", "tiny.stl"), ErrorCode::kTruncated, "tiny.stl");
}

TEST(StlReader, BinaryNonFiniteCoordinateNamesTheByteOffset) {
  std::vector<Facet> facets = kTwoFacets;
  facets[1][2][1] = std::numeric_limits<float>::quiet_NaN();
  auto result = readData(binaryStl(facets), "nan.stl");
  expectError(result, ErrorCode::kNonFiniteCoordinate, "nan.stl");
  // Facet 1 starts at 84 + 50; its vertex 2 after the normal and two vertices: 84+50+12+24.
  EXPECT_NE(result.error().message.find("byte offset 170"), std::string::npos)
      << result.error().message;
}

TEST(StlReader, BinaryWithZeroTrianglesHasNoFaces) {
  expectError(readData(binaryStl({}), "zero.stl"), ErrorCode::kNoFaces, "zero.stl");
}

// ---------------------------------------------------------------------------------------------
// OBJ

TEST(ObjReader, AllCornerFormsNegativeIndicesAndIgnoredLines) {
  const std::string text =
      "# exported\r\n"
      "mtllib part.mtl\r\n"
      "o part\r\n"
      "v 0 0 0\r\n"
      "v 1 0 0 1.0\r\n"
      "v 1 1 0\r\n"
      "v 0 1 0 0.5 0.5 0.5\r\n"
      "vt 0 0\r\nvt 1 0\r\nvt 1 1\r\n"
      "vn 0 0 1\r\n"
      "g group\r\nusemtl steel\r\ns 1\r\n"
      "f 1 2 3\r\n"
      "f 1/1 2/2 3/3\r\n"
      "f 1//1 2//1 3//1 # trailing comment\r\n"
      "f 1/1/1 3/3/1 4/2/1\r\n"
      "f -4 -3 -2\r\n"
      "l 1 2\r\np 3\r\n"
      "\r\n";
  auto result = readText(text, "forms.obj");
  ASSERT_TRUE(result.ok()) << result.error().message;
  const TriangleSoup& soup = result.value();
  ASSERT_EQ(soup.positions.size(), 4u);
  EXPECT_EQ(soup.positions[3], Eigen::Vector3d(0, 1, 0));
  ASSERT_EQ(soup.triangles.size(), 5u);
  EXPECT_EQ(soup.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(soup.triangles[1], (Triangle{0, 1, 2}));
  EXPECT_EQ(soup.triangles[2], (Triangle{0, 1, 2}));
  EXPECT_EQ(soup.triangles[3], (Triangle{0, 2, 3}));
  EXPECT_EQ(soup.triangles[4], (Triangle{0, 1, 2}));
}

TEST(ObjReader, FaceOrderContractPolygonBecomesConsecutiveTriangles) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
      "f 1 2 3 4\n"
      "f 2 5 6\n";
  auto result = readText(text, "order.obj");
  ASSERT_TRUE(result.ok()) << result.error().message;
  const std::vector<Triangle>& triangles = result.value().triangles;
  ASSERT_EQ(triangles.size(), 3u);
  EXPECT_EQ(triangles[0], (Triangle{0, 1, 2}));  // quad, first half
  EXPECT_EQ(triangles[1], (Triangle{0, 2, 3}));  // quad, second half
  EXPECT_EQ(triangles[2], (Triangle{1, 4, 5}));  // the triangle after it
}

TEST(ObjReader, FacesBeforeVerticesAreAccepted) {
  auto result = readText("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "forward.obj");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result.value().triangles[0], (Triangle{0, 1, 2}));
}

TEST(ObjReader, IndexZeroIsOutOfRangeNamingTheLine) {
  auto result = readText("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "part.obj");
  expectError(result, ErrorCode::kIndexOutOfRange, "part.obj", ":4:");
  EXPECT_NE(result.error().message.find("start at 1"), std::string::npos);
}

TEST(ObjReader, IndexBeyondTheVerticesIsOutOfRangeNamingTheLine) {
  auto result = readText("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n", "big.obj");
  expectError(result, ErrorCode::kIndexOutOfRange, "big.obj", ":5:");
  EXPECT_NE(result.error().message.find("9"), std::string::npos);
}

TEST(ObjReader, RelativeIndexBeforeTheFirstVertexIsOutOfRange) {
  expectError(readText("v 0 0 0\nv 1 0 0\nf -1 -2 -3\n", "rel.obj"), ErrorCode::kIndexOutOfRange,
              "rel.obj", ":3:");
}

TEST(ObjReader, NonFiniteCoordinatesNameTheLine) {
  expectError(readText("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "nan.obj"),
              ErrorCode::kNonFiniteCoordinate, "nan.obj", ":2:");
  expectError(readText("v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n", "inf.obj"),
              ErrorCode::kNonFiniteCoordinate, "inf.obj", ":3:");
  expectError(readText("v 0 0 0\nv 1 0 1e999\nv 0 1 0\nf 1 2 3\n", "huge.obj"),
              ErrorCode::kNonFiniteCoordinate, "huge.obj", ":2:");
}

TEST(ObjReader, VerticesWithoutFacesHaveNoFaces) {
  auto result = readText("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "cloud.obj");
  expectError(result, ErrorCode::kNoFaces, "cloud.obj");
  EXPECT_NE(result.error().message.find("3 vertices"), std::string::npos);
}

TEST(ObjReader, MalformedLinesAreParseErrors) {
  expectError(readText("v 0 0 0\nv 1 zero 0\n", "word.obj"), ErrorCode::kParseError, "word.obj",
              ":2:");
  expectError(readText("v 0 0\n", "short.obj"), ErrorCode::kParseError, "short.obj", ":1:");
  expectError(readText("v 0 0 0\nv 1 0 0\nf 1 2\n", "edge.obj"), ErrorCode::kParseError, "edge.obj",
              ":3:");
  expectError(readText("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "corner.obj"),
              ErrorCode::kParseError, "corner.obj", ":4:");
}

TEST(ObjReader, BinaryJunkIsAClearErrorNotACrash) {
  std::vector<uint8_t> junk = binaryStl(kTwoFacets);
  auto result = readData(junk, "junk.obj");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().message.rfind("junk.obj", 0), 0u);
}

// ---------------------------------------------------------------------------------------------
// OFF

TEST(OffReader, CommentsPolygonsAndFaceColours) {
  const std::string text =
      "OFF\n"
      "# a unit square and a triangle\n"
      "5 2 0\n"
      "0 0 0\n1 0 0\n1 1 0  # comment after a vertex\n0 1 0\n2 0 0\n"
      "4 0 1 2 3 255 0 0\n"
      "3 1 4 2\n";
  auto result = readText(text, "square.off");
  ASSERT_TRUE(result.ok()) << result.error().message;
  const TriangleSoup& soup = result.value();
  ASSERT_EQ(soup.positions.size(), 5u);
  ASSERT_EQ(soup.triangles.size(), 3u);
  EXPECT_EQ(soup.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(soup.triangles[1], (Triangle{0, 2, 3}));
  EXPECT_EQ(soup.triangles[2], (Triangle{1, 4, 2}));
}

TEST(OffReader, CountsOnTheHeaderLineAndNoEdgeCount) {
  auto result = readText("OFF 3 1\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n", "inline.off");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result.value().triangles.size(), 1u);
}

TEST(OffReader, ColouredAndNormalVariantsIgnoreExtraVertexValues) {
  auto coff = readText(
      "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
      "3 0 1 2\n",
      "colour.off");
  ASSERT_TRUE(coff.ok()) << coff.error().message;
  EXPECT_EQ(coff.value().positions[1], Eigen::Vector3d(1, 0, 0));
  auto noff =
      readText("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", "normals.off");
  ASSERT_TRUE(noff.ok()) << noff.error().message;
  EXPECT_EQ(noff.value().positions[2], Eigen::Vector3d(0, 1, 0));
}

TEST(OffReader, UnsupportedVariantsAreRejectedClearly) {
  expectError(readText("4OFF\n3 1 0\n", "four.off"), ErrorCode::kUnknownFormat, "four.off");
  expectError(readText("nOFF\n3\n3 1 0\n", "n.off"), ErrorCode::kUnknownFormat, "n.off");
  expectError(readText("OFF BINARY\n", "bin.off"), ErrorCode::kUnknownFormat, "bin.off");
  expectError(readText("PLY\n3 1 0\n", "ply.off"), ErrorCode::kParseError, "ply.off", ":1:");
}

TEST(OffReader, HugeClaimedCountsEndAsTruncatedNotAHang) {
  auto result = readText("OFF\n4000000000 4000000000 0\n0 0 0\n1 0 0\n", "claims.off");
  expectError(result, ErrorCode::kTruncated, "claims.off");
  EXPECT_NE(result.error().message.find("2 of 4000000000 vertices"), std::string::npos)
      << result.error().message;
  expectError(readText("OFF\n3 5 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "fewfaces.off"),
              ErrorCode::kTruncated, "fewfaces.off");
}

TEST(OffReader, FaceIndexOutOfRangeNamesTheLine) {
  auto result = readText("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "range.off");
  expectError(result, ErrorCode::kIndexOutOfRange, "range.off", ":6:");
  expectError(readText("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "negative.off"),
              ErrorCode::kIndexOutOfRange, "negative.off", ":6:");
}

TEST(OffReader, NonFiniteAndGarbageAndNoFaces) {
  expectError(readText("OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n", "nan.off"),
              ErrorCode::kNonFiniteCoordinate, "nan.off", ":4:");
  expectError(readText("OFF\n3 1 0\n0 0 0\n1 0,5 0\n0 1 0\n3 0 1 2\n", "comma.off"),
              ErrorCode::kParseError, "comma.off", ":4:");
  expectError(readText("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "points.off"), ErrorCode::kNoFaces,
              "points.off");
  expectError(readText("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "short.off"),
              ErrorCode::kParseError, "short.off", ":6:");
}

// ---------------------------------------------------------------------------------------------
// Robustness: every prefix and many corruptions of valid files end in a value or an error.

TEST(MeshReaders, EveryPrefixAndByteCorruptionIsHandled) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1 2/2 3/3 4/4\nf -1 -2 -3\n";
  const std::string off = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
  const std::string ascii =
      "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid s\n";
  const std::vector<uint8_t> binary = binaryStl(kTwoFacets, "solid binary");
  std::vector<std::pair<std::string, std::vector<uint8_t>>> files = {
      {"p.obj", std::vector<uint8_t>(obj.begin(), obj.end())},
      {"p.off", std::vector<uint8_t>(off.begin(), off.end())},
      {"p.stl", std::vector<uint8_t>(ascii.begin(), ascii.end())},
      {"q.stl", binary}};
  size_t failures = 0;
  size_t successes = 0;
  for (const auto& file : files) {
    const std::vector<uint8_t>& bytes = file.second;
    for (size_t length = 0; length <= bytes.size(); ++length) {
      auto result = readMeshBytes(bytes.data(), length, file.first);
      if (result.ok()) {
        ++successes;
        for (const Triangle& t : result.value().triangles) {
          for (const uint32_t v : t) ASSERT_LT(v, result.value().positions.size());
        }
      } else {
        ++failures;
        ASSERT_EQ(result.error().message.rfind(file.first, 0), 0u) << result.error().message;
      }
    }
    const uint8_t replacements[] = {0, '\n', '-', '/', '9', 'e', '#', 0xff};
    for (size_t position = 0; position < bytes.size(); ++position) {
      for (const uint8_t replacement : replacements) {
        std::vector<uint8_t> corrupted = bytes;
        corrupted[position] = replacement;
        auto result = readMeshBytes(corrupted.data(), corrupted.size(), file.first);
        if (result.ok()) {
          for (const Triangle& t : result.value().triangles) {
            for (const uint32_t v : t) ASSERT_LT(v, result.value().positions.size());
          }
        } else {
          ASSERT_FALSE(result.error().message.empty());
        }
      }
    }
  }
  EXPECT_GT(failures, 0u);
  EXPECT_GE(successes, files.size());  // at least the complete files
}

// ---------------------------------------------------------------------------------------------
// Files on disk

class MeshFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("primseg_mesh_io_" + std::to_string(::getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(directory_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(directory_, ignored);
  }
  std::string write(const std::string& name, const std::string& content) {
    const fs::path path = directory_ / name;
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
  }
  fs::path directory_;
};

TEST_F(MeshFileTest, ReadsAFileFromDisk) {
  const std::string path = write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  auto result = readMeshFile(path);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result.value().triangles.size(), 1u);
  const std::string badPath = write("bad.obj", "v 0 0 0\nf 1 2 3\n");
  expectError(readMeshFile(badPath), ErrorCode::kIndexOutOfRange, badPath, ":2:");
}

TEST_F(MeshFileTest, MissingFile) {
  const std::string path = (directory_ / "missing.stl").string();
  expectError(readMeshFile(path), ErrorCode::kFileNotFound, path);
}

TEST_F(MeshFileTest, Directory) {
  const fs::path sub = directory_ / "folder.obj";
  fs::create_directories(sub);
  expectError(readMeshFile(sub.string()), ErrorCode::kNotAFile, sub.string());
}

TEST_F(MeshFileTest, EmptyFile) {
  const std::string path = write("empty.stl", "");
  expectError(readMeshFile(path), ErrorCode::kEmptyFile, path);
}

TEST_F(MeshFileTest, UnknownExtension) {
  const std::string path = write("mesh.ply", "ply\n");
  expectError(readMeshFile(path), ErrorCode::kUnknownFormat, path);
}

// ---------------------------------------------------------------------------------------------
// Real meshes of ../shared/data

#ifdef PRIMSEG_SHARED_DATA_DIR
TEST(SharedData, EveryMeshLoadsAndBuilds) {
  const fs::path root = PRIMSEG_SHARED_DATA_DIR;
  if (!fs::is_directory(root)) GTEST_SKIP() << "no shared data at " << root;
  std::map<std::string, size_t> faceCounts;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    std::string extension = entry.path().extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension != ".off" && extension != ".obj" && extension != ".stl") continue;
    auto soup = readMeshFile(entry.path().string());
    ASSERT_TRUE(soup.ok()) << soup.error().message;
    auto mesh = buildMesh(soup.value(), WeldOptions{}, entry.path().string());
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    EXPECT_EQ(mesh.value().faceCount(), soup.value().triangles.size());
    faceCounts[fs::relative(entry.path(), root).generic_string()] = mesh.value().faceCount();
  }
  EXPECT_GE(faceCounts.size(), 10u);
  // Face counts as listed in SOURCES.md.
  const std::map<std::string, size_t> expected = {
      {"cgal/joint.off", 446},
      {"cgal/fandisk.off", 12946},
      {"abc/00000006_d4fe04f0f5f84b52bd4f10e4_trimesh_001.obj", 32664},
      {"trimesh/featuretype.STL", 3476},
  };
  for (const auto& item : expected) {
    if (!faceCounts.count(item.first)) continue;  // a trimmed copy of the data
    EXPECT_EQ(faceCounts[item.first], item.second) << item.first;
  }
}
#endif

}  // namespace
}  // namespace primseg
