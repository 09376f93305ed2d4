// The one entry point shared by the CLI and the wasm module: hierarchical primitive clustering
// of a mesh (the paper's §3-4), recorded as a merge tree, cut into a segmentation.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "primseg/mesh.h"
#include "primseg/primitive.h"
#include "primseg/status.h"

namespace primseg {

enum class StopRule {
  kAutomatic,     // the natural cluster count: the knee of the merge-cost curve (default)
  kClusterCount,  // exactly `clusterCount` clusters (or the fewest the mesh allows)
  kErrorBound,    // merge while every cluster's RMS distance stays <= maxError * bbox diagonal
};

struct SegmentOptions {
  StopRule stop = StopRule::kAutomatic;
  uint32_t clusterCount = 0;  // kClusterCount: >= 1
  double maxError = 0.0;      // kErrorBound: > 0, relative to the bbox diagonal
  PrimitiveTypeMask allowedTypes = kAllPrimitiveTypes;  // non-empty
  bool boundarySmoothness = true;                       // eq. 7 term of the merge cost
  bool refineBoundaries = true;  // post-pass moving boundary faces to a better-fitting neighbour
};

/// Checks ranges; returns an Error with code kInvalidOption naming the bad option.
std::optional<Error> validateOptions(const SegmentOptions& options);

struct Cluster {
  uint32_t id = 0;
  Primitive primitive;
  uint32_t faceCount = 0;
  double area = 0.0;
  double rms = 0.0;  // true RMS distance of the cluster's vertices to its primitive (model units)
  double maxError = 0.0;  // true max distance of the cluster's vertices to its primitive
};

struct Segmentation {
  std::vector<uint32_t> faceLabels;  // input face order, values 0..clusters.size()-1
  std::vector<Cluster> clusters;     // clusters[i].id == i
  std::vector<float>
      vertexError;              // per vertex: distance to its nearest incident cluster's primitive
  double boundaryLength = 0.0;  // total length of edges between different clusters
  double bdRate = 0.0;          // boundaryLength / bbox diagonal (paper Table 1)
};

/// One merge of the hierarchy. Nodes 0..faceCount-1 are the faces; merge i creates node
/// faceCount+i from `left` and `right`.
struct MergeStep {
  uint32_t left = 0;
  uint32_t right = 0;
  float cost = 0.0f;                           // eq. 1 cost at the time of the merge
  float relativeRms = 0.0f;                    // RMS fit error of the union / bbox diagonal
  PrimitiveType type = PrimitiveType::kPlane;  // primitive chosen for the union
};

struct MergeTree {
  uint32_t faceCount = 0;
  uint32_t componentCount = 0;   // the tree is a forest: at least this many clusters remain
  std::vector<MergeStep> steps;  // in merge order
  uint32_t automaticClusterCount = 1;
  uint32_t minClusterCount() const { return faceCount - static_cast<uint32_t>(steps.size()); }
};

/// Called every few percent of the work with a fraction in [0,1]; return false to cancel.
using ProgressCallback = std::function<bool(double fraction)>;

struct SegmentationRun {
  MergeTree tree;
  Segmentation segmentation;
  uint32_t requestedClusterCount = 0;  // what the stop rule asked for before clamping
};

/// Cluster the whole mesh into a merge tree, then cut it by `options.stop`.
/// Fails with kInvalidOption or kCancelled.
Expected<SegmentationRun> segmentMesh(const Mesh& mesh, const SegmentOptions& options,
                                      const ProgressCallback& progress = {});

/// Cluster count the stop rule of `options` picks on `tree`.
uint32_t clusterCountForStop(const MergeTree& tree, const SegmentOptions& options);

/// Replay the first merges of `tree` so that `clusterCount` clusters remain (clamped to
/// [tree.minClusterCount(), faceCount]), refine and fit. Does not re-run the clustering.
Segmentation cutMergeTree(const Mesh& mesh, const MergeTree& tree, uint32_t clusterCount,
                          const SegmentOptions& options);

}  // namespace primseg
