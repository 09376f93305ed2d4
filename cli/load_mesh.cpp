#include "load_mesh.h"

namespace primseg::cli {

Expected<Mesh> loadMesh(const std::string& path, const WeldOptions& weld) {
  Expected<TriangleSoup> soup = readMeshFile(path);
  if (!soup) return soup.error();
  return buildMesh(soup.value(), weld, path);
}

}  // namespace primseg::cli
