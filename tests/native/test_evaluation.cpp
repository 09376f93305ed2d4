// Evaluation against ground truth: the YAML reader, same-surface merging, the Hungarian
// assignment and the metrics, on hand-built inputs whose answers are known.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "hungarian.h"
#include "primseg/evaluation.h"
#include "primseg/mesh.h"

namespace primseg {
namespace {

// ---- helpers -----------------------------------------------------------------------------------

// A Mesh with exactly what the evaluation reads (areas, edge table, bbox), built here so the
// tests do not depend on welding.
Mesh meshFromTriangles(const std::vector<Eigen::Vector3d>& vertices,
                       const std::vector<Triangle>& faces) {
  Mesh mesh;
  mesh.vertices = vertices;
  mesh.faces = faces;
  mesh.bboxMin = mesh.bboxMax = vertices.front();
  for (const auto& v : vertices) {
    mesh.bboxMin = mesh.bboxMin.cwiseMin(v);
    mesh.bboxMax = mesh.bboxMax.cwiseMax(v);
  }
  std::map<std::array<uint32_t, 2>, std::vector<uint32_t>> facesOfEdge;
  for (uint32_t f = 0; f < faces.size(); ++f) {
    const auto& t = faces[f];
    const Eigen::Vector3d n =
        (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    mesh.faceAreas.push_back(0.5 * n.norm());
    mesh.faceNormals.push_back(n.normalized());
    mesh.faceIsDegenerate.push_back(0);
    for (int k = 0; k < 3; ++k) {
      uint32_t a = t[k], b = t[(k + 1) % 3];
      if (b < a) std::swap(a, b);
      facesOfEdge[{a, b}].push_back(f);
    }
  }
  mesh.edgeFaceOffsets.push_back(0);
  for (const auto& entry : facesOfEdge) {
    mesh.edgeVertices.push_back(entry.first);
    for (uint32_t f : entry.second) mesh.edgeFaceList.push_back(f);
    mesh.edgeFaceOffsets.push_back(static_cast<uint32_t>(mesh.edgeFaceList.size()));
  }
  return mesh;
}

// A strip of `quads` unit squares along x in the plane z = 0: 2 triangles per square,
// triangles 2i and 2i+1 form square i; squares i and i+1 share an edge.
Mesh planarStrip(int quads) {
  std::vector<Eigen::Vector3d> vertices;
  for (int i = 0; i <= quads; ++i) {
    vertices.emplace_back(i, 0, 0);
    vertices.emplace_back(i, 1, 0);
  }
  std::vector<Triangle> faces;
  for (uint32_t i = 0; i < static_cast<uint32_t>(quads); ++i) {
    faces.push_back({2 * i, 2 * i + 2, 2 * i + 3});
    faces.push_back({2 * i, 2 * i + 3, 2 * i + 1});
  }
  return meshFromTriangles(vertices, faces);
}

// Ground truth from a per-face surface id (kNoTruthLabel allowed) and one type per surface.
GroundTruth truthFromLabels(const std::vector<uint32_t>& faceSurface,
                            const std::vector<std::optional<PrimitiveType>>& types,
                            const std::vector<double>& faceAreas) {
  GroundTruth truth;
  truth.faceSurface = faceSurface;
  truth.surfaces.resize(types.size());
  for (size_t s = 0; s < types.size(); ++s) {
    truth.surfaces[s].type = types[s];
    truth.surfaces[s].sourceSurfaces = {static_cast<uint32_t>(s)};
  }
  for (size_t f = 0; f < faceSurface.size(); ++f) {
    if (faceSurface[f] == kNoTruthLabel) {
      ++truth.unlabelledFaces;
      continue;
    }
    truth.surfaces[faceSurface[f]].faces.push_back(static_cast<uint32_t>(f));
    truth.surfaces[faceSurface[f]].area += faceAreas[f];
  }
  return truth;
}

double assignmentCost(const std::vector<double>& cost, size_t cols,
                      const std::vector<int>& assignment) {
  double total = 0.0;
  for (size_t i = 0; i < assignment.size(); ++i)
    if (assignment[i] != detail::kUnassigned) total += cost[i * cols + assignment[i]];
  return total;
}

// Minimum over all injective assignments of the smaller side, by exhaustive search.
double bruteForceMinCost(const std::vector<double>& cost, size_t rows, size_t cols) {
  const bool transpose = rows > cols;
  const size_t small = transpose ? cols : rows;
  const size_t large = transpose ? rows : cols;
  std::vector<size_t> pick(large);
  std::iota(pick.begin(), pick.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  // Every permutation of the large side; its first `small` entries are one injection.
  do {
    double total = 0.0;
    for (size_t i = 0; i < small; ++i)
      total += transpose ? cost[pick[i] * cols + i] : cost[i * cols + pick[i]];
    best = std::min(best, total);
  } while (std::next_permutation(pick.begin(), pick.end()));
  return best;
}

}  // namespace

// ---- Hungarian ----------------------------------------------------------------------------------

TEST(Hungarian, SolvesAKnownSquareProblem) {
  // Optimum: row0->col1 (1), row1->col0 (2), row2->col2 (2) = 5.
  const std::vector<double> cost = {4, 1, 3,  //
                                    2, 0, 5,  //
                                    3, 2, 2};
  const std::vector<int> assignment = detail::solveMinCostAssignment(cost, 3, 3);
  EXPECT_EQ(assignment, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(assignmentCost(cost, 3, assignment), 5.0);
}

TEST(Hungarian, MatchesBruteForceOnRandomRectangularMatrices) {
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> value(-3.0, 7.0);
  std::uniform_int_distribution<int> smallInt(0, 3);
  for (int trial = 0; trial < 300; ++trial) {
    const size_t rows = 1 + trial % 6;
    const size_t cols = 1 + (trial / 6) % 6;
    std::vector<double> cost(rows * cols);
    // Half the trials use small integers: many ties, the hard case for potentials.
    for (double& c : cost) c = trial % 2 ? value(random) : smallInt(random);
    const std::vector<int> assignment = detail::solveMinCostAssignment(cost, rows, cols);
    ASSERT_EQ(assignment.size(), rows);
    std::vector<int> used(cols, 0);
    size_t assigned = 0;
    for (int column : assignment) {
      if (column == detail::kUnassigned) continue;
      ASSERT_GE(column, 0);
      ASSERT_LT(static_cast<size_t>(column), cols);
      ASSERT_EQ(used[column]++, 0) << "column used twice";
      ++assigned;
    }
    EXPECT_EQ(assigned, std::min(rows, cols));
    EXPECT_NEAR(assignmentCost(cost, cols, assignment), bruteForceMinCost(cost, rows, cols), 1e-9)
        << rows << "x" << cols << " trial " << trial;
  }
}

TEST(Hungarian, MaximisesWeight) {
  const std::vector<double> weight = {0.9, 0.8,  //
                                      0.85, 0.1};
  // Greedy would take 0.9 then 0.1 (1.0); the optimum is 0.8 + 0.85.
  EXPECT_EQ(detail::solveMaxWeightAssignment(weight, 2, 2), (std::vector<int>{1, 0}));
}

TEST(Hungarian, HandlesEmptySides) {
  EXPECT_EQ(detail::solveMinCostAssignment({}, 3, 0), (std::vector<int>(3, detail::kUnassigned)));
  EXPECT_TRUE(detail::solveMinCostAssignment({}, 0, 4).empty());
}

// ---- Metrics on hand-made labels ----------------------------------------------------------------

class LabelMetrics : public ::testing::Test {
 protected:
  // Eight faces; GT segment 0 = faces 0..3 (plane), segment 1 = faces 4..7 (cylinder).
  std::vector<double> areas = std::vector<double>(8, 1.0);
  GroundTruth truth = truthFromLabels({0, 0, 0, 0, 1, 1, 1, 1},
                                      {PrimitiveType::kPlane, PrimitiveType::kCylinder}, areas);
};

TEST_F(LabelMetrics, PerfectMatchScoresOne) {
  const QualityReport report = evaluateLabels(areas, truth, {0, 0, 0, 0, 1, 1, 1, 1},
                                              {PrimitiveType::kPlane, PrimitiveType::kCylinder});
  EXPECT_DOUBLE_EQ(report.segMeanIoU, 1.0);
  EXPECT_DOUBLE_EQ(report.typeAccuracySegments, 1.0);
  EXPECT_DOUBLE_EQ(report.typeAccuracyArea, 1.0);
  EXPECT_EQ(report.truthSegmentCount, 2u);
  EXPECT_EQ(report.predictedClusterCount, 2u);
  ASSERT_EQ(report.matches.size(), 2u);
  EXPECT_EQ(report.matches[0].matchedCluster, 0u);
  EXPECT_EQ(report.matches[1].matchedCluster, 1u);
}

TEST_F(LabelMetrics, ClusterNumberingDoesNotMatter) {
  const QualityReport report = evaluateLabels(areas, truth, {1, 1, 1, 1, 0, 0, 0, 0},
                                              {PrimitiveType::kCylinder, PrimitiveType::kPlane});
  EXPECT_DOUBLE_EQ(report.segMeanIoU, 1.0);
  EXPECT_DOUBLE_EQ(report.typeAccuracySegments, 1.0);
  EXPECT_EQ(report.matches[0].matchedCluster, 1u);
}

TEST_F(LabelMetrics, SplitSegmentGivesHalfIoU) {
  // Segment 0 split in two halves: its best match has IoU 2/4; segment 1 intact.
  const QualityReport report =
      evaluateLabels(areas, truth, {0, 0, 2, 2, 1, 1, 1, 1},
                     {PrimitiveType::kPlane, PrimitiveType::kCylinder, PrimitiveType::kPlane});
  EXPECT_DOUBLE_EQ(report.matches[0].iou, 0.5);
  EXPECT_DOUBLE_EQ(report.matches[1].iou, 1.0);
  EXPECT_DOUBLE_EQ(report.segMeanIoU, 0.75);
  EXPECT_EQ(report.predictedClusterCount, 3u);
  EXPECT_DOUBLE_EQ(report.matches[0].bestOverlapFraction, 0.5);
}

TEST_F(LabelMetrics, MergedSegmentsLeaveOneUnmatched) {
  // One cluster over everything: IoU 4/8 for the segment it is matched to, 0 for the other.
  const QualityReport report =
      evaluateLabels(areas, truth, std::vector<uint32_t>(8, 0), {PrimitiveType::kPlane});
  EXPECT_DOUBLE_EQ(report.segMeanIoU, 0.25);
  EXPECT_EQ(report.matches[0].matchedCluster, 0u);  // same IoU; the plane match is not required
  EXPECT_EQ(report.matches[1].matchedCluster, kNoMatch);
  EXPECT_DOUBLE_EQ(report.matches[1].iou, 0.0);
  // The unmatched cylinder counts as wrong by segment; by area the plane faces are right.
  EXPECT_DOUBLE_EQ(report.typeAccuracySegments, 0.5);
  EXPECT_DOUBLE_EQ(report.typeAccuracyArea, 0.5);
}

TEST_F(LabelMetrics, IoUIsAreaWeighted) {
  // Face 0 carries most of segment 0's area; a cluster of face 0 alone has IoU 7/10.
  std::vector<double> weighted = {7, 1, 1, 1, 1, 1, 1, 1};
  GroundTruth weightedTruth = truthFromLabels(
      {0, 0, 0, 0, 1, 1, 1, 1}, {PrimitiveType::kPlane, PrimitiveType::kCylinder}, weighted);
  const QualityReport report =
      evaluateLabels(weighted, weightedTruth, {0, 2, 2, 2, 1, 1, 1, 1},
                     {PrimitiveType::kPlane, PrimitiveType::kCylinder, PrimitiveType::kPlane});
  EXPECT_DOUBLE_EQ(report.matches[0].iou, 0.7);
  EXPECT_EQ(report.matches[0].matchedCluster, 0u);
  EXPECT_DOUBLE_EQ(report.segMeanIoU, (0.7 + 1.0) / 2);
}

TEST_F(LabelMetrics, WrongTypeCountsBySegmentAndByArea) {
  std::vector<double> weighted = {1, 1, 1, 1, 2, 2, 2, 2};  // plane area 4, cylinder area 8
  GroundTruth weightedTruth = truthFromLabels(
      {0, 0, 0, 0, 1, 1, 1, 1}, {PrimitiveType::kPlane, PrimitiveType::kCylinder}, weighted);
  const QualityReport report = evaluateLabels(weighted, weightedTruth, {0, 0, 0, 0, 1, 1, 1, 1},
                                              {PrimitiveType::kPlane, PrimitiveType::kCone});
  EXPECT_DOUBLE_EQ(report.segMeanIoU, 1.0);
  EXPECT_EQ(report.typedSegmentCount, 2u);
  EXPECT_EQ(report.typedSegmentsCorrect, 1u);
  EXPECT_DOUBLE_EQ(report.typeAccuracySegments, 0.5);
  EXPECT_DOUBLE_EQ(report.typeAccuracyArea, 4.0 / 12.0);
}

TEST_F(LabelMetrics, OtherTypesCountInIoUButNotInTypeAccuracy) {
  GroundTruth withOther =
      truthFromLabels({0, 0, 0, 0, 1, 1, 1, 1}, {PrimitiveType::kPlane, std::nullopt}, areas);
  const QualityReport report =
      evaluateLabels(areas, withOther, {0, 0, 0, 0, 1, 1, 2, 2},
                     {PrimitiveType::kPlane, PrimitiveType::kSphere, PrimitiveType::kSphere});
  EXPECT_DOUBLE_EQ(report.segMeanIoU, (1.0 + 0.5) / 2);
  EXPECT_EQ(report.typedSegmentCount, 1u);
  EXPECT_DOUBLE_EQ(report.typeAccuracySegments, 1.0);
  EXPECT_DOUBLE_EQ(report.typedArea, 4.0);
  EXPECT_DOUBLE_EQ(report.typeAccuracyArea, 1.0);
}

TEST_F(LabelMetrics, UnlabelledFacesTakeNoPartInTheIoU) {
  GroundTruth partial = truthFromLabels({0, 0, kNoTruthLabel, kNoTruthLabel, 1, 1, 1, 1},
                                        {PrimitiveType::kPlane, PrimitiveType::kCylinder}, areas);
  // Cluster 0 holds faces 0..3: two of them have no truth, so the IoU of segment 0 is still 1.
  const QualityReport report = evaluateLabels(areas, partial, {0, 0, 0, 0, 1, 1, 1, 1},
                                              {PrimitiveType::kPlane, PrimitiveType::kCylinder});
  EXPECT_DOUBLE_EQ(report.segMeanIoU, 1.0);
  EXPECT_EQ(report.unlabelledFaces, 2u);
}

TEST_F(LabelMetrics, HungarianBeatsGreedyMatching) {
  // Three segments of area 4; clusters chosen so that greedy largest-IoU-first is suboptimal.
  std::vector<double> a(12, 1.0);
  GroundTruth three =
      truthFromLabels({0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2},
                      {PrimitiveType::kPlane, PrimitiveType::kPlane, PrimitiveType::kPlane}, a);
  // Cluster 0 = faces 0-3 and 4-5 (IoU 4/6 with seg 0, 2/8 with seg 1); cluster 1 = faces 6-11
  // (IoU 2/8 with seg 1, 4/6 with seg 2). One cluster per segment at most: seg 1 gets nothing.
  const std::vector<uint32_t> labels = {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1};
  const QualityReport report =
      evaluateLabels(a, three, labels, {PrimitiveType::kPlane, PrimitiveType::kPlane});
  EXPECT_NEAR(report.segMeanIoU, (4.0 / 6 + 0 + 4.0 / 6) / 3, 1e-12);
  EXPECT_EQ(report.matches[1].matchedCluster, kNoMatch);
}

TEST(EvaluateSegmentation, ReportsResidualsRelativeToTheDiagonal) {
  const Mesh mesh = planarStrip(2);  // 4 faces of area 0.5, diagonal sqrt(5)
  GroundTruth truth =
      truthFromLabels({0, 0, 1, 1}, {PrimitiveType::kPlane, PrimitiveType::kPlane}, mesh.faceAreas);
  Segmentation segmentation;
  segmentation.faceLabels = {0, 0, 1, 1};
  segmentation.clusters.resize(2);
  segmentation.clusters[0].area = 1.0;
  segmentation.clusters[0].rms = 0.1;
  segmentation.clusters[0].maxError = 0.2;
  segmentation.clusters[1].id = 1;
  segmentation.clusters[1].area = 3.0;  // weights need not be the face areas
  segmentation.clusters[1].rms = 0.5;
  segmentation.clusters[1].maxError = 0.4;
  segmentation.bdRate = 0.25;
  const QualityReport report = evaluateSegmentation(mesh, truth, segmentation);
  const double diagonal = std::sqrt(5.0);
  EXPECT_DOUBLE_EQ(report.segMeanIoU, 1.0);
  EXPECT_NEAR(report.relativeRms, (1.0 * 0.1 + 3.0 * 0.5) / 4.0 / diagonal, 1e-12);
  EXPECT_NEAR(report.relativeMaxError, 0.4 / diagonal, 1e-12);
  EXPECT_DOUBLE_EQ(report.bdRate, 0.25);
}

// ---- Merging of same-surface B-rep faces --------------------------------------------------------

namespace {
TruthSurface plane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  TruthSurface s;
  s.type = PrimitiveType::kPlane;
  s.hasLocation = s.hasAxis = true;
  s.location = point;
  s.axis = normal.normalized();
  return s;
}
TruthSurface cylinder(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double radius) {
  TruthSurface s = plane(point, axis);
  s.type = PrimitiveType::kCylinder;
  s.hasRadius = true;
  s.radius = radius;
  return s;
}
// Four squares (8 triangles) in a row; square i gets surface `surfaceOfSquare[i]`.
GroundTruth stripTruth(const Mesh& mesh, const std::vector<TruthSurface>& surfaces,
                       const std::vector<uint32_t>& surfaceOfSquare) {
  GroundTruth truth;
  truth.surfaces = surfaces;
  truth.faceSurface.resize(mesh.faceCount());
  for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
    const uint32_t s = surfaceOfSquare[f / 2];
    truth.faceSurface[f] = s;
    truth.surfaces[s].faces.push_back(f);
    truth.surfaces[s].area += mesh.faceAreas[f];
  }
  for (uint32_t s = 0; s < truth.surfaces.size(); ++s) truth.surfaces[s].sourceSurfaces = {s};
  return truth;
}
}  // namespace

TEST(MergeSameSurface, AdjacentPiecesOfOnePlaneBecomeOneSegment) {
  const Mesh mesh = planarStrip(4);
  const Eigen::Vector3d up(0, 0, 1);
  // Surfaces 0 and 1 describe the same plane (one with a flipped normal, another point on it).
  GroundTruth truth = stripTruth(
      mesh, {plane({0, 0, 0}, up), plane({3, 1, 0}, -up), plane({0, 0, 0.5}, up)}, {0, 1, 1, 2});
  const GroundTruth merged = mergeSameSurfaceSegments(mesh, truth);
  ASSERT_EQ(merged.surfaces.size(), 2u);
  EXPECT_EQ(merged.surfaces[0].faces, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(merged.surfaces[0].sourceSurfaces, (std::vector<uint32_t>{0, 1}));
  EXPECT_DOUBLE_EQ(merged.surfaces[0].area, 3.0);
  EXPECT_EQ(merged.surfaces[1].sourceSurfaces, (std::vector<uint32_t>{2}));
  EXPECT_EQ(merged.faceSurface, (std::vector<uint32_t>{0, 0, 0, 0, 0, 0, 1, 1}));
}

TEST(MergeSameSurface, NonAdjacentPiecesStaySeparate) {
  const Mesh mesh = planarStrip(4);
  const Eigen::Vector3d up(0, 0, 1);
  // Same plane on squares 0 and 2, a different one between them.
  GroundTruth truth = stripTruth(mesh, {plane({0, 0, 0}, up), plane({0, 0, 1}, up)}, {0, 1, 0, 1});
  // Surface 0 covers squares 0 and 2 (it is one B-rep face in two pieces): that is fine.
  const GroundTruth merged = mergeSameSurfaceSegments(mesh, truth);
  EXPECT_EQ(merged.surfaces.size(), 2u);

  GroundTruth split = stripTruth(
      mesh, {plane({0, 0, 0}, up), plane({0, 0, 1}, up), plane({0, 0, 0}, up)}, {0, 1, 2, 1});
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, split).surfaces.size(), 3u);
}

TEST(MergeSameSurface, ToleranceIsRelativeToTheDiagonal) {
  const Mesh mesh = planarStrip(4);  // diagonal sqrt(17)
  const double diagonal = mesh.bboxDiagonal();
  const Eigen::Vector3d up(0, 0, 1);
  GroundTruth near =
      stripTruth(mesh, {plane({0, 0, 0}, up), plane({0, 0, 0.5e-4 * diagonal}, up)}, {0, 0, 1, 1});
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, near).surfaces.size(), 1u);
  GroundTruth far =
      stripTruth(mesh, {plane({0, 0, 0}, up), plane({0, 0, 2e-4 * diagonal}, up)}, {0, 0, 1, 1});
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, far).surfaces.size(), 2u);
  GroundTruth tilted = stripTruth(
      mesh, {plane({0, 0, 0}, up), plane({0, 0, 0}, Eigen::Vector3d(0.01, 0, 1))}, {0, 0, 1, 1});
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, tilted).surfaces.size(), 2u);
}

