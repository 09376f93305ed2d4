// Segmentation quality against ground truth (issue #3 metric definitions; see evaluation.h).
#include "primseg/evaluation.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include <Eigen/Geometry>

#include "hungarian.h"

namespace primseg {
namespace {

class UnionFind {
 public:
  explicit UnionFind(size_t size) : parent_(size) { std::iota(parent_.begin(), parent_.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  // The smaller index becomes the root, so a merged surface is named after its first piece.
  void unite(uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (b < a) std::swap(a, b);
    parent_[b] = a;
  }

 private:
  std::vector<uint32_t> parent_;
};

// sin of the angle between two unit directions, ignoring their sign.
double directionMismatch(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.cross(b).norm();
}

double distanceToLine(const Eigen::Vector3d& p, const Eigen::Vector3d& linePoint,
                      const Eigen::Vector3d& unitDirection) {
  const Eigen::Vector3d d = p - linePoint;
  return (d - d.dot(unitDirection) * unitDirection).norm();
}

}  // namespace

bool sameAnalyticSurface(const TruthSurface& a, const TruthSurface& b, double tolerance,
                         double diagonal) {
  if (!a.type || !b.type || *a.type != *b.type) return false;
  // A direction error of `directionTolerance` radians moves the surface by about `tolerance`
  // across a part of size `diagonal`.
  const double directionTolerance = diagonal > 0.0 ? tolerance / diagonal : tolerance;
  switch (*a.type) {
    case PrimitiveType::kPlane:
      if (!a.hasLocation || !a.hasAxis || !b.hasLocation || !b.hasAxis) return false;
      return directionMismatch(a.axis, b.axis) <= directionTolerance &&
             std::abs((b.location - a.location).dot(a.axis)) <= tolerance &&
             std::abs((a.location - b.location).dot(b.axis)) <= tolerance;
    case PrimitiveType::kCylinder:
      if (!a.hasLocation || !a.hasAxis || !a.hasRadius || !b.hasLocation || !b.hasAxis ||
          !b.hasRadius)
        return false;
      return directionMismatch(a.axis, b.axis) <= directionTolerance &&
             distanceToLine(b.location, a.location, a.axis) <= tolerance &&
             distanceToLine(a.location, b.location, b.axis) <= tolerance &&
             std::abs(a.radius - b.radius) <= tolerance;
    case PrimitiveType::kSphere:
      if (!a.hasLocation || !a.hasRadius || !b.hasLocation || !b.hasRadius) return false;
      return (a.location - b.location).norm() <= tolerance &&
             std::abs(a.radius - b.radius) <= tolerance;
    case PrimitiveType::kCone:
      if (!a.hasApex || !a.hasAxis || !a.hasAngle || !b.hasApex || !b.hasAxis || !b.hasAngle)
        return false;
      return (a.apex - b.apex).norm() <= tolerance &&
             directionMismatch(a.axis, b.axis) <= directionTolerance &&
             std::abs(std::abs(a.angle) - std::abs(b.angle)) <= directionTolerance;
  }
  return false;
}

GroundTruth mergeSameSurfaceSegments(const Mesh& mesh, const GroundTruth& truth,
                                     double relativeTolerance) {
  const size_t surfaceCount = truth.surfaces.size();
  const double diagonal = mesh.bboxDiagonal();
  const double tolerance = relativeTolerance * diagonal;
  UnionFind groups(surfaceCount);

  const size_t edgeCount = mesh.edgeVertices.size();
  for (size_t e = 0; e < edgeCount && e + 1 < mesh.edgeFaceOffsets.size(); ++e) {
    const uint32_t begin = mesh.edgeFaceOffsets[e];
    const uint32_t end = mesh.edgeFaceOffsets[e + 1];
    for (uint32_t i = begin; i < end; ++i) {
      for (uint32_t j = i + 1; j < end; ++j) {
        const uint32_t faceA = mesh.edgeFaceList[i];
        const uint32_t faceB = mesh.edgeFaceList[j];
        if (faceA >= truth.faceSurface.size() || faceB >= truth.faceSurface.size()) continue;
        const uint32_t sa = truth.faceSurface[faceA];
        const uint32_t sb = truth.faceSurface[faceB];
        if (sa == kNoTruthLabel || sb == kNoTruthLabel || sa == sb) continue;
        if (groups.find(sa) == groups.find(sb)) continue;
        if (sameAnalyticSurface(truth.surfaces[sa], truth.surfaces[sb], tolerance, diagonal))
          groups.unite(sa, sb);
      }
    }
  }

  GroundTruth merged;
  merged.meshToFileScale = truth.meshToFileScale;
  merged.unlabelledFaces = truth.unlabelledFaces;
  std::vector<uint32_t> newIndex(surfaceCount, kNoTruthLabel);
  for (uint32_t s = 0; s < surfaceCount; ++s) {
    if (truth.surfaces[s].faces.empty()) continue;  // nothing to score
    const uint32_t root = groups.find(s);
    if (newIndex[root] == kNoTruthLabel) {
      newIndex[root] = static_cast<uint32_t>(merged.surfaces.size());
      TruthSurface first = truth.surfaces[s];
      first.sourceSurfaces.clear();
      first.faces.clear();
      first.area = 0.0;
      merged.surfaces.push_back(std::move(first));
    }
    TruthSurface& target = merged.surfaces[newIndex[root]];
    const TruthSurface& piece = truth.surfaces[s];
    target.faces.insert(target.faces.end(), piece.faces.begin(), piece.faces.end());
    target.sourceSurfaces.insert(target.sourceSurfaces.end(), piece.sourceSurfaces.begin(),
                                 piece.sourceSurfaces.end());
    target.area += piece.area;
    newIndex[s] = newIndex[root];
  }
  for (TruthSurface& surface : merged.surfaces)
    std::sort(surface.faces.begin(), surface.faces.end());
  merged.faceSurface.resize(truth.faceSurface.size());
  for (size_t f = 0; f < truth.faceSurface.size(); ++f) {
    const uint32_t s = truth.faceSurface[f];
    merged.faceSurface[f] = s == kNoTruthLabel ? kNoTruthLabel : newIndex[s];
  }
  return merged;
}

QualityReport evaluateLabels(const std::vector<double>& faceAreas, const GroundTruth& truth,
                             const std::vector<uint32_t>& faceLabels,
                             const std::vector<PrimitiveType>& clusterTypes) {
  QualityReport report;
  const size_t faceCount =
      std::min({faceAreas.size(), faceLabels.size(), truth.faceSurface.size()});
  const size_t segmentCount = truth.surfaces.size();
  size_t clusterCount = clusterTypes.size();
  for (size_t f = 0; f < faceCount; ++f)
    clusterCount = std::max(clusterCount, static_cast<size_t>(faceLabels[f]) + 1);
  report.predictedClusterCount = static_cast<uint32_t>(clusterTypes.size());
  report.unlabelledFaces = truth.unlabelledFaces;
  auto typeOfCluster = [&](uint32_t c) -> std::optional<PrimitiveType> {
    if (c < clusterTypes.size()) return clusterTypes[c];
    return std::nullopt;
  };

  // Areas per segment and per cluster over the labelled faces, and the overlaps as a sorted list
  // of (segment, cluster) keys: linear memory whatever the two counts are.
  std::vector<double> segmentArea(segmentCount, 0.0);
  std::vector<double> clusterArea(clusterCount, 0.0);
  std::vector<std::pair<uint64_t, double>> overlaps;
  overlaps.reserve(faceCount);
  double typedArea = 0.0;
  double typedAreaCorrect = 0.0;
  for (size_t f = 0; f < faceCount; ++f) {
    const uint32_t s = truth.faceSurface[f];
    if (s == kNoTruthLabel || s >= segmentCount) continue;
    const uint32_t c = faceLabels[f];
    const double area = faceAreas[f];
    segmentArea[s] += area;
    clusterArea[c] += area;
    overlaps.emplace_back(static_cast<uint64_t>(s) * clusterCount + c, area);
    if (const auto& truthType = truth.surfaces[s].type) {
      typedArea += area;
      if (typeOfCluster(c) == truthType) typedAreaCorrect += area;
    }
  }
  std::sort(overlaps.begin(), overlaps.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });

