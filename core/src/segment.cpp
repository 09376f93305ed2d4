#include "primseg/segment.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "automatic_count.h"
#include "cluster_results.h"
#include "clustering.h"
#include "merge_tree_cut.h"
#include "refine.h"

namespace primseg {

std::optional<Error> validateOptions(const SegmentOptions& options) {
  if (options.stop == StopRule::kClusterCount && options.clusterCount < 1)
    return Error{ErrorCode::kInvalidOption, "cluster count must be at least 1"};
  if (options.stop == StopRule::kErrorBound &&
      !(std::isfinite(options.maxError) && options.maxError > 0.0))
    return Error{ErrorCode::kInvalidOption,
                 "max error must be a positive number (relative to the bounding-box diagonal)"};
  if ((options.allowedTypes & kAllPrimitiveTypes) == 0 ||
      (options.allowedTypes & ~kAllPrimitiveTypes) != 0)
    return Error{ErrorCode::kInvalidOption, "at least one primitive type must be enabled"};
  return std::nullopt;
}

uint32_t clusterCountForStop(const MergeTree& tree, const SegmentOptions& options) {
  switch (options.stop) {
    case StopRule::kClusterCount:
      return std::max(tree.minClusterCount(), std::min(options.clusterCount, tree.faceCount));
    case StopRule::kErrorBound: {
      // Merge while the merged cluster's RMS stays within the bound.
      size_t merges = 0;
      while (merges < tree.steps.size() && tree.steps[merges].relativeRms <= options.maxError)
        ++merges;
      return tree.faceCount - static_cast<uint32_t>(merges);
    }
    case StopRule::kAutomatic:
      return tree.automaticClusterCount;
  }
  return tree.automaticClusterCount;
}

Segmentation cutMergeTree(const Mesh& mesh, const MergeTree& tree, uint32_t clusterCount,
                          const SegmentOptions& options) {
  const NormalizedFrame frame = NormalizedFrame::ofMesh(mesh);
  TreeCut cut = cutTree(tree, clusterCount);
  std::vector<ClusterFits> fits =
      fitClusterPrimitives(mesh, frame, cut.faceLabels, cut.clusterTypes, options.allowedTypes);
  if (options.refineBoundaries) {
    std::vector<Primitive> recorded;
    for (const ClusterFits& f : fits) recorded.push_back(f.recorded);
    const std::vector<uint32_t> before = cut.faceLabels;
    if (refineBoundaries(mesh, frame, recorded, cut.faceLabels)) {
      // Only the clusters that gave or took faces need new statistics and fits.
      std::vector<uint8_t> changed(fits.size(), 0);
      for (size_t f = 0; f < before.size(); ++f)
        if (before[f] != cut.faceLabels[f]) changed[before[f]] = changed[cut.faceLabels[f]] = 1;
      fits = fitClusterPrimitives(mesh, frame, cut.faceLabels, cut.clusterTypes,
                                  options.allowedTypes, &fits, &changed);
    }
  }
  return finishSegmentation(mesh, frame, std::move(cut.faceLabels), fits);
}

Expected<SegmentationRun> segmentMesh(const Mesh& mesh, const SegmentOptions& options,
                                      const ProgressCallback& progress) {
  if (auto error = validateOptions(options)) return *error;
  if (mesh.faceCount() == 0) return Error{ErrorCode::kNoFaces, "the mesh has no faces"};
  // The clustering is most of the work: give it 90% of the progress range.
  ProgressCallback clusteringProgress;
  if (progress) clusteringProgress = [&](double fraction) { return progress(0.9 * fraction); };
  ClusteringOptions clusteringOptions;
  clusteringOptions.allowedTypes = options.allowedTypes;
  clusteringOptions.boundarySmoothness = options.boundarySmoothness;
  Expected<MergeTree> tree = buildMergeTree(mesh, clusteringOptions, clusteringProgress);
  if (!tree) return tree.error();

  SegmentationRun run;
  run.tree = std::move(tree).value();
  run.tree.automaticClusterCount = automaticClusterCount(run.tree);
  run.requestedClusterCount = options.stop == StopRule::kClusterCount
                                  ? options.clusterCount
                                  : clusterCountForStop(run.tree, options);
  const uint32_t clusterCount = clusterCountForStop(run.tree, options);
  if (progress && !progress(0.9)) return Error{ErrorCode::kCancelled, "segmentation cancelled"};
  run.segmentation = cutMergeTree(mesh, run.tree, clusterCount, options);
  if (progress) progress(1.0);
  return run;
}

}  // namespace primseg
