// bench_speed: times every stage of primseg on one mesh and prints one JSON line, so that
// bench/speed can run each case in its own process (peak memory is then per case).
//
//   bench_speed generate turned|bumpy FACES OUT.stl   write a synthetic mesh (binary STL)
//   bench_speed run INPUT [--clusters K] [--recut K] [--known N]
//
// `run` measures, in this order and as the CLI does them: load (parse the file), mesh build
// (weld, adjacency, components), clustering (the whole merge tree and the automatic count),
// cut + refine + refit at the automatic count, output (the JSON result); then the fixed count
// K (cut + refit + output on the same tree: the clustering does not depend on the stop rule)
// and a re-cut of the tree at another count (labels only, and the full cutMergeTree the
// browser's slider calls). Wall and CPU seconds are both reported: the machine is shared.
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "merge_tree_cut.h"
#include "primseg/mesh.h"
#include "primseg/result_json.h"
#include "primseg/segment.h"
#include "speed_meshes.h"

namespace {

using Clock = std::chrono::steady_clock;

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Wall and CPU time of one stage.
struct Stopwatch {
  Clock::time_point wallStart = Clock::now();
  double cpuStart = cpuSeconds();
  void restart() {
    wallStart = Clock::now();
    cpuStart = cpuSeconds();
  }
  double wall() const { return std::chrono::duration<double>(Clock::now() - wallStart).count(); }
  double cpu() const { return cpuSeconds() - cpuStart; }
};

/// A field of /proc/self/status in kB (VmHWM = peak resident set, VmRSS = current), or -1.
long statusKilobytes(const char* field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const size_t length = std::strlen(field);
  while (std::getline(status, line))
    if (line.compare(0, length, field) == 0 && line.size() > length && line[length] == ':')
      return std::strtol(line.c_str() + length + 1, nullptr, 10);
  rusage usage{};
  if (std::strcmp(field, "VmHWM") == 0 && getrusage(RUSAGE_SELF, &usage) == 0)
    return usage.ru_maxrss;
  return -1;
}

int usage() {
  std::fprintf(stderr,
               "usage: bench_speed generate turned|bumpy FACES OUT.stl\n"
               "       bench_speed run INPUT [--clusters K] [--recut K] [--known N]\n");
  return 2;
}

int generate(const std::string& kind, const std::string& faces, const std::string& path) {
  const long target = std::strtol(faces.c_str(), nullptr, 10);
  if (target < 100) return usage();
  primseg_bench::GeneratedMesh mesh;
  if (kind == "turned")
    mesh = primseg_bench::turnedPart(static_cast<size_t>(target));
  else if (kind == "bumpy")
    mesh = primseg_bench::bumpyTorus(static_cast<size_t>(target));
  else
    return usage();
  if (!primseg_bench::writeBinaryStl(mesh, path)) {
    std::fprintf(stderr, "bench_speed: cannot write %s\n", path.c_str());
    return 1;
  }
  std::printf("{\"faces\":%zu,\"known_primitives\":%d}\n", mesh.faces.size(), mesh.knownPrimitives);
  return 0;
}

/// Small JSON object writer for the one result line.
class JsonLine {
 public:
  void number(const std::string& key, double value) {
    char text[64];
    std::snprintf(text, sizeof(text), "%.6g", value);
    add(key, text);
  }
  void text(const std::string& key, const std::string& value) {
    std::string quoted = "\"";
    for (char c : value) {
      if (c == '"' || c == '\\') quoted += '\\';
      quoted += c;
    }
    add(key, quoted + "\"");
  }
  void stage(const std::string& key, const Stopwatch& watch) {
    number(key + "_s", watch.wall());
    number(key + "_cpu_s", watch.cpu());
  }
  std::string str() const { return "{" + body_.str() + "}"; }

 private:
  void add(const std::string& key, const std::string& value) {
    if (!first_) body_ << ",";
    first_ = false;
    body_ << "\"" << key << "\":" << value;
  }
  std::ostringstream body_;
  bool first_ = true;
};

std::string typeCounts(const primseg::Segmentation& segmentation) {
  std::map<std::string, int> counts;
  for (const primseg::Cluster& cluster : segmentation.clusters)
    ++counts[primseg::primitiveTypeName(cluster.primitive.type)];
  std::string out;
  for (const auto& [name, count] : counts)
    out += (out.empty() ? "" : " ") + std::to_string(count) + " " + name;
  return out;
}

int run(int argc, char** argv) {
  const std::string input = argv[2];
  uint32_t fixedCount = 0, recutCount = 0;
  int known = 0;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    const long value = std::strtol(argv[i + 1], nullptr, 10);
    if (value < 1) return usage();
    if (option == "--clusters")
      fixedCount = static_cast<uint32_t>(value);
    else if (option == "--recut")
      recutCount = static_cast<uint32_t>(value);
    else if (option == "--known")
      known = static_cast<int>(value);
    else
      return usage();
  }
  JsonLine line;
  line.text("input", input);

