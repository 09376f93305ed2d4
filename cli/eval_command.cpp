// `primseg eval`: load a mesh and its ground truth, segment, score, print (see eval_command.h).
// Self-contained on purpose (its own small argument loop and JSON text) so that it only relies
// on the core's public headers.
#include "eval_command.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "primseg/evaluation.h"
#include "primseg/mesh.h"
#include "primseg/primitive.h"
#include "primseg/segment.h"
#include "primseg/status.h"

namespace primseg::cli {
namespace {

constexpr int kEvalExitOk = 0;
constexpr int kEvalExitBadInput = 1;
constexpr int kEvalExitUsage = 2;

enum class ClusterMode { kAutomatic, kOracle, kFixed };

struct EvalArguments {
  std::string input;
  std::string truth;
  ClusterMode mode = ClusterMode::kAutomatic;
  uint32_t clusterCount = 0;
  PrimitiveTypeMask types = kAllPrimitiveTypes;
  bool smoothness = true;
  bool refine = true;
  bool listAllSegments = false;
  std::string jsonPath;
  bool help = false;
};

const char* kEvalUsage =
    "usage: primseg eval INPUT --truth LABELS.yml [--clusters K | --oracle | --auto]\n"
    "                    [--types plane,cylinder,sphere,cone] [--no-smoothness] [--no-refine]\n"
    "                    [--segments] [--json OUT.json]\n"
    "\n"
    "Segments INPUT (STL/OBJ/OFF) and scores it against ABC-style YAML ground truth\n"
    "(surfaces[k].type, surfaces[k].face_indices = 0-based triangle ids in file order).\n"
    "Adjacent B-rep faces on the same analytic surface are merged first (1e-4 x bbox diagonal).\n"
    "  --oracle        cluster count = number of merged ground-truth segments\n"
    "  --clusters K    exactly K clusters\n"
    "  --auto          the automatic cluster count (default)\n"
    "  --segments      list every ground-truth segment, not only the worst ones\n"
    "  --json OUT      also write the metrics and the per-segment matches to OUT\n"
    "Prints one JSON line with every metric, then a table. Exit 0 ok, 1 bad input, 2 bad usage.\n";

void usageError(const std::string& message) {
  std::fprintf(stderr, "primseg eval: %s (see primseg eval --help)\n", message.c_str());
}

std::optional<PrimitiveTypeMask> parseTypes(const std::string& text, std::string& problem) {
  PrimitiveTypeMask mask = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    std::string name = text.substr(start, end - start);
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (name == "all") {
      mask |= kAllPrimitiveTypes;
    } else if (std::optional<PrimitiveType> type = primitiveTypeFromName(name)) {
      mask |= typeBit(*type);
    } else {
      problem = "unknown primitive type '" + name + "' in --types (plane, cylinder, sphere, cone)";
      return std::nullopt;
    }
    start = end + 1;
  }
  return mask;
}

std::optional<uint32_t> parseCount(const std::string& text) {
  if (text.empty() || text.size() > 9) return std::nullopt;
  for (char c : text)
    if (c < '0' || c > '9') return std::nullopt;
  const unsigned long value = std::strtoul(text.c_str(), nullptr, 10);
  if (value == 0) return std::nullopt;
  return static_cast<uint32_t>(value);
}

// Returns an exit code when parsing ends the command (usage error), nothing otherwise.
std::optional<int> parseArguments(int argc, char** argv, EvalArguments& out) {
  bool modeGiven = false;
  auto setMode = [&](ClusterMode mode) -> bool {
    if (modeGiven && out.mode != mode) {
      usageError("--clusters, --oracle and --auto exclude each other");
      return false;
    }
    modeGiven = true;
    out.mode = mode;
    return true;
  };
  for (int i = 1; i < argc; ++i) {
    std::string argument = argv[i];
    std::optional<std::string> inlineValue;
    if (argument.rfind("--", 0) == 0) {
      const size_t equals = argument.find('=');
      if (equals != std::string::npos) {
        inlineValue = argument.substr(equals + 1);
        argument = argument.substr(0, equals);
      }
    }
    auto takeValue = [&](std::string& value) -> bool {
      if (inlineValue) {
        value = *inlineValue;
      } else if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
        value = argv[++i];
      } else {
        usageError(argument + " needs a value");
        return false;
      }
      return true;
    };
    auto noValue = [&]() -> bool {
      if (!inlineValue) return true;
      usageError(argument + " takes no value");
      return false;
    };
    std::string value;
    if (argument == "--help" || argument == "-h") {
      out.help = true;
      return std::nullopt;
    } else if (argument == "--truth") {
      if (!takeValue(value)) return kEvalExitUsage;
      out.truth = value;
    } else if (argument == "--clusters") {
      if (!takeValue(value)) return kEvalExitUsage;
      const std::optional<uint32_t> count = parseCount(value);
      if (!count) {
        usageError("--clusters needs a positive integer, got '" + value + "'");
        return kEvalExitUsage;
      }
      if (!setMode(ClusterMode::kFixed)) return kEvalExitUsage;
      out.clusterCount = *count;
    } else if (argument == "--oracle") {
      if (!noValue() || !setMode(ClusterMode::kOracle)) return kEvalExitUsage;
    } else if (argument == "--auto") {
      if (!noValue() || !setMode(ClusterMode::kAutomatic)) return kEvalExitUsage;
    } else if (argument == "--types") {
      if (!takeValue(value)) return kEvalExitUsage;
      std::string problem;
      const std::optional<PrimitiveTypeMask> mask = parseTypes(value, problem);
      if (!mask) {
        usageError(problem);
        return kEvalExitUsage;
      }
      out.types = *mask;
    } else if (argument == "--no-smoothness") {
      if (!noValue()) return kEvalExitUsage;
      out.smoothness = false;
    } else if (argument == "--no-refine") {
      if (!noValue()) return kEvalExitUsage;
      out.refine = false;
    } else if (argument == "--segments") {
      if (!noValue()) return kEvalExitUsage;
      out.listAllSegments = true;
    } else if (argument == "--json") {
      if (!takeValue(value)) return kEvalExitUsage;
      out.jsonPath = value;
    } else if (argument.size() > 1 && argument[0] == '-') {
      usageError("unknown option '" + argument + "'");
      return kEvalExitUsage;
    } else if (out.input.empty()) {
      out.input = argument;
    } else {
      usageError("more than one input file ('" + out.input + "', '" + argument + "')");
      return kEvalExitUsage;
    }
  }
  if (out.input.empty()) {
    usageError("missing INPUT mesh");
    return kEvalExitUsage;
  }
  if (out.truth.empty()) {
    usageError("missing --truth LABELS.yml");
    return kEvalExitUsage;
  }
  return std::nullopt;
}

