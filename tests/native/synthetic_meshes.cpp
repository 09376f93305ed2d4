#include "synthetic_meshes.h"

#include <cmath>
#include <functional>
#include <stdexcept>

namespace primseg::synthetic {
namespace {

constexpr double kPi = 3.14159265358979323846;

uint32_t addVertex(TriangleSoup& soup, const Eigen::Vector3d& p) {
  soup.positions.push_back(p);
  return static_cast<uint32_t>(soup.positions.size() - 1);
}

// Quad a-b-c-d (counter-clockwise seen from outside) as two triangles.
void addQuad(TriangleSoup& soup, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  soup.triangles.push_back({a, b, c});
  soup.triangles.push_back({a, c, d});
}

// A grid of (columns+1)×(rows+1) vertices from a parametrisation, optionally closed in u.
void addGrid(TriangleSoup& soup, int columns, int rows, bool closedU,
             const std::function<Eigen::Vector3d(double, double)>& at) {
  const int uCount = closedU ? columns : columns + 1;
  const uint32_t first = static_cast<uint32_t>(soup.positions.size());
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i < uCount; ++i)
      addVertex(soup, at(static_cast<double>(i) / columns, static_cast<double>(j) / rows));
  const auto index = [&](int i, int j) {
    return first + static_cast<uint32_t>(j * uCount + (i % uCount));
  };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i)
      addQuad(soup, index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1));
}

}  // namespace

TriangleSoup cube(double size, int n) {
  TriangleSoup soup;
  const double h = size / 2.0;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      addGrid(soup, n, n, false, [&](double s, double t) {
        Eigen::Vector3d p;
        p[axis] = sign * h;
        // Flip one in-plane direction on the negative side to keep outward orientation.
        p[u] = (sign > 0 ? (s * 2 - 1) : (t * 2 - 1)) * h;
        p[v] = (sign > 0 ? (t * 2 - 1) : (s * 2 - 1)) * h;
        return p;
      });
    }
  return soup;
}

TriangleSoup cappedCylinder(double radius, double height, int segments, int rings) {
  TriangleSoup soup;
  // Side, then caps sharing the side's boundary rings (one connected, closed surface).
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * kPi * i / segments;
      addVertex(soup, {radius * std::cos(a), radius * std::sin(a), height * j / rings});
    }
  const auto ring = [&](int i, int j) {
    return static_cast<uint32_t>(j * segments + (i % segments));
  };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i)
      addQuad(soup, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1));
  const uint32_t bottom = addVertex(soup, {0, 0, 0});
  const uint32_t top = addVertex(soup, {0, 0, height});
  for (int i = 0; i < segments; ++i) {
    soup.triangles.push_back({bottom, ring(i + 1, 0), ring(i, 0)});
    soup.triangles.push_back({top, ring(i, rings), ring(i + 1, rings)});
  }
  return soup;
}

TriangleSoup coneWithBase(double radius, double height, int segments, int rings) {
  TriangleSoup soup;
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * kPi * i / segments;
      const double f = 1.0 - static_cast<double>(j) / rings;  // radius fraction
      addVertex(soup, {radius * f * std::cos(a), radius * f * std::sin(a), height * (1 - f)});
    }
  const auto ring = [&](int i, int j) {
    return static_cast<uint32_t>(j * segments + (i % segments));
  };
  for (int j = 0; j + 1 < rings; ++j)
    for (int i = 0; i < segments; ++i)
      addQuad(soup, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1));
  const uint32_t apex = addVertex(soup, {0, 0, height});
  const uint32_t centre = addVertex(soup, {0, 0, 0});
  for (int i = 0; i < segments; ++i) {
    soup.triangles.push_back({ring(i, rings - 1), ring(i + 1, rings - 1), apex});
    soup.triangles.push_back({centre, ring(i + 1, 0), ring(i, 0)});
  }
  return soup;
}

TriangleSoup uvSphere(double radius, int segments, int rings, const Eigen::Vector3d& centre) {
  TriangleSoup soup;
  const uint32_t south = addVertex(soup, centre + Eigen::Vector3d(0, 0, -radius));
  for (int j = 1; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const double theta = kPi * j / rings - kPi / 2, phi = 2 * kPi * i / segments;
      addVertex(soup, centre + radius * Eigen::Vector3d(std::cos(theta) * std::cos(phi),
                                                        std::cos(theta) * std::sin(phi),
                                                        std::sin(theta)));
    }
  const uint32_t north = addVertex(soup, centre + Eigen::Vector3d(0, 0, radius));
  const auto ring = [&](int i, int j) {  // j = 1..rings-1
    return static_cast<uint32_t>(1 + (j - 1) * segments + (i % segments));
  };
  for (int i = 0; i < segments; ++i) {
    soup.triangles.push_back({south, ring(i + 1, 1), ring(i, 1)});
    soup.triangles.push_back({north, ring(i, rings - 1), ring(i + 1, rings - 1)});
  }
  for (int j = 1; j + 1 < rings; ++j)
    for (int i = 0; i < segments; ++i)
      addQuad(soup, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1));
  return soup;
}

TriangleSoup cylinderPatch(double radius, double angleSpan, double height, int segments,
                           int rings) {
  TriangleSoup soup;
  addGrid(soup, segments, rings, false, [&](double s, double t) {
    const double a = angleSpan * s;
    return Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), height * t);
  });
  return soup;
}

void addNoise(TriangleSoup& soup, double amplitude, uint32_t seed) {
  uint32_t state = seed * 2654435761u + 1;
  const auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return (static_cast<double>(state >> 8) / static_cast<double>(1u << 24)) * 2.0 - 1.0;
  };
  for (auto& p : soup.positions) p += amplitude * Eigen::Vector3d(next(), next(), next());
}

Mesh toMesh(const TriangleSoup& soup) {
  Expected<Mesh> mesh = buildMesh(soup, WeldOptions{}, "synthetic");
  if (!mesh) throw std::runtime_error(mesh.error().message);
  return std::move(mesh).value();
}

}  // namespace primseg::synthetic