TEST(MergeSameSurface, CylindersNeedTheSameAxisLineAndRadius) {
  const Mesh mesh = planarStrip(4);  // only the adjacency matters to the merge
  const Eigen::Vector3d z(0, 0, 1);
  GroundTruth seam =
      stripTruth(mesh, {cylinder({1, 1, 0}, z, 2.0), cylinder({1, 1, 5}, -z, 2.0)}, {0, 0, 1, 1});
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, seam).surfaces.size(), 1u);
  GroundTruth otherRadius =
      stripTruth(mesh, {cylinder({1, 1, 0}, z, 2.0), cylinder({1, 1, 0}, z, 2.1)}, {0, 0, 1, 1});
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, otherRadius).surfaces.size(), 2u);
  GroundTruth shiftedAxis =
      stripTruth(mesh, {cylinder({1, 1, 0}, z, 2.0), cylinder({1, 1.1, 0}, z, 2.0)}, {0, 0, 1, 1});
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, shiftedAxis).surfaces.size(), 2u);
}

TEST(MergeSameSurface, ConesSpheresAndOtherTypes) {
  const Mesh mesh = planarStrip(4);
  TruthSurface cone;
  cone.type = PrimitiveType::kCone;
  cone.hasApex = cone.hasAxis = cone.hasAngle = true;
  cone.apex = {0, 0, 4};
  cone.axis = {0, 0, -1};
  cone.angle = 0.785;
  TruthSurface flipped = cone;
  flipped.axis = -cone.axis;
  TruthSurface wider = cone;
  wider.angle = 0.9;
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, stripTruth(mesh, {cone, flipped}, {0, 0, 1, 1}))
                .surfaces.size(),
            1u);
  EXPECT_EQ(
      mergeSameSurfaceSegments(mesh, stripTruth(mesh, {cone, wider}, {0, 0, 1, 1})).surfaces.size(),
      2u);

  TruthSurface sphere;
  sphere.type = PrimitiveType::kSphere;
  sphere.hasLocation = sphere.hasRadius = true;
  sphere.location = {1, 2, 3};
  sphere.radius = 2;
  TruthSurface bigger = sphere;
  bigger.radius = 2.5;
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, stripTruth(mesh, {sphere, sphere}, {0, 0, 1, 1}))
                .surfaces.size(),
            1u);
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, stripTruth(mesh, {sphere, bigger}, {0, 0, 1, 1}))
                .surfaces.size(),
            2u);

  // "Other" surfaces (BSpline, Torus...) are never merged, even with identical data; nor are
  // two different types with the same parameters, nor a surface missing its parameters.
  TruthSurface other;
  other.typeName = "BSpline";
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, stripTruth(mesh, {other, other}, {0, 0, 1, 1}))
                .surfaces.size(),
            2u);
  TruthSurface asCylinder = sphere;
  asCylinder.type = PrimitiveType::kCylinder;
  asCylinder.hasAxis = true;
  EXPECT_EQ(mergeSameSurfaceSegments(mesh, stripTruth(mesh, {sphere, asCylinder}, {0, 0, 1, 1}))
                .surfaces.size(),
            2u);
  TruthSurface bare;
  bare.type = PrimitiveType::kPlane;
  EXPECT_EQ(
      mergeSameSurfaceSegments(mesh, stripTruth(mesh, {bare, bare}, {0, 0, 1, 1})).surfaces.size(),
      2u);
}

