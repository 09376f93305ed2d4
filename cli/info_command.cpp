// `primseg info INPUT`: what the mesh is and what reading it had to repair.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "command_line.h"
#include "commands.h"
#include "exit_codes.h"
#include "load_mesh.h"

namespace primseg::cli {

namespace {

void printVector(const char* label, const Eigen::Vector3d& v) {
  std::printf("%-20s %.9g %.9g %.9g\n", label, v.x(), v.y(), v.z());
}

void printCount(const char* label, size_t count) {
  std::printf("  %-18s %zu\n", label, count);
}

}  // namespace

int runInfoCommand(const std::vector<std::string>& arguments) {
  std::optional<std::string> inputPath;
  WeldOptions weld;
  bool optionsEnded = false;
  for (size_t i = 1; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    if (!optionsEnded && argument == "--") {
      optionsEnded = true;
      continue;
    }
    const std::optional<OptionToken> option = optionsEnded ? std::nullopt : splitOption(argument);
    if (!option) {
      if (inputPath) {
        printUsageError("info", "unexpected argument '" + argument + "' (one INPUT only)");
        return kExitUsage;
      }
      inputPath = argument;
      continue;
    }
    if (option->name == "--help" || option->name == "-h") {
      printInfoHelp();
      return kExitOk;
    }
    if (option->name == "--weld-tolerance") {
      const std::optional<std::string> text = takeOptionValue(*option, arguments, i);
      const std::optional<double> value = text ? parseNonNegativeNumber(*text) : std::nullopt;
      if (!value) {
        printUsageError("info", text ? "--weld-tolerance needs a number >= 0, not '" + *text + "'"
                                     : "--weld-tolerance needs a value");
        return kExitUsage;
      }
      weld.relativeTolerance = *value;
      continue;
    }
    printUsageError("info", "unknown option '" + option->name + "'");
    return kExitUsage;
  }
  if (!inputPath) {
    printUsageError("info", "missing INPUT mesh file");
    return kExitUsage;
  }

  Expected<Mesh> loaded = loadMesh(*inputPath, weld);
  if (!loaded) {
    printError(loaded.error().message);
    return kExitBadInput;
  }
  const Mesh& mesh = loaded.value();
  const RepairReport& repairs = mesh.repairs;
  std::printf("%-20s %s\n", "file", inputPath->c_str());
  std::printf("%-20s %zu\n", "faces", mesh.faceCount());
  std::printf("%-20s %zu\n", "vertices", mesh.vertexCount());
  std::printf("%-20s %u\n", "components", static_cast<unsigned>(mesh.componentCount));
  printVector("bbox min", mesh.bboxMin);
  printVector("bbox max", mesh.bboxMax);
  printVector("bbox size", mesh.bboxMax - mesh.bboxMin);
  std::printf("%-20s %.9g\n", "bbox diagonal", mesh.bboxDiagonal());
  std::printf("repairs:\n");
  printCount("input vertices", repairs.inputVertices);
  printCount("welded vertices", repairs.weldedVertices);
  printCount("unused vertices", repairs.unusedVertices);
  printCount("degenerate faces", repairs.degenerateFaces);
  printCount("duplicate faces", repairs.duplicateFaces);
  printCount("non-manifold edges", repairs.nonManifoldEdges);
  printCount("boundary edges", repairs.boundaryEdges);
  printCount("flipped faces", repairs.flippedFaces);
  return kExitOk;
}

}  // namespace primseg::cli