  // Only clusters touching some segment can gain IoU: the assignment runs over those columns.
  std::vector<uint32_t> columnCluster;
  std::vector<uint32_t> columnOfCluster(clusterCount, kNoMatch);
  for (const auto& overlap : overlaps) {
    const uint32_t c = static_cast<uint32_t>(overlap.first % clusterCount);
    if (columnOfCluster[c] == kNoMatch) {
      columnOfCluster[c] = static_cast<uint32_t>(columnCluster.size());
      columnCluster.push_back(c);
    }
  }
  const size_t columns = columnCluster.size();
  std::vector<double> iou(segmentCount * columns, 0.0);
  std::vector<double> intersection(segmentCount * columns, 0.0);
  for (const auto& overlap : overlaps) {
    const size_t s = static_cast<size_t>(overlap.first / clusterCount);
    const uint32_t c = static_cast<uint32_t>(overlap.first % clusterCount);
    intersection[s * columns + columnOfCluster[c]] += overlap.second;
  }
  for (size_t s = 0; s < segmentCount; ++s) {
    for (size_t j = 0; j < columns; ++j) {
      const double inter = intersection[s * columns + j];
      const double unionArea = segmentArea[s] + clusterArea[columnCluster[j]] - inter;
      iou[s * columns + j] = unionArea > 0.0 ? inter / unionArea : 0.0;
    }
  }
  const std::vector<int> assignment = detail::solveMaxWeightAssignment(iou, segmentCount, columns);