TEST(MergeSameSurface, ChainsMergeTransitivelyAndEmptySurfacesAreDropped) {
  const Mesh mesh = planarStrip(4);
  const Eigen::Vector3d up(0, 0, 1);
  TruthSurface empty = plane({0, 0, 0}, up);
  GroundTruth truth = stripTruth(mesh,
                                 {plane({0, 0, 0}, up), empty, plane({1, 0, 0}, up),
                                  plane({2, 0, 0}, up), plane({3, 0, 0}, up)},
                                 {0, 2, 3, 4});
  const GroundTruth merged = mergeSameSurfaceSegments(mesh, truth);
  ASSERT_EQ(merged.surfaces.size(), 1u);
  EXPECT_EQ(merged.surfaces[0].sourceSurfaces, (std::vector<uint32_t>{0, 2, 3, 4}));
  EXPECT_EQ(merged.surfaces[0].faces.size(), 8u);
}

// ---- YAML reader --------------------------------------------------------------------------------

TEST(TruthYaml, ReadsFlowListsAsInTheDerivedFiles) {
  const std::string text =
      "# comment line\n"
      "surfaces:\n"
      "- type: Plane\n"
      "  occ_type: Plane   # trailing comment\n"
      "  location: [1.0, 2.0, 3.0]\n"
      "  z_axis: [0.0, 0.0, 2.0]\n"
      "  face_indices: [0, 2]\n"
      "- type: Cylinder\n"
      "  location: [0, 0, 0]\n"
      "  z_axis: [1, 0, 0]\n"
      "  radius: 2.5\n"
      "  face_indices: [1, 3,\n"
      "    4]\n";
  Expected<GroundTruth> truth = parseGroundTruth(text, "t.yml", 6);
  ASSERT_TRUE(truth.ok()) << truth.error().message;
  const GroundTruth& t = truth.value();
  ASSERT_EQ(t.surfaces.size(), 2u);
  EXPECT_EQ(t.surfaces[0].type, PrimitiveType::kPlane);
  EXPECT_EQ(t.surfaces[0].typeName, "Plane");
  EXPECT_TRUE(t.surfaces[0].axis.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(t.surfaces[0].location.isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_EQ(t.surfaces[0].sourceLine, 3u);
  EXPECT_EQ(t.surfaces[1].faces, (std::vector<uint32_t>{1, 3, 4}));
  EXPECT_DOUBLE_EQ(t.surfaces[1].radius, 2.5);
  EXPECT_EQ(t.faceSurface, (std::vector<uint32_t>{0, 1, 0, 1, 1, kNoTruthLabel}));
  EXPECT_EQ(t.unlabelledFaces, 1u);
}

TEST(TruthYaml, ReadsBlockListsAndAbcKeyOrder) {
  // ABC files put keys alphabetically (face_indices before type) and may nest block lists.
  const std::string text =
      "curves:\n"
      "- type: Line\n"
      "  vert_indices: [0, 1]\n"
      "surfaces:\n"
      "- angle: 0.5\n"
      "  apex: [0.0, 0.0, 4.0]\n"
      "  face_indices:\n"
      "  - 2\n"
      "  - 0\n"
      "  type: Cone\n"
      "  vert_parameters:\n"
      "  - [0.1, 0.2]\n"
      "  - [0.3, 0.4]\n"
      "  z_axis: [0.0, 0.0, -1.0]\n"
      "- face_indices:\n"
      "    - 1\n"
      "  type: 'BSpline'\n";
  Expected<GroundTruth> truth = parseGroundTruth(text, "abc.yml", 3, {1.0, 2.0, 4.0});
  ASSERT_TRUE(truth.ok()) << truth.error().message;
  const GroundTruth& t = truth.value();
  ASSERT_EQ(t.surfaces.size(), 2u);
  EXPECT_EQ(t.surfaces[0].type, PrimitiveType::kCone);
  EXPECT_EQ(t.surfaces[0].faces, (std::vector<uint32_t>{0, 2}));
  EXPECT_DOUBLE_EQ(t.surfaces[0].area, 5.0);
  EXPECT_TRUE(t.surfaces[0].hasApex && t.surfaces[0].hasAngle && t.surfaces[0].hasAxis);
  EXPECT_FALSE(t.surfaces[0].hasRadius);
  EXPECT_FALSE(t.surfaces[1].type.has_value());
  EXPECT_EQ(t.surfaces[1].typeName, "BSpline");
  EXPECT_EQ(t.surfaces[1].faces, (std::vector<uint32_t>{1}));
  EXPECT_EQ(t.unlabelledFaces, 0u);
}

TEST(TruthYaml, ConvertsFileUnitsToMeshUnits) {
  const std::string text =
      "mesh_to_step_scale: 25.4  # mesh x 25.4 = file units\n"
      "surfaces:\n"
      "  - type: Sphere\n"
      "    location: [25.4, 0, 50.8]\n"
      "    radius: 12.7\n"
      "    face_indices: [0]\n";
  Expected<GroundTruth> truth = parseGroundTruth(text, "s.yml", 1);
  ASSERT_TRUE(truth.ok()) << truth.error().message;
  EXPECT_DOUBLE_EQ(truth.value().meshToFileScale, 25.4);
  EXPECT_TRUE(truth.value().surfaces[0].location.isApprox(Eigen::Vector3d(1, 0, 2)));
  EXPECT_DOUBLE_EQ(truth.value().surfaces[0].radius, 0.5);
}

struct MalformedCase {
  const char* what;
  std::string text;
  const char* messagePart;
};

class TruthYamlMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(TruthYamlMalformed, FailsWithFileAndLine) {
  const MalformedCase& c = GetParam();
  Expected<GroundTruth> truth = parseGroundTruth(c.text, "bad.yml", 4);
  ASSERT_FALSE(truth.ok()) << c.what;
  EXPECT_EQ(truth.error().code, ErrorCode::kInvalidTruth) << c.what;
  EXPECT_NE(truth.error().message.find("bad.yml:"), std::string::npos) << truth.error().message;
  EXPECT_NE(truth.error().message.find(c.messagePart), std::string::npos)
      << c.what << ": " << truth.error().message;
  EXPECT_EQ(truth.error().message.find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, TruthYamlMalformed,
    ::testing::Values(
        MalformedCase{"no surfaces", "curves: []\n", "no 'surfaces:'"},
        MalformedCase{"not a mapping", "- 1\n- 2\n", "top level"},
        MalformedCase{"surfaces scalar", "surfaces: 3\n", "non-empty list"},
        MalformedCase{"index out of range", "surfaces:\n- type: Plane\n  face_indices: [0, 4]\n",
                      ":3: face index 4 is out of range (the mesh has 4 faces)"},
        MalformedCase{"negative index", "surfaces:\n- type: Plane\n  face_indices: [-1]\n",
                      "not a non-negative integer"},
        MalformedCase{"fractional index", "surfaces:\n- type: Plane\n  face_indices: [1.5]\n",
                      "not a non-negative integer"},
        MalformedCase{"block index garbage",
                      "surfaces:\n- type: Plane\n  face_indices:\n  - 1\n  - x2\n",
                      ":5: face_indices: 'x2'"},
        MalformedCase{"face claimed twice",
                      "surfaces:\n- type: Plane\n  face_indices: [0, 1]\n"
                      "- type: Plane\n  face_indices: [1]\n",
                      ":5: face 1 is claimed by surface 0 (line 3)"},
        MalformedCase{"missing type", "surfaces:\n- face_indices: [0]\n", "missing 'type'"},
        MalformedCase{"missing faces", "surfaces:\n- type: Plane\n", "missing 'face_indices'"},
        MalformedCase{"unterminated flow", "surfaces:\n- type: Plane\n  face_indices: [0, 1\n",
                      ":3: unterminated flow sequence"},
        MalformedCase{"bad indentation",
                      "surfaces:\n- type: Plane\n     junk: 1\n  face_indices: [0]\n",
                      ":3: unexpected indentation"},
        MalformedCase{"not key value", "surfaces:\n- type: Plane\n  just words\n",
                      ":3: expected 'key: value'"},
        MalformedCase{"tab indentation", "surfaces:\n\t- type: Plane\n", ":2: tab character"},
        MalformedCase{"bad vector",
                      "surfaces:\n- type: Plane\n  location: [1, 2]\n"
                      "  face_indices: [0]\n",
                      ":3: location: expected a list of 3 numbers"},
        MalformedCase{"bad number",
                      "surfaces:\n- type: Cylinder\n  radius: abc\n"
                      "  face_indices: [0]\n",
                      ":3: radius: 'abc' is not a finite number"},
        MalformedCase{"duplicate key", "surfaces:\n- type: Plane\n  type: Cone\n", "duplicate key"},
        MalformedCase{"flow mapping", "surfaces:\n- {type: Plane}\n", "flow mappings"},
        MalformedCase{"garbage after list", "surfaces:\n- type: Plane\n  face_indices: [0] x\n",
                      "unexpected text"},
        MalformedCase{"empty", "# only a comment\n", "no YAML content"},
        MalformedCase{"a mesh file", "# obj\nv 0 0 0\nv 1 0 0\nf 1 2 3\n",
                      ":2: expected 'key: value' (not a YAML label file?)"},
        MalformedCase{"deep flow nesting",
                      "surfaces: " + std::string(100000, '[') + std::string(100000, ']') + "\n",
                      ":1: nesting deeper than"},
        MalformedCase{"deep block nesting",
                      "surfaces:\n" +
                          [] {
                            std::string items;
                            for (int i = 0; i < 5000; ++i) items += "- ";
                            return items + "1\n";
                          }(),
                      ":2: nesting deeper than"},
        MalformedCase{"binary", std::string("surfaces:\n  \0\x01: 2\n", 18), "bad.yml"}));

// Mutated and truncated versions of a valid file: every one parses or fails with a message that
// names the file; none crashes or hangs.
TEST(TruthYaml, SurvivesMutatedInput) {
  const std::string valid =
      "mesh_to_step_scale: 2.0 # c\n"
      "surfaces:\n"
      "- type: Plane\n"
      "  location: [1.0, 2.0, 3.0]\n"
      "  z_axis: [0.0, 0.0, 1.0]\n"
      "  face_indices: [0, 1,\n"
      "    2]\n"
      "- type: 'Cylinder'\n"
      "  radius: 2.5\n"
      "  face_indices:\n"
      "  - 3\n"
      "  - 4\n";
  ASSERT_TRUE(parseGroundTruth(valid, "m.yml", 6).ok());
  std::mt19937 random(7);
  const std::string alphabet = "-:[],#'\" \n\t0123456789abz.\r{}&|";
  size_t failures = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = valid;
    const int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const size_t at = random() % text.size();
      switch (random() % 4) {
        case 0:
          text[at] = alphabet[random() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1 + random() % 8);
          break;
        case 2:
          text.insert(at, 1, alphabet[random() % alphabet.size()]);
          break;
        default:
          text.resize(at);
          break;
      }
    }
    Expected<GroundTruth> truth = parseGroundTruth(text, "m.yml", 6);
    if (truth.ok()) {
      for (uint32_t s : truth.value().faceSurface)
        EXPECT_TRUE(s == kNoTruthLabel || s < truth.value().surfaces.size());
    } else {
      ++failures;
      EXPECT_EQ(truth.error().message.rfind("m.yml:", 0), 0u) << truth.error().message;
    }
  }
  EXPECT_GT(failures, 0u);  // the mutations do reach the error paths
}

TEST(TruthYaml, ReadGroundTruthFileNamesAMissingFile) {
  Mesh mesh = planarStrip(1);
  Expected<GroundTruth> truth = readGroundTruthFile("/nonexistent/dir/labels.yml", mesh);
  ASSERT_FALSE(truth.ok());
  EXPECT_EQ(truth.error().code, ErrorCode::kFileNotFound);
  EXPECT_NE(truth.error().message.find("/nonexistent/dir/labels.yml"), std::string::npos);

  Expected<GroundTruth> directory = readGroundTruthFile("/tmp", mesh);
  ASSERT_FALSE(directory.ok());
  EXPECT_NE(directory.error().message.find("/tmp"), std::string::npos);
}

TEST(TruthYaml, ReadGroundTruthFileUsesTheMeshAreas) {
  Mesh mesh = planarStrip(1);  // two faces of area 0.5
  const std::string path = ::testing::TempDir() + "primseg_truth_test.yml";
  {
    std::ofstream out(path);
    out << "surfaces:\n- type: Plane\n  face_indices: [0, 1]\n";
  }
  Expected<GroundTruth> truth = readGroundTruthFile(path, mesh);
  std::remove(path.c_str());
  ASSERT_TRUE(truth.ok()) << truth.error().message;
  EXPECT_DOUBLE_EQ(truth.value().surfaces[0].area, 1.0);
}

// Every labelled mesh of the shared data: the reader must take the real files, and their labels
// partition the faces (SOURCES.md says so; a reader bug would break it).
TEST(TruthYaml, ReadsEveryRealLabelFile) {
  const std::string dataDir = PRIMSEG_SHARED_DATA_DIR;
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"abc/00000006_d4fe04f0f5f84b52bd4f10e4_trimesh_001.obj",
       "abc/00000006_d4fe04f0f5f84b52bd4f10e4_features_001.yml"},
      {"fusion360_brepnet/123091_2ebff124_3.freecad_tess.obj",
       "fusion360_brepnet/123091_2ebff124_3.freecad_tess.labels.yml"},
      {"trimesh/featuretype.STL", "trimesh/featuretype.STL.labels.yml"}};
  size_t checked = 0;
  for (const auto& pair : pairs) {
    std::ifstream probe(dataDir + "/" + pair.second);
    if (!probe) continue;
    Expected<TriangleSoup> soup = readMeshFile(dataDir + "/" + pair.first);
    ASSERT_TRUE(soup.ok()) << soup.error().message;
    std::ifstream in(dataDir + "/" + pair.second, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Expected<GroundTruth> truth =
        parseGroundTruth(text, pair.second, soup.value().triangles.size());
    ASSERT_TRUE(truth.ok()) << truth.error().message;
    EXPECT_EQ(truth.value().unlabelledFaces, 0u) << pair.second;
    EXPECT_GT(truth.value().surfaces.size(), 1u);
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "shared data not found at " << dataDir;
}

// ---- primseg eval (the CLI command over these functions) ----------------------------------------

namespace {

struct EvalRun {
  int exitCode = -1;  // -1: killed by a signal
  std::string out;
  std::string err;
};

std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

EvalRun runEval(const std::vector<std::string>& arguments) {
  const std::string base = ::testing::TempDir() + "primseg_eval_" + std::to_string(getpid());
  std::string command = quoted(PRIMSEG_CLI_PATH) + " eval";
  for (const std::string& argument : arguments) command += " " + quoted(argument);
  command += " >" + quoted(base + ".out") + " 2>" + quoted(base + ".err") + " </dev/null";
  const int status = std::system(command.c_str());
  EvalRun run;
  if (status != -1 && WIFEXITED(status)) run.exitCode = WEXITSTATUS(status);
  run.out = slurp(base + ".out");
  run.err = slurp(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return run;
}

size_t lineCount(const std::string& text) {
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

class EvalCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = ::testing::TempDir() + "primseg_evalcmd_" + std::to_string(getpid()) + "_";
    // A unit cube, two triangles per side, sides in the order -x +x -y +y -z +z.
    meshPath_ = directory_ + "cube.obj";
    std::ofstream obj(meshPath_);
    obj << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
           "f 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\nf 1 2 6\nf 1 6 5\nf 4 8 7\nf 4 7 3\n"
           "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\n";
    written_.push_back(meshPath_);
    std::string truth = "surfaces:\n";
    for (int side = 0; side < 6; ++side)
      truth += "- type: Plane\n  face_indices: [" + std::to_string(2 * side) + ", " +
               std::to_string(2 * side + 1) + "]\n";
    truthPath_ = writeTruth("cube.yml", truth);
  }
  void TearDown() override {
    for (const std::string& path : written_) std::remove(path.c_str());
  }
  std::string writeTruth(const std::string& name, const std::string& text) {
    const std::string path = directory_ + name;
    std::ofstream(path) << text;
    written_.push_back(path);
    return path;
  }

  std::string directory_, meshPath_, truthPath_;
  std::vector<std::string> written_;
};

}  // namespace

TEST_F(EvalCommand, OracleOnACubePrintsAJsonLineAndATable) {
  const std::string jsonPath = directory_ + "report.json";
  written_.push_back(jsonPath);
  const EvalRun run = runEval({meshPath_, "--truth", truthPath_, "--oracle", "--json", jsonPath});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  const std::string firstLine = run.out.substr(0, run.out.find('\n'));
  ASSERT_FALSE(firstLine.empty());
  EXPECT_EQ(firstLine.front(), '{');
  EXPECT_EQ(firstLine.back(), '}');
  for (const char* key : {"\"truth_segments\":6", "\"requested_clusters\":6", "\"clusters\":6",
                          "\"mode\":\"oracle\"", "\"seg_miou\":1,", "\"type_acc_segments\":1,",
                          "\"type_acc_area\":1,", "\"bd_rate\":", "\"seconds\":"})
    EXPECT_NE(firstLine.find(key), std::string::npos) << key << " in " << firstLine;
  EXPECT_NE(run.out.find("seg mIoU"), std::string::npos);  // the table follows
  const std::string report = slurp(jsonPath);
  EXPECT_NE(report.find("\"matches\":[{\"segment\":0"), std::string::npos) << report;
}

TEST_F(EvalCommand, UsageErrorsExitTwoWithOneLine) {
  for (const std::vector<std::string>& arguments : std::vector<std::vector<std::string>>{
           {},
           {meshPath_},
           {meshPath_, "--truth"},
           {meshPath_, "--truth", truthPath_, "--oracle", "--clusters", "3"},
           {meshPath_, "--truth", truthPath_, "--clusters", "0"},
           {meshPath_, "--truth", truthPath_, "--types", "torus"},
           {meshPath_, "--truth", truthPath_, "--bogus"},
           {meshPath_, meshPath_, "--truth", truthPath_}}) {
    const EvalRun run = runEval(arguments);
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_EQ(lineCount(run.err), 1u) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
}

TEST_F(EvalCommand, BadInputExitsOneNamingTheFile) {
  const std::string outOfRange =
      writeTruth("range.yml", "surfaces:\n- type: Plane\n  face_indices: [0, 12]\n");
  const std::string missing = directory_ + "missing.yml";
  for (const auto& [arguments, mentioned] :
       std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{meshPath_, "--truth", outOfRange}, outOfRange + ":3: face index 12 is out of range"},
           {{meshPath_, "--truth", missing}, missing},
           {{meshPath_, "--truth", meshPath_}, meshPath_ + ":1:"},
           {{directory_ + "nope.obj", "--truth", truthPath_}, directory_ + "nope.obj"}}) {
    const EvalRun run = runEval(arguments);
    EXPECT_EQ(run.exitCode, 1) << run.err;
    EXPECT_EQ(lineCount(run.err), 1u) << run.err;
    EXPECT_NE(run.err.find(mentioned), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
}

}  // namespace primseg
