// Hand-built meshes with an obvious answer, for tests (and benchmarks) of the segmentation.
#pragma once

#include <cstdint>

#include "primseg/mesh.h"

namespace primseg::synthetic {

/// Axis-aligned cube of edge `size` centred at the origin, each side split into n×n quads.
TriangleSoup cube(double size, int subdivisions = 1);

/// Closed cylinder along z: radius r, height h, `segments` around, `rings` along the side,
/// flat caps fanned from their centre.
TriangleSoup cappedCylinder(double radius, double height, int segments, int rings);

/// Cone along z with its apex at z = height and a flat base disc at z = 0.
TriangleSoup coneWithBase(double radius, double height, int segments, int rings);

/// UV sphere of the given radius centred at `centre`.
TriangleSoup uvSphere(double radius, int segments, int rings,
                      const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

/// Open patch of a cylinder (angle span in radians), for fitting tests.
TriangleSoup cylinderPatch(double radius, double angleSpan, double height, int segments, int rings);

/// Moves every position by a deterministic pseudo-random offset of at most `amplitude`.
void addNoise(TriangleSoup& soup, double amplitude, uint32_t seed = 1);

/// Builds the mesh (exact weld) and fails the test harness loudly if the soup is invalid.
Mesh toMesh(const TriangleSoup& soup);

}  // namespace primseg::synthetic
