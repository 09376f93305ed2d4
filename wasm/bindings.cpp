// embind surface of the wasm module: one `Session` holds a mesh and its merge tree so that the
// page can re-cut the tree (cluster-count slider) without re-running the clustering.
//
// Every method returns a plain JS value; failures come back as `{error: {code, message}}` and the
// JS wrapper (web/src/primseg/primseg.js) turns them into a typed PrimsegError. No C++ exception
// crosses the boundary, and nothing here is an algorithm: all of that is primseg_core.
#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include "js_convert.h"
#include "primseg/mesh.h"
#include "primseg/ply_writer.h"
#include "primseg/result_json.h"
#include "primseg/segment.h"
#include "primseg/status.h"

namespace primseg::wasm {
namespace {

using emscripten::val;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class Session {
 public:
  /// Parses and welds `bytes` (a Uint8Array) named `fileName` (its extension picks the format).
  /// On success the new mesh replaces the old one and any previous result is dropped; on failure
  /// the previous mesh and result stay, so the page can keep showing them.
  val loadMesh(const val& bytes, const std::string& fileName, double weldTolerance) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<uint8_t> buffer = bytesFromJs(bytes);
    Expected<TriangleSoup> soup = readMeshBytes(buffer.data(), buffer.size(), fileName);
    if (!soup) return errorToJs(soup.error());
    WeldOptions weld;
    weld.relativeTolerance = weldTolerance > 0.0 ? weldTolerance : 0.0;
    Expected<Mesh> mesh = buildMesh(soup.value(), weld, fileName);
    if (!mesh) return errorToJs(mesh.error());

    mesh_ = std::move(mesh).value();
    weld_ = weld;
    fileName_ = fileName;
    loadSeconds_ = secondsSince(start);
    run_.reset();
    val result = meshToJs(*mesh_);
    result.set("fileName", fileName);
    result.set("loadSeconds", loadSeconds_);
    return result;
  }

  /// Clusters the loaded mesh and cuts the tree by `options.stop`. `progress` (optional) is
  /// called with a fraction in [0,1]; returning exactly `false` cancels (error code "cancelled").
  val segment(const val& options, const val& progress) {
    if (!mesh_) return errorToJs(ErrorCode::kNoFaces, "no mesh loaded: call loadMesh first");
    Expected<SegmentOptions> parsed = optionsFromJs(options);
    if (!parsed) return errorToJs(parsed.error());

    ProgressCallback callback;
    if (progress.typeOf().as<std::string>() == "function") {
      callback = [&progress](double fraction) {
        return !progress(fraction).strictlyEquals(val(false));
      };
    }
    const auto start = std::chrono::steady_clock::now();
    Expected<SegmentationRun> run = segmentMesh(*mesh_, parsed.value(), callback);
    if (!run) return errorToJs(run.error());
    segmentSeconds_ = secondsSince(start);
    options_ = parsed.value();
    run_ = std::move(run).value();

    val result = currentResultToJs();
    result.set("tree", mergeTreeToJs(run_->tree));
    result.set("requestedClusterCount", run_->requestedClusterCount);
    return result;
  }

  /// Re-cuts the existing merge tree at `clusterCount` (clamped by the core); no re-clustering.
  val cutAt(double clusterCount) {
    if (!mesh_ || !run_) return errorToJs(ErrorCode::kInvalidOption, "cutAt: segment first");
    if (!(clusterCount >= 1.0) || clusterCount > 4294967295.0) {
      return errorToJs(ErrorCode::kInvalidOption, "cutAt: cluster count must be >= 1");
    }
    const auto start = std::chrono::steady_clock::now();
    run_->segmentation =
        cutMergeTree(*mesh_, run_->tree, static_cast<uint32_t>(clusterCount), options_);
    run_->requestedClusterCount = static_cast<uint32_t>(clusterCount);
    const double cutSeconds = secondsSince(start);
    val result = currentResultToJs();
    result.set("cutSeconds", cutSeconds);
    return result;
  }

  /// Cluster count that `options.stop` would pick on the current tree (for the error-bound
  /// control, which the page then applies with cutAt).
  val clusterCountForOptions(const val& options) {
    if (!run_) return errorToJs(ErrorCode::kInvalidOption, "clusterCountForOptions: segment first");
    Expected<SegmentOptions> parsed = optionsFromJs(options);
    if (!parsed) return errorToJs(parsed.error());
    return val(clusterCountForStop(run_->tree, parsed.value()));
  }

  /// The current result in the CLI's JSON schema (result_json.h), as a string.
  val resultJson() const {
    if (!mesh_ || !run_) return errorToJs(ErrorCode::kInvalidOption, "resultJson: segment first");
    ResultJsonInput input;
    input.fileName = fileName_;
    input.mesh = &*mesh_;
    input.weld = weld_;
    input.options = &options_;
    input.segmentation = &run_->segmentation;
    input.tree = &run_->tree;
    input.requestedClusterCount = run_->requestedClusterCount;
    input.loadSeconds = loadSeconds_;
    input.segmentSeconds = segmentSeconds_;
    input.totalSeconds = loadSeconds_ + segmentSeconds_;
    return val(segmentationToJson(input));
  }

  /// The mesh coloured by cluster as binary PLY bytes (ply_writer.h), as a Uint8Array.
  val coloredPly() const {
    if (!mesh_ || !run_) return errorToJs(ErrorCode::kInvalidOption, "coloredPly: segment first");
    const std::string bytes = meshToColoredPly(*mesh_, run_->segmentation);
    return toUint8Array(std::vector<uint8_t>(bytes.begin(), bytes.end()));
  }

 private:
  val currentResultToJs() const {
    val result = segmentationToJs(run_->segmentation);
    result.set("options", optionsToJs(options_));
    result.set("segmentSeconds", segmentSeconds_);
    result.set("loadSeconds", loadSeconds_);
    return result;
  }

  std::optional<Mesh> mesh_;
  WeldOptions weld_;
  std::string fileName_;
  std::optional<SegmentationRun> run_;
  SegmentOptions options_;
  double loadSeconds_ = 0.0;
  double segmentSeconds_ = 0.0;
};

val version() {
  return val(std::string(PRIMSEG_VERSION));
}

}  // namespace
}  // namespace primseg::wasm

EMSCRIPTEN_BINDINGS(primseg) {
  using primseg::wasm::Session;
  emscripten::class_<Session>("Session")
      .constructor<>()
      .function("loadMesh", &Session::loadMesh)
      .function("segment", &Session::segment)
      .function("cutAt", &Session::cutAt)
      .function("clusterCountForOptions", &Session::clusterCountForOptions)
      .function("resultJson", &Session::resultJson)
      .function("coloredPly", &Session::coloredPly);
  emscripten::function("version", &primseg::wasm::version);
}
