// `primseg segment INPUT [options]`: cluster the mesh into primitives, print a summary, write
// the JSON result and/or the coloured PLY.
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "command_line.h"
#include "commands.h"
#include "exit_codes.h"
#include "load_mesh.h"
#include "output_file.h"
#include "primseg/ply_writer.h"
#include "primseg/result_json.h"
#include "primseg/segment.h"
#include "progress_line.h"

namespace primseg::cli {

namespace {

constexpr const char* kStdoutPath = "-";

struct SegmentSettings {
  std::string inputPath;
  SegmentOptions options;
  WeldOptions weld;
  std::optional<std::string> jsonPath;  // "-" = stdout
  std::optional<std::string> plyPath;
};

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Fills `settings`; returns an exit code when the command must end now (help, usage error).
std::optional<int> parseSegmentArguments(const std::vector<std::string>& arguments,
                                         SegmentSettings& settings) {
  std::optional<std::string> inputPath;
  bool clustersGiven = false;
  bool maxErrorGiven = false;
  bool typesGiven = false;
  bool optionsEnded = false;
  const auto usage = [](const std::string& message) {
    printUsageError("segment", message);
    return std::optional<int>(kExitUsage);
  };

  for (size_t i = 1; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    if (!optionsEnded && argument == "--") {
      optionsEnded = true;
      continue;
    }
    const std::optional<OptionToken> option = optionsEnded ? std::nullopt : splitOption(argument);
    if (!option) {
      if (inputPath) return usage("unexpected argument '" + argument + "' (one INPUT only)");
      inputPath = argument;
      continue;
    }
    const std::string& name = option->name;
    if (name == "--help" || name == "-h") {
      printSegmentHelp();
      return kExitOk;
    }
    const bool isFlag = name == "--no-smoothness" || name == "--no-refine";
    if (isFlag) {
      if (option->inlineValue) return usage(name + " takes no value");
      if (name == "--no-smoothness") settings.options.boundarySmoothness = false;
      if (name == "--no-refine") settings.options.refineBoundaries = false;
      continue;
    }
    const bool takesValue = name == "--clusters" || name == "--max-error" || name == "--types" ||
                            name == "--json" || name == "--ply" || name == "--weld-tolerance";
    if (!takesValue) return usage("unknown option '" + name + "'");
    const std::optional<std::string> value = takeOptionValue(*option, arguments, i);
    if (!value) return usage(name + " needs a value");

    if (name == "--clusters") {
      if (clustersGiven) return usage("--clusters given twice");
      const std::optional<uint32_t> count = parsePositiveInteger(*value);
      if (!count) return usage("--clusters needs a positive integer, not '" + *value + "'");
      clustersGiven = true;
      settings.options.stop = StopRule::kClusterCount;
      settings.options.clusterCount = *count;
    } else if (name == "--max-error") {
      if (maxErrorGiven) return usage("--max-error given twice");
      const std::optional<double> bound = parsePositiveNumber(*value);
      if (!bound) return usage("--max-error needs a positive number, not '" + *value + "'");
      maxErrorGiven = true;
      settings.options.stop = StopRule::kErrorBound;
      settings.options.maxError = *bound;
    } else if (name == "--types") {
      if (typesGiven) return usage("--types given twice");
      std::string problem;
      const std::optional<PrimitiveTypeMask> mask = parseTypeList(*value, problem);
      if (!mask) return usage(problem);
      typesGiven = true;
      settings.options.allowedTypes = *mask;
    } else if (name == "--json") {
      if (settings.jsonPath) return usage("--json given twice");
      if (value->empty()) return usage("--json needs a file name");
      settings.jsonPath = *value;
    } else if (name == "--ply") {
      if (settings.plyPath) return usage("--ply given twice");
      if (value->empty() || *value == kStdoutPath) return usage("--ply needs a file name");
      settings.plyPath = *value;
    } else {  // --weld-tolerance
      const std::optional<double> tolerance = parseNonNegativeNumber(*value);
      if (!tolerance) return usage("--weld-tolerance needs a number >= 0, not '" + *value + "'");
      settings.weld.relativeTolerance = *tolerance;
    }
  }

  if (clustersGiven && maxErrorGiven) {
    return usage("--clusters and --max-error exclude each other (give one stop rule)");
  }
  if (!inputPath) return usage("missing INPUT mesh file");
  settings.inputPath = *inputPath;

  const auto refuseInput = [&](const std::optional<std::string>& output) {
    return output && *output != kStdoutPath && isSameFile(*output, settings.inputPath);
  };
  if (refuseInput(settings.jsonPath)) {
    return usage("--json '" + *settings.jsonPath + "' would overwrite the INPUT file");
  }
  if (refuseInput(settings.plyPath)) {
    return usage("--ply '" + *settings.plyPath + "' would overwrite the INPUT file");
  }
  if (settings.jsonPath && settings.plyPath && *settings.jsonPath != kStdoutPath &&
      isSameFile(*settings.jsonPath, *settings.plyPath)) {
    return usage("--json and --ply name the same file '" + *settings.plyPath + "'");
  }
  if (const std::optional<Error> invalid = validateOptions(settings.options)) {
    return usage(invalid->message);
  }
  return std::nullopt;
}

void printSummary(std::FILE* out, const SegmentSettings& settings, const Mesh& mesh,
                  const SegmentationRun& run, double loadSeconds, double segmentSeconds,
                  double totalSeconds) {
  const Segmentation& segmentation = run.segmentation;
  std::fprintf(out, "%s: %zu faces, %zu vertices, %u component%s\n", settings.inputPath.c_str(),
               mesh.faceCount(), mesh.vertexCount(), static_cast<unsigned>(mesh.componentCount),
               mesh.componentCount == 1 ? "" : "s");

  const RepairReport& repairs = mesh.repairs;
  std::string repaired;
  const auto note = [&](size_t count, const char* what) {
    if (count == 0) return;
    repaired += (repaired.empty() ? "" : ", ") + std::to_string(count) + " " + what;
  };
  note(repairs.degenerateFaces, "degenerate faces");
  note(repairs.duplicateFaces, "duplicate faces");
  note(repairs.nonManifoldEdges, "non-manifold edges");
  note(repairs.flippedFaces, "flipped faces");
  note(repairs.unusedVertices, "unused vertices");
  if (!repaired.empty()) std::fprintf(out, "input repairs: %s\n", repaired.c_str());

  std::array<size_t, kPrimitiveTypeCount> perType{};
  double maxRms = 0.0;
  double maxError = 0.0;
  for (const Cluster& cluster : segmentation.clusters) {
    ++perType[static_cast<size_t>(cluster.primitive.type)];
    if (cluster.rms > maxRms) maxRms = cluster.rms;
    if (cluster.maxError > maxError) maxError = cluster.maxError;
  }
  std::string typeCounts;
  for (int t = 0; t < kPrimitiveTypeCount; ++t) {
    const PrimitiveType type = static_cast<PrimitiveType>(t);
    if (!(settings.options.allowedTypes & typeBit(type)) && perType[t] == 0) continue;
    typeCounts += (typeCounts.empty() ? "" : ", ") + std::to_string(perType[t]) + " " +
                  primitiveTypeName(type);
  }
  std::string stop = "automatic count";
  if (settings.options.stop == StopRule::kClusterCount) {
    stop = "--clusters " + std::to_string(settings.options.clusterCount);
    if (segmentation.clusters.size() != settings.options.clusterCount) {
      stop += ", clamped to what the mesh allows";
    }
  } else if (settings.options.stop == StopRule::kErrorBound) {
    char bound[48];
    std::snprintf(bound, sizeof bound, "--max-error %g", settings.options.maxError);
    stop = bound;
  }
  std::fprintf(out, "%zu cluster%s (%s): %s\n", segmentation.clusters.size(),
               segmentation.clusters.size() == 1 ? "" : "s", stop.c_str(), typeCounts.c_str());
  const double diagonal = mesh.bboxDiagonal();
  std::fprintf(out, "residuals: max RMS %.3g, max distance %.3g (%.2g of the diagonal %.6g)\n",
               maxRms, maxError, diagonal > 0.0 ? maxError / diagonal : 0.0, diagonal);
  std::fprintf(out, "time: load %.3f s, segment %.3f s, total %.3f s\n", loadSeconds,
               segmentSeconds, totalSeconds);
}

}  // namespace

int runSegmentCommand(const std::vector<std::string>& arguments) {
  const Clock::time_point start = Clock::now();
  SegmentSettings settings;
  if (const std::optional<int> exitCode = parseSegmentArguments(arguments, settings)) {
    return *exitCode;
  }
  // Fail before the slow part when an output could not be written anyway.
  for (const std::optional<std::string>& output : {settings.jsonPath, settings.plyPath}) {
    if (!output || *output == kStdoutPath) continue;
    if (const std::optional<std::string> problem = checkOutputPath(*output)) {
      printError(*problem);
      return kExitBadInput;
    }
  }

  Expected<Mesh> loaded = loadMesh(settings.inputPath, settings.weld);
  if (!loaded) {
    printError(loaded.error().message);
    return kExitBadInput;
  }
  const Mesh& mesh = loaded.value();
  const double loadSeconds = secondsSince(start);

  const Clock::time_point segmentStart = Clock::now();
  std::optional<Expected<SegmentationRun>> segmented;
  {
    ProgressLine progress("primseg: segmenting " +
                          std::filesystem::path(settings.inputPath).filename().string());
    segmented.emplace(segmentMesh(mesh, settings.options, progress.callback()));
  }
  if (!segmented->ok()) {
    const Error& error = segmented->error();
    if (error.code == ErrorCode::kCancelled) {
      printError("cancelled");
      return kExitCancelled;
    }
    printError(error.message);
    return error.code == ErrorCode::kInvalidOption ? kExitUsage : kExitBadInput;
  }
  const SegmentationRun& run = segmented->value();
  const double segmentSeconds = secondsSince(segmentStart);

  std::string json;
  if (settings.jsonPath) {
    ResultJsonInput input;
    input.fileName = settings.inputPath;
    input.mesh = &mesh;
    input.weld = settings.weld;
    input.options = &settings.options;
    input.segmentation = &run.segmentation;
    input.tree = &run.tree;
    input.requestedClusterCount = run.requestedClusterCount;
    input.loadSeconds = loadSeconds;
    input.segmentSeconds = segmentSeconds;
    input.totalSeconds = secondsSince(start);
    json = segmentationToJson(input);
    json.push_back('\n');
  }
  const double totalSeconds = secondsSince(start);

  const bool jsonToStdout = settings.jsonPath && *settings.jsonPath == kStdoutPath;
  std::vector<std::string> written;
  if (settings.jsonPath && !jsonToStdout) {
    if (const std::optional<std::string> problem = writeFileAtomically(*settings.jsonPath, json)) {
      printError(*problem);
      return kExitBadInput;
    }
    written.push_back(*settings.jsonPath);
  }
  if (settings.plyPath) {
    const std::string ply = meshToColoredPly(mesh, run.segmentation);
    if (const std::optional<std::string> problem = writeFileAtomically(*settings.plyPath, ply)) {
      printError(*problem);
      return kExitBadInput;
    }
    written.push_back(*settings.plyPath);
  }

  // With the JSON on stdout, the human summary moves to stderr so the JSON stays parseable.
  std::FILE* summaryOut = jsonToStdout ? stderr : stdout;
  printSummary(summaryOut, settings, mesh, run, loadSeconds, segmentSeconds, totalSeconds);
  for (const std::string& path : written) std::fprintf(summaryOut, "wrote %s\n", path.c_str());
  if (jsonToStdout) {
    std::fwrite(json.data(), 1, json.size(), stdout);
    if (std::fflush(stdout) != 0) {
      printError("cannot write the JSON result to stdout");
      return kExitBadInput;
    }
  }
  return kExitOk;
}

}  // namespace primseg::cli