// ---- output ------------------------------------------------------------------------------------

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

std::string typeLabel(const std::optional<PrimitiveType>& type) {
  return type ? primitiveTypeName(*type) : "other";
}

std::string modeName(ClusterMode mode) {
  switch (mode) {
    case ClusterMode::kOracle:
      return "oracle";
    case ClusterMode::kFixed:
      return "clusters";
    case ClusterMode::kAutomatic:
      break;
  }
  return "auto";
}

struct Timings {
  double loadSeconds = 0.0;
  double segmentSeconds = 0.0;
  double evaluateSeconds = 0.0;
  double totalSeconds = 0.0;
};

std::string metricsJson(const EvalArguments& arguments, const Mesh& mesh, size_t truthSurfaces,
                        const QualityReport& report, uint32_t requestedClusters,
                        const Timings& timings, bool withMatches, const GroundTruth& truth) {
  std::string json = "{";
  auto member = [&json](const char* key, const std::string& value) {
    if (json.size() > 1) json += ",";
    json += jsonString(key) + ":" + value;
  };
  member("input", jsonString(arguments.input));
  member("truth", jsonString(arguments.truth));
  member("mode", jsonString(modeName(arguments.mode)));
  member("faces", std::to_string(mesh.faceCount()));
  member("truth_surfaces", std::to_string(truthSurfaces));
  member("truth_segments", std::to_string(report.truthSegmentCount));
  member("unlabelled_faces", std::to_string(report.unlabelledFaces));
  member("requested_clusters",
         requestedClusters ? std::to_string(requestedClusters) : std::string("null"));
  member("clusters", std::to_string(report.predictedClusterCount));
  member("count_ratio", report.truthSegmentCount
                            ? jsonNumber(static_cast<double>(report.predictedClusterCount) /
                                         report.truthSegmentCount)
                            : "null");
  member("seg_miou", jsonNumber(report.segMeanIoU));
  member("typed_segments", std::to_string(report.typedSegmentCount));
  member("type_acc_segments",
         report.typedSegmentCount ? jsonNumber(report.typeAccuracySegments) : "null");
  member("type_acc_area", report.typedArea > 0.0 ? jsonNumber(report.typeAccuracyArea) : "null");
  member("bd_rate", jsonNumber(report.bdRate));
  member("rms_rel", jsonNumber(report.relativeRms));
  member("max_rel", jsonNumber(report.relativeMaxError));
  member("seconds", jsonNumber(timings.segmentSeconds));
  member("load_seconds", jsonNumber(timings.loadSeconds));
  member("total_seconds", jsonNumber(timings.totalSeconds));
  if (withMatches) {
    std::string matches = "[";
    for (const SegmentMatch& match : report.matches) {
      if (matches.size() > 1) matches += ",";
      const TruthSurface& surface = truth.surfaces[match.truthSegment];
      std::string sources = "[";
      for (uint32_t s : surface.sourceSurfaces)
        sources += (sources.size() > 1 ? "," : "") + std::to_string(s);
      sources += "]";
      const auto clusterId = [](uint32_t c) {
        return c == kNoMatch ? std::string("null") : std::to_string(c);
      };
      matches += "{\"segment\":" + std::to_string(match.truthSegment) +
                 ",\"type\":" + jsonString(typeLabel(match.truthType)) +
                 ",\"file_type\":" + jsonString(surface.typeName) +
                 ",\"faces\":" + std::to_string(match.truthFaces) +
                 ",\"area\":" + jsonNumber(match.truthArea) + ",\"source_surfaces\":" + sources +
                 ",\"cluster\":" + clusterId(match.matchedCluster) + ",\"cluster_type\":" +
                 (match.clusterType ? jsonString(primitiveTypeName(*match.clusterType))
                                    : std::string("null")) +
                 ",\"iou\":" + jsonNumber(match.iou) +
                 ",\"best_cluster\":" + clusterId(match.bestOverlapCluster) +
                 ",\"best_fraction\":" + jsonNumber(match.bestOverlapFraction) + "}";
    }
    member("matches", matches + "]");
  }
  return json + "}";
}

