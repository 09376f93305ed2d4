// The mesh with one colour per cluster as a binary little-endian PLY, readable by MeshLab,
// Blender, CloudCompare and three.js's PLYLoader.
#pragma once

#include <string>

#include "primseg/mesh.h"
#include "primseg/segment.h"

namespace primseg {

/// Binary little-endian PLY: `element vertex` with float x, y, z (the welded vertices) and
/// `element face` with `list uchar int vertex_indices` and uchar red, green, blue, the colour of
/// the face's cluster (see cluster_colors.h). A face without a label (labels shorter than the
/// face list) is grey. Pure: returns the file's bytes, no I/O; byte order does not depend on
/// the host.
std::string meshToColoredPly(const Mesh& mesh, const Segmentation& segmentation);

}  // namespace primseg