  Stopwatch total;
  Stopwatch watch;
  primseg::Expected<primseg::TriangleSoup> soup = primseg::readMeshFile(input);
  if (!soup) {
    std::fprintf(stderr, "bench_speed: %s\n", soup.error().message.c_str());
    return 1;
  }
  line.stage("load", watch);
  watch.restart();
  primseg::Expected<primseg::Mesh> built = primseg::buildMesh(soup.value(), {}, input);
  if (!built) {
    std::fprintf(stderr, "bench_speed: %s\n", built.error().message.c_str());
    return 1;
  }
  line.stage("build", watch);
  soup = primseg::TriangleSoup{};  // as the CLI: the soup is gone once the mesh exists
  const primseg::Mesh& mesh = built.value();
  line.number("faces", static_cast<double>(mesh.faceCount()));
  line.number("vertices", static_cast<double>(mesh.vertexCount()));
  line.number("rss_mesh_kb", static_cast<double>(statusKilobytes("VmRSS")));

  // segmentMesh reports 0.9 once the tree and its automatic count exist and before the cut.
  primseg::SegmentOptions options;
  watch.restart();
  Stopwatch cut;
  const primseg::ProgressCallback progress = [&](double fraction) {
    if (fraction >= 0.9 && fraction < 1.0) cut.restart();
    return true;
  };
  primseg::Expected<primseg::SegmentationRun> segmented =
      primseg::segmentMesh(mesh, options, progress);
  if (!segmented) {
    std::fprintf(stderr, "bench_speed: %s\n", segmented.error().message.c_str());
    return 1;
  }
  const double segmentWall = watch.wall(), segmentCpu = watch.cpu();
  line.number("cluster_s", segmentWall - cut.wall());
  line.number("cluster_cpu_s", segmentCpu - cut.cpu());
  line.stage("cut", cut);
  const primseg::SegmentationRun& result = segmented.value();

  watch.restart();
  primseg::ResultJsonInput json;
  json.fileName = input;
  json.mesh = &mesh;
  json.options = &options;
  json.segmentation = &result.segmentation;
  json.tree = &result.tree;
  json.requestedClusterCount = result.requestedClusterCount;
  const size_t jsonBytes = primseg::segmentationToJson(json).size();
  line.stage("output", watch);
  line.stage("total", total);
  line.number("json_bytes", static_cast<double>(jsonBytes));
  line.number("clusters", static_cast<double>(result.segmentation.clusters.size()));
  line.text("types", typeCounts(result.segmentation));
  if (known > 0) line.number("known_primitives", known);

  if (fixedCount > 0) {
    primseg::SegmentOptions fixed = options;
    fixed.stop = primseg::StopRule::kClusterCount;
    fixed.clusterCount = fixedCount;
    watch.restart();
    const primseg::Segmentation atCount = primseg::cutMergeTree(
        mesh, result.tree, primseg::clusterCountForStop(result.tree, fixed), fixed);
    primseg::ResultJsonInput fixedJson = json;
    fixedJson.options = &fixed;
    fixedJson.segmentation = &atCount;
    const size_t bytes = primseg::segmentationToJson(fixedJson).size();
    line.stage("fixed_cut_output", watch);
    line.number("fixed_clusters", static_cast<double>(atCount.clusters.size()));
    line.text("fixed_types", typeCounts(atCount));
    (void)bytes;
  }
  if (recutCount > 0) {
    watch.restart();
    const primseg::TreeCut labelsOnly = primseg::cutTree(result.tree, recutCount);
    line.stage("recut_labels", watch);
    watch.restart();
    const primseg::Segmentation recut =
        primseg::cutMergeTree(mesh, result.tree, recutCount, options);
    line.stage("recut_full", watch);
    line.number("recut_clusters", static_cast<double>(recut.clusters.size()));
    (void)labelsOnly;
  }
  line.number("peak_rss_kb", static_cast<double>(statusKilobytes("VmHWM")));
  std::printf("%s\n", line.str().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 5 && std::string(argv[1]) == "generate") return generate(argv[2], argv[3], argv[4]);
  if (argc >= 3 && std::string(argv[1]) == "run") return run(argc, argv);
  return usage();
}