void printTable(const EvalArguments& arguments, size_t truthSurfaces, const QualityReport& report,
                uint32_t requestedClusters, const Timings& timings, const GroundTruth& truth) {
  std::printf("\nprimseg eval  %s\n  truth        %s\n", arguments.input.c_str(),
              arguments.truth.c_str());
  std::printf("  %-26s %s", "mode", modeName(arguments.mode).c_str());
  if (requestedClusters) std::printf(" (K = %u)", requestedClusters);
  std::printf("\n  %-26s %u (merged from %zu B-rep faces; %zu mesh faces unlabelled)\n",
              "ground-truth segments", report.truthSegmentCount, truthSurfaces,
              report.unlabelledFaces);
  std::printf("  %-26s %u", "predicted clusters", report.predictedClusterCount);
  if (report.truthSegmentCount)
    std::printf(" (%.2f x ground truth)",
                static_cast<double>(report.predictedClusterCount) / report.truthSegmentCount);
  std::printf("\n  %-26s %.4f\n", "seg mIoU", report.segMeanIoU);
  if (report.typedSegmentCount)
    std::printf("  %-26s %.4f (%u of %u plane/cylinder/sphere/cone segments)\n",
                "type accuracy (segments)", report.typeAccuracySegments,
                report.typedSegmentsCorrect, report.typedSegmentCount);
  else
    std::printf("  %-26s n/a (no target-type segments)\n", "type accuracy (segments)");
  if (report.typedArea > 0.0)
    std::printf("  %-26s %.4f\n", "type accuracy (area)", report.typeAccuracyArea);
  else
    std::printf("  %-26s n/a\n", "type accuracy (area)");
  std::printf("  %-26s %.4f\n", "B/D rate", report.bdRate);
  std::printf("  %-26s %.3g\n", "rms / bbox diagonal", report.relativeRms);
  std::printf("  %-26s %.3g\n", "max error / bbox diagonal", report.relativeMaxError);
  std::printf("  %-26s segment %.3f, load %.3f, total %.3f\n", "seconds", timings.segmentSeconds,
              timings.loadSeconds, timings.totalSeconds);

  // Per-segment rows, worst first: where the lead looks when a number drops.
  std::vector<const SegmentMatch*> rows;
  for (const SegmentMatch& match : report.matches) rows.push_back(&match);
  std::stable_sort(rows.begin(), rows.end(),
                   [](const SegmentMatch* a, const SegmentMatch* b) { return a->iou < b->iou; });
  const size_t shown = arguments.listAllSegments ? rows.size() : std::min<size_t>(rows.size(), 10);
  if (shown == 0) return;
  double totalArea = 0.0;
  for (const SegmentMatch& match : report.matches) totalArea += match.truthArea;
  std::printf("\n  %s ground-truth segments%s:\n", arguments.listAllSegments ? "all" : "worst",
              arguments.listAllSegments ? " (lowest IoU first)" : " (lowest IoU)");
  std::printf("  %7s %-10s %7s %7s %8s %-9s %7s %8s %6s  %s\n", "segment", "type", "faces", "area%",
              "cluster", "c.type", "IoU", "best", "share", "B-rep faces");
  for (size_t i = 0; i < shown; ++i) {
    const SegmentMatch& m = *rows[i];
    const TruthSurface& surface = truth.surfaces[m.truthSegment];
    std::string sources;
    for (size_t k = 0; k < surface.sourceSurfaces.size() && k < 6; ++k)
      sources += (k ? "," : "") + std::to_string(surface.sourceSurfaces[k]);
    if (surface.sourceSurfaces.size() > 6) sources += ",...";
    const std::string cluster =
        m.matchedCluster == kNoMatch ? std::string("-") : std::to_string(m.matchedCluster);
    const std::string best =
        m.bestOverlapCluster == kNoMatch ? std::string("-") : std::to_string(m.bestOverlapCluster);
    std::printf("  %7u %-10s %7u %7.2f %8s %-9s %7.4f %8s %6.2f  %s\n", m.truthSegment,
                (m.truthType ? primitiveTypeName(*m.truthType) : surface.typeName.c_str()),
                m.truthFaces, totalArea > 0.0 ? 100.0 * m.truthArea / totalArea : 0.0,
                cluster.c_str(), m.clusterType ? primitiveTypeName(*m.clusterType) : "-", m.iou,
                best.c_str(), m.bestOverlapFraction, sources.c_str());
  }
}

