// Synthetic meshes for bench/speed: finely tessellated parts with known primitives, generated
// at any face count so that no large mesh is ever committed.
//
//  - "turned": a lathe part (a solid of revolution) whose profile is made of straight segments
//    and one arc: 3 planes (bottom disc, two annular steps), 4 cylinders, 1 cone and 1 spherical
//    cap — 9 known primitives, one connected closed surface, tilted to a generic orientation.
//  - "bumpy": an organic model, a torus whose tube radius carries smooth bumps (no primitive
//    fits it: the worst case for the clustering's curved fits).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace primseg_bench {

struct GeneratedMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<uint32_t, 3>> faces;
  int knownPrimitives = 0;  // 0 = no primitive decomposition (organic)
};

constexpr double kPi = 3.14159265358979323846;

/// A fixed, generic rotation so that no axis is aligned with the coordinate axes.
inline Eigen::Matrix3d genericRotation() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
          Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Connects consecutive rings of a surface of revolution (ring r has `n` vertices starting at
/// ringStart[r], or one vertex on the axis when ringSize[r] == 1); outward for a profile that
/// runs from the bottom pole to the top pole (checked on the disc, the side and the cap).
inline void stitchRings(const std::vector<uint32_t>& ringStart, const std::vector<int>& ringSize,
                        int n, std::vector<std::array<uint32_t, 3>>& faces) {
  for (size_t r = 0; r + 1 < ringStart.size(); ++r) {
    const uint32_t a = ringStart[r], b = ringStart[r + 1];
    for (int k = 0; k < n; ++k) {
      const uint32_t k1 = static_cast<uint32_t>((k + 1) % n);
      const uint32_t uk = static_cast<uint32_t>(k);
      if (ringSize[r] == 1 && ringSize[r + 1] == 1) continue;
      if (ringSize[r] == 1) {
        faces.push_back({a, b + k1, b + uk});
      } else if (ringSize[r + 1] == 1) {
        faces.push_back({a + uk, a + k1, b});
      } else {
        faces.push_back({a + uk, a + k1, b + k1});
        faces.push_back({a + uk, b + k1, b + uk});
      }
    }
  }
}

/// The lathe part with about `targetFaces` triangles of roughly equal size.
inline GeneratedMesh turnedPart(size_t targetFaces) {
  // Profile (radius, height) from the bottom pole to the start of the spherical cap.
  const std::vector<Eigen::Vector2d> corners = {{0.0, 0.0},  {1.0, 0.0}, {1.0, 0.4},
                                                {0.7, 0.4},  {0.7, 1.0}, {0.45, 1.4},
                                                {0.45, 1.8}, {0.6, 1.8}, {0.6, 2.0}};
  // Spherical cap over the last corner: centre on the axis below it, so the cap meets the
  // cylinder at a sharp edge.
  const Eigen::Vector2d capCentre(0.0, 1.8);
  const Eigen::Vector2d capStart = corners.back();
  const double capRadius = (capStart - capCentre).norm();
  const double capStartAngle = std::atan2(capStart.y() - capCentre.y(), capStart.x());
  const double capLength = capRadius * (kPi / 2.0 - capStartAngle);

  double profileLength = capLength;
  for (size_t i = 0; i + 1 < corners.size(); ++i)
    profileLength += (corners[i + 1] - corners[i]).norm();
  // Faces ~ 2·n·rings with rings ~ profileLength / spacing and spacing ~ 2π·0.7 / n.
  const double meanRadius = 0.7;
  const int n = std::max(
      8, static_cast<int>(std::lround(std::sqrt(static_cast<double>(targetFaces) * 2.0 * kPi *
                                                meanRadius / (2.0 * profileLength)))));
  const double spacing = 2.0 * kPi * meanRadius / n;

  std::vector<Eigen::Vector2d> profile = {corners.front()};
  for (size_t i = 0; i + 1 < corners.size(); ++i) {
    const double length = (corners[i + 1] - corners[i]).norm();
    const int steps = std::max(1, static_cast<int>(std::lround(length / spacing)));
    for (int s = 1; s <= steps; ++s)
      profile.push_back(corners[i] + (corners[i + 1] - corners[i]) * (double(s) / steps));
  }
  const int capSteps = std::max(2, static_cast<int>(std::lround(capLength / spacing)));
  for (int s = 1; s <= capSteps; ++s) {
    const double angle = capStartAngle + (kPi / 2.0 - capStartAngle) * s / capSteps;
    profile.push_back(
        s == capSteps ? Eigen::Vector2d(0.0, capCentre.y() + capRadius)
                      : capCentre + capRadius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }

  GeneratedMesh mesh;
  mesh.knownPrimitives = 9;
  const Eigen::Matrix3d rotation = genericRotation();
  std::vector<uint32_t> ringStart;
  std::vector<int> ringSize;
  for (const Eigen::Vector2d& point : profile) {
    ringStart.push_back(static_cast<uint32_t>(mesh.vertices.size()));
    if (point.x() == 0.0) {
      ringSize.push_back(1);
      mesh.vertices.push_back(rotation * Eigen::Vector3d(0.0, 0.0, point.y()));
      continue;
    }
    ringSize.push_back(n);
    for (int k = 0; k < n; ++k) {
      const double angle = 2.0 * kPi * k / n;
      mesh.vertices.push_back(rotation * Eigen::Vector3d(point.x() * std::cos(angle),
                                                         point.x() * std::sin(angle), point.y()));
    }
  }
  stitchRings(ringStart, ringSize, n, mesh.faces);
  return mesh;
}

/// The bumpy torus with about `targetFaces` triangles.
inline GeneratedMesh bumpyTorus(size_t targetFaces) {
  const double majorRadius = 1.0, minorRadius = 0.35;
  // Faces = 2·around·tube with around/tube ~ majorRadius/minorRadius (square-ish quads).
  const int tube = std::max(
      6, static_cast<int>(std::lround(std::sqrt(targetFaces * minorRadius / (2.0 * majorRadius)))));
  const int around = std::max(6, static_cast<int>(std::lround(targetFaces / (2.0 * tube))));
  GeneratedMesh mesh;
  const Eigen::Matrix3d rotation = genericRotation();
  for (int i = 0; i < around; ++i) {
    const double theta = 2.0 * kPi * i / around;
    for (int j = 0; j < tube; ++j) {
      const double phi = 2.0 * kPi * j / tube;
      const double r = minorRadius * (1.0 + 0.08 * std::sin(5.0 * theta) * std::cos(7.0 * phi) +
                                      0.03 * std::sin(13.0 * theta + 2.0 * phi));
      const double ring = majorRadius + r * std::cos(phi);
      mesh.vertices.push_back(rotation * Eigen::Vector3d(ring * std::cos(theta),
                                                         ring * std::sin(theta),
                                                         r * std::sin(phi)));
    }
  }
  const auto id = [&](int i, int j) {
    return static_cast<uint32_t>(((i + around) % around) * tube + (j + tube) % tube);
  };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j) {
      mesh.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

/// Writes a binary STL (what a CAD export hands over: no connectivity, float coordinates).
inline bool writeBinaryStl(const GeneratedMesh& mesh, const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return false;
  char header[80] = "primseg bench/speed synthetic mesh";
  const uint32_t count = static_cast<uint32_t>(mesh.faces.size());
  bool ok = std::fwrite(header, 1, 80, file) == 80 && std::fwrite(&count, 4, 1, file) == 1;
  std::vector<char> buffer;
  buffer.reserve(50 * 4096);
  for (size_t f = 0; f < mesh.faces.size() && ok; ++f) {
    const auto& t = mesh.faces[f];
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    float record[12];
    for (int k = 0; k < 3; ++k) {
      record[k] = static_cast<float>(normal[k]);
      record[3 + k] = static_cast<float>(a[k]);
      record[6 + k] = static_cast<float>(b[k]);
      record[9 + k] = static_cast<float>(c[k]);
    }
    const char* bytes = reinterpret_cast<const char*>(record);
    buffer.insert(buffer.end(), bytes, bytes + sizeof(record));
    buffer.push_back(0);
    buffer.push_back(0);
    if (buffer.size() >= 50 * 4000 || f + 1 == mesh.faces.size()) {
      ok = std::fwrite(buffer.data(), 1, buffer.size(), file) == buffer.size();
      buffer.clear();
    }
  }
  return std::fclose(file) == 0 && ok;
}

}  // namespace primseg_bench