  double iouSum = 0.0;
  report.matches.resize(segmentCount);
  for (size_t s = 0; s < segmentCount; ++s) {
    SegmentMatch& match = report.matches[s];
    match.truthSegment = static_cast<uint32_t>(s);
    match.truthType = truth.surfaces[s].type;
    match.truthArea = segmentArea[s];
    match.truthFaces = static_cast<uint32_t>(truth.surfaces[s].faces.size());
    for (size_t j = 0; j < columns; ++j) {
      const double inter = intersection[s * columns + j];
      if (segmentArea[s] > 0.0 && inter / segmentArea[s] > match.bestOverlapFraction) {
        match.bestOverlapFraction = inter / segmentArea[s];
        match.bestOverlapCluster = columnCluster[j];
      }
    }
    const int column = assignment[s];
    if (column != detail::kUnassigned && iou[s * columns + static_cast<size_t>(column)] > 0.0) {
      match.matchedCluster = columnCluster[static_cast<size_t>(column)];
      match.iou = iou[s * columns + static_cast<size_t>(column)];
      match.clusterType = typeOfCluster(match.matchedCluster);
    }
    // A segment without area (only degenerate faces, or none) has nothing to score.
    if (!(segmentArea[s] > 0.0)) continue;
    ++report.truthSegmentCount;
    iouSum += match.iou;
    if (match.truthType) {
      ++report.typedSegmentCount;
      if (match.clusterType == match.truthType) ++report.typedSegmentsCorrect;
    }
  }
  report.segMeanIoU = report.truthSegmentCount ? iouSum / report.truthSegmentCount : 0.0;
  report.typeAccuracySegments =
      report.typedSegmentCount
          ? static_cast<double>(report.typedSegmentsCorrect) / report.typedSegmentCount
          : 1.0;
  report.typedArea = typedArea;
  report.typeAccuracyArea = typedArea > 0.0 ? typedAreaCorrect / typedArea : 1.0;
  return report;
}

QualityReport evaluateSegmentation(const Mesh& mesh, const GroundTruth& truth,
                                   const Segmentation& segmentation) {
  std::vector<PrimitiveType> clusterTypes;
  clusterTypes.reserve(segmentation.clusters.size());
  for (const Cluster& cluster : segmentation.clusters)
    clusterTypes.push_back(cluster.primitive.type);
  QualityReport report =
      evaluateLabels(mesh.faceAreas, truth, segmentation.faceLabels, clusterTypes);
  report.bdRate = segmentation.bdRate;

  const double diagonal = mesh.bboxDiagonal();
  double weightedRms = 0.0;
  double totalArea = 0.0;
  double maxError = 0.0;
  for (const Cluster& cluster : segmentation.clusters) {
    weightedRms += cluster.area * cluster.rms;
    totalArea += cluster.area;
    maxError = std::max(maxError, cluster.maxError);
  }
  if (diagonal > 0.0) {
    report.relativeRms = totalArea > 0.0 ? weightedRms / totalArea / diagonal : 0.0;
    report.relativeMaxError = maxError / diagonal;
  }
  return report;
}

}  // namespace primseg
