// Coloured PLY export: header, byte layout, little-endian values, colour per face.
#include <cstdint>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "primseg/cluster_colors.h"
#include "primseg/ply_writer.h"

namespace primseg {
namespace {

uint32_t readUint32(const std::string& bytes, size_t offset) {
  uint32_t value = 0;
  for (int k = 3; k >= 0; --k) {
    value = (value << 8) | static_cast<uint8_t>(bytes[offset + static_cast<size_t>(k)]);
  }
  return value;
}

float readFloat(const std::string& bytes, size_t offset) {
  const uint32_t bits = readUint32(bytes, offset);
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

TEST(PlyWriter, WritesVerticesAndColouredFaces) {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1.5, 0, 0}, {0, -2, 0.25}, {1, 1, 1}};
  mesh.faces = {{0, 1, 2}, {1, 3, 2}, {0, 3, 1}};
  Segmentation segmentation;
  segmentation.faceLabels = {0, 5};  // the third face has no label: grey

  const std::string ply = meshToColoredPly(mesh, segmentation);
  const std::string endHeader = "end_header\n";
  const size_t headerEnd = ply.find(endHeader);
  ASSERT_NE(headerEnd, std::string::npos);
  const std::string header = ply.substr(0, headerEnd);
  EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(header.find("element vertex 4\n"), std::string::npos);
  EXPECT_NE(header.find("element face 3\n"), std::string::npos);
  EXPECT_NE(header.find("property list uchar int vertex_indices\n"), std::string::npos);
  EXPECT_NE(header.find("property uchar red\nproperty uchar green\nproperty uchar blue\n"),
            std::string::npos);

  const size_t body = headerEnd + endHeader.size();
  ASSERT_EQ(ply.size(), body + 4 * 12 + 3 * 16);
  EXPECT_EQ(readFloat(ply, body + 12 * 1 + 0), 1.5f);
  EXPECT_EQ(readFloat(ply, body + 12 * 2 + 4), -2.0f);
  EXPECT_EQ(readFloat(ply, body + 12 * 2 + 8), 0.25f);

  const size_t faces = body + 4 * 12;
  EXPECT_EQ(static_cast<uint8_t>(ply[faces]), 3);
  EXPECT_EQ(readUint32(ply, faces + 1 + 4), 1u);
  EXPECT_EQ(readUint32(ply, faces + 16 + 1 + 4), 3u);
  const Rgb8 colour5 = clusterColor(5);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(static_cast<uint8_t>(ply[faces + 16 + 13 + k]), colour5[k]);
    EXPECT_EQ(static_cast<uint8_t>(ply[faces + 32 + 13 + k]), 160);
  }
  EXPECT_NE(clusterColor(0), colour5);
}

}  // namespace
}  // namespace primseg