bool writeTextFile(const std::string& path, const std::string& text) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return false;
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  return std::fclose(file) == 0 && written;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int runEvalCommand(int argc, char** argv) {
  EvalArguments arguments;
  if (std::optional<int> exitCode = parseArguments(argc, argv, arguments)) return *exitCode;
  if (arguments.help) {
    std::fputs(kEvalUsage, stdout);
    return kEvalExitOk;
  }

  const auto start = std::chrono::steady_clock::now();
  Timings timings;
  Expected<TriangleSoup> soup = readMeshFile(arguments.input);
  if (!soup.ok()) {
    std::fprintf(stderr, "primseg: %s\n", soup.error().message.c_str());
    return kEvalExitBadInput;
  }
  Expected<Mesh> built = buildMesh(soup.value(), WeldOptions{}, arguments.input);
  if (!built.ok()) {
    std::fprintf(stderr, "primseg: %s\n", built.error().message.c_str());
    return kEvalExitBadInput;
  }
  const Mesh& mesh = built.value();
  Expected<GroundTruth> rawTruth = readGroundTruthFile(arguments.truth, mesh);
  if (!rawTruth.ok()) {
    std::fprintf(stderr, "primseg: %s\n", rawTruth.error().message.c_str());
    return kEvalExitBadInput;
  }
  const GroundTruth truth = mergeSameSurfaceSegments(mesh, rawTruth.value());
  timings.loadSeconds = secondsSince(start);

  SegmentOptions options;
  options.allowedTypes = arguments.types;
  options.boundarySmoothness = arguments.smoothness;
  options.refineBoundaries = arguments.refine;
  uint32_t requestedClusters = 0;
  if (arguments.mode == ClusterMode::kOracle) {
    uint32_t segmentsWithArea = 0;
    for (const TruthSurface& surface : truth.surfaces) segmentsWithArea += surface.area > 0.0;
    requestedClusters = std::max<uint32_t>(1, segmentsWithArea);
  } else if (arguments.mode == ClusterMode::kFixed) {
    requestedClusters = arguments.clusterCount;
  }
  if (requestedClusters) {
    options.stop = StopRule::kClusterCount;
    options.clusterCount = requestedClusters;
  }
  if (std::optional<Error> problem = validateOptions(options)) {
    usageError(problem->message);
    return kEvalExitUsage;
  }

  const auto segmentStart = std::chrono::steady_clock::now();
  Expected<SegmentationRun> run = segmentMesh(mesh, options);
  timings.segmentSeconds = secondsSince(segmentStart);
  if (!run.ok()) {
    std::fprintf(stderr, "primseg: %s: %s\n", arguments.input.c_str(), run.error().message.c_str());
    return kEvalExitBadInput;
  }
  const Segmentation& segmentation = run.value().segmentation;
  if (segmentation.faceLabels.size() != mesh.faceCount()) {
    std::fprintf(stderr, "primseg: %s: segmentation has %zu labels for %zu faces\n",
                 arguments.input.c_str(), segmentation.faceLabels.size(), mesh.faceCount());
    return kEvalExitBadInput;
  }
  const QualityReport report = evaluateSegmentation(mesh, truth, segmentation);
  timings.totalSeconds = secondsSince(start);

  const size_t truthSurfaces = rawTruth.value().surfaces.size();
  std::printf("%s\n", metricsJson(arguments, mesh, truthSurfaces, report, requestedClusters,
                                  timings, false, truth)
                          .c_str());
  printTable(arguments, truthSurfaces, report, requestedClusters, timings, truth);
  if (!arguments.jsonPath.empty()) {
    const std::string full = metricsJson(arguments, mesh, truthSurfaces, report, requestedClusters,
                                         timings, true, truth);
    if (!writeTextFile(arguments.jsonPath, full + "\n")) {
      std::fprintf(stderr, "primseg: %s: cannot write the JSON report\n",
                   arguments.jsonPath.c_str());
      return kEvalExitBadInput;
    }
  }
  std::fflush(stdout);
  return kEvalExitOk;
}

}  // namespace primseg::cli
