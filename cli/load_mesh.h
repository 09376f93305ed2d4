// Reading and building the input mesh, as every command does it.
#pragma once

#include <string>

#include "primseg/mesh.h"
#include "primseg/status.h"

namespace primseg::cli {

/// readMeshFile + buildMesh. Errors are the core's (they name the file and position).
Expected<Mesh> loadMesh(const std::string& path, const WeldOptions& weld);

}  // namespace primseg::cli
