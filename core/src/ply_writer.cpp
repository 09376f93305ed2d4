#include "primseg/ply_writer.h"

#include <cstdint>
#include <cstring>

#include "primseg/cluster_colors.h"

namespace primseg {

namespace {

constexpr uint8_t kUnlabelledGrey = 160;

void appendLittleEndian32(std::string& out, uint32_t bits) {
  const char bytes[4] = {static_cast<char>(bits & 0xFFu), static_cast<char>((bits >> 8) & 0xFFu),
                         static_cast<char>((bits >> 16) & 0xFFu),
                         static_cast<char>((bits >> 24) & 0xFFu)};
  out.append(bytes, 4);
}

void appendFloat(std::string& out, double value) {
  const float single = static_cast<float>(value);
  uint32_t bits = 0;
  std::memcpy(&bits, &single, sizeof bits);
  appendLittleEndian32(out, bits);
}

}  // namespace

std::string meshToColoredPly(const Mesh& mesh, const Segmentation& segmentation) {
  std::string out;
  out += "ply\nformat binary_little_endian 1.0\n";
  out += "comment primseg " PRIMSEG_VERSION ": one colour per cluster\n";
  out += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "element face " + std::to_string(mesh.faces.size()) + "\n";
  out += "property list uchar int vertex_indices\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";

  out.reserve(out.size() + mesh.vertices.size() * 12 + mesh.faces.size() * 16);
  for (const Eigen::Vector3d& vertex : mesh.vertices) {
    for (int k = 0; k < 3; ++k) appendFloat(out, vertex[k]);
  }
  for (size_t face = 0; face < mesh.faces.size(); ++face) {
    out.push_back(static_cast<char>(3));
    for (uint32_t corner : mesh.faces[face]) appendLittleEndian32(out, corner);
    Rgb8 colour = {kUnlabelledGrey, kUnlabelledGrey, kUnlabelledGrey};
    if (face < segmentation.faceLabels.size()) colour = clusterColor(segmentation.faceLabels[face]);
    for (uint8_t channel : colour) out.push_back(static_cast<char>(channel));
  }
  return out;
}

}  // namespace primseg
