// Quality of a segmentation against ground-truth B-rep labels (issue #3), measured the way the
// field does (ParSeNet/HPNet style), but on mesh faces with area weights:
//
//  1. ground truth: one surface per B-rep face, read from ABC-style YAML (`surfaces[k].type`,
//     `surfaces[k].face_indices` as 0-based triangle ids in file order, plus parameters);
//  2. adjacent B-rep faces lying on the same analytic surface are merged (CAD kernels split
//     periodic surfaces at seams; that is no primitive boundary);
//  3. seg mIoU: area-weighted IoU between ground-truth segments and predicted clusters, matched
//     one-to-one by the Hungarian method maximising the total IoU, averaged over all ground-truth
//     segments (an unmatched one counts 0);
//  4. type accuracy by segment and by area over the target types (plane, cylinder, sphere, cone);
//  5. cluster counts, B/D rate and the residuals of the reported primitives.
//
// Everything here is a pure function of its arguments: no I/O except `readGroundTruthFile`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "primseg/mesh.h"
#include "primseg/primitive.h"
#include "primseg/segment.h"
#include "primseg/status.h"

namespace primseg {

/// Label of a face that no ground-truth surface claims.
constexpr uint32_t kNoTruthLabel = std::numeric_limits<uint32_t>::max();
/// Matched cluster of a ground-truth segment that the assignment left unmatched.
constexpr uint32_t kNoMatch = std::numeric_limits<uint32_t>::max();

/// One ground-truth surface (a B-rep face, or after merging a set of them). Parameters are in
/// MESH units (a file's `mesh_to_step_scale` is divided out); absent ones are flagged.
struct TruthSurface {
  std::string typeName;               // as written in the file, e.g. "Cylinder", "BSpline"
  std::optional<PrimitiveType> type;  // nullopt: outside {plane, cylinder, sphere, cone} ("other")
  bool hasLocation = false;
  bool hasAxis = false;
  bool hasRadius = false;
  bool hasAngle = false;
  bool hasApex = false;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  // plane point / axis point / centre
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     // `z_axis`, normalised
  Eigen::Vector3d apex = Eigen::Vector3d::Zero();      // cone apex
  double radius = 0.0;                                 // cone: radius at `location`
  double angle = 0.0;                                  // cone semi-angle, radians
  std::vector<uint32_t> faces;                         // triangle ids, ascending
  std::vector<uint32_t> sourceSurfaces;                // indices into the file's `surfaces` list
  uint32_t sourceLine = 0;  // 1-based line of the (first) entry in the file
  double area = 0.0;        // sum of Mesh::faceAreas over `faces`
};

struct GroundTruth {
  std::vector<TruthSurface> surfaces;
  std::vector<uint32_t> faceSurface;  // per mesh face: index into `surfaces`, or kNoTruthLabel
  size_t unlabelledFaces = 0;         // faces no surface claims (allowed, reported)
  double meshToFileScale = 1.0;       // the file's `mesh_to_step_scale` (1 when absent)
};

/// Parse ABC-style YAML ground truth held in memory. Accepts the subset of YAML these files use:
/// block mappings and sequences, flow sequences `[1, 2]` (also spanning lines), block lists
/// (`- 12` lines), comments, plain and quoted scalars. Errors (code kInvalidTruth) name
/// `nameForMessages` and the line: malformed YAML, no `surfaces:` list, a surface without `type`
/// or `face_indices`, a non-integer or negative index, an index >= `faceCount`, a face claimed by
/// two surfaces. Faces claimed by none are allowed and counted in `unlabelledFaces`.
/// `faceAreas` (optional, size `faceCount`) fills `TruthSurface::area`.
Expected<GroundTruth> parseGroundTruth(const std::string& text, const std::string& nameForMessages,
                                       size_t faceCount, const std::vector<double>& faceAreas = {});

/// Read and parse a ground-truth file for `mesh` (kFileNotFound if it cannot be opened).
Expected<GroundTruth> readGroundTruthFile(const std::string& path, const Mesh& mesh);

/// True when two surfaces are the same analytic surface within `tolerance` (model units) for
/// positions and radii and `tolerance / diagonal` for directions and angles. Only the four
/// target types can match, and only with the same type and all their parameters present:
/// planes (normal up to sign, offset), cylinders (axis line, radius), cones (apex, axis up to
/// sign, angle), spheres (centre, radius).
bool sameAnalyticSurface(const TruthSurface& a, const TruthSurface& b, double tolerance,
                         double diagonal);

/// Merge ground-truth surfaces that share a mesh edge (Mesh edge table) and lie on the same
/// analytic surface within `relativeTolerance * bbox diagonal` (issue #3: 1e-4). Merging is
/// transitive along chains of adjacent pieces. The merged surface keeps the parameters of its
/// first piece, the union of faces and the list of source surfaces. "Other" types never merge.
GroundTruth mergeSameSurfaceSegments(const Mesh& mesh, const GroundTruth& truth,
                                     double relativeTolerance = 1e-4);

/// How one ground-truth segment fared.
struct SegmentMatch {
  uint32_t truthSegment = 0;
  uint32_t matchedCluster = kNoMatch;  // Hungarian partner, kNoMatch if none
  double iou = 0.0;                    // area-weighted IoU with the matched cluster (0 if none)
  std::optional<PrimitiveType> truthType;
  std::optional<PrimitiveType> clusterType;  // type of the matched cluster
  double truthArea = 0.0;
  uint32_t truthFaces = 0;
  uint32_t bestOverlapCluster = kNoMatch;  // the cluster covering most of this segment's area
  double bestOverlapFraction = 0.0;        // that cluster's share of the segment's area
};

struct QualityReport {
  uint32_t truthSegmentCount = 0;      // segments of the truth handed in (after merging)
  uint32_t predictedClusterCount = 0;  // clusters of the segmentation
  double segMeanIoU = 0.0;             // mean over ground-truth segments, unmatched count 0
  uint32_t typedSegmentCount = 0;      // ground-truth segments of a target type
  uint32_t typedSegmentsCorrect = 0;   // of those, matched to a cluster of the same type
  double typeAccuracySegments = 0.0;   // correct / typed (1 when there are no typed segments)
  double typedArea = 0.0;              // area of target-type faces
  double typeAccuracyArea = 0.0;       // fraction of that area whose own cluster has its type
  double bdRate = 0.0;                 // Segmentation::bdRate
  double relativeRms = 0.0;            // area-weighted mean of cluster rms / bbox diagonal
  double relativeMaxError = 0.0;       // max of cluster maxError / bbox diagonal
  size_t unlabelledFaces = 0;          // faces without ground truth (ignored by the IoU)
  std::vector<SegmentMatch> matches;   // one per ground-truth segment, in segment order
};

/// Score `segmentation` against `truth` (usually the output of mergeSameSurfaceSegments).
/// Faces without ground truth take part in no IoU. Preconditions: `faceLabels` has one label per
/// mesh face, each < clusters.size().
QualityReport evaluateSegmentation(const Mesh& mesh, const GroundTruth& truth,
                                   const Segmentation& segmentation);

/// The same from bare per-face labels and per-cluster types (for tests and for callers without a
/// full Segmentation). Residual fields and bdRate are left 0.
QualityReport evaluateLabels(const std::vector<double>& faceAreas, const GroundTruth& truth,
                             const std::vector<uint32_t>& faceLabels,
                             const std::vector<PrimitiveType>& clusterTypes);

}  // namespace primseg
