// Regression floor on segmentation quality (issue #3): one small labelled CAD mesh from the
// shared data, segmented at the oracle cluster count and scored like `primseg eval --oracle`.
// The floors sit a little below what the segmentation measured when they were set (see
// bench/RESULTS.md); raise them when quality improves, never lower them to make a change pass.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "primseg/evaluation.h"
#include "primseg/mesh.h"
#include "primseg/segment.h"

namespace primseg {
namespace {

// Measured on fusion360_brepnet/123091_2ebff124_3 at the oracle count (segmentation of commit
// dbd6d0c), minus a margin of 0.05.
constexpr double kOracleMeanIoUFloor = 0.95;           // measured 1.000
constexpr double kOracleTypeAccuracyAreaFloor = 0.95;  // measured 1.000 (0.812 before the
                                                       // drafted cones were recognised)

bool fileExists(const std::string& path) {
  return static_cast<bool>(std::ifstream(path));
}

std::string worstSegments(const QualityReport& report, const GroundTruth& truth) {
  std::ostringstream out;
  for (const SegmentMatch& match : report.matches) {
    const bool typeWrong = match.truthType && match.clusterType != match.truthType;
    if (match.iou >= 0.9 && !typeWrong) continue;
    out << "  segment " << match.truthSegment << " (" << truth.surfaces[match.truthSegment].typeName
        << ", " << match.truthFaces << " faces): IoU " << match.iou << ", cluster "
        << (match.matchedCluster == kNoMatch ? -1 : static_cast<int>(match.matchedCluster))
        << (match.clusterType ? std::string(" ") + primitiveTypeName(*match.clusterType) : "")
        << "\n";
  }
  return out.str();
}

TEST(QualityFloor, SmallFusionPartAtTheOracleCount) {
  const std::string dataDir = PRIMSEG_SHARED_DATA_DIR;
  const std::string meshPath = dataDir + "/fusion360_brepnet/123091_2ebff124_3.freecad_tess.obj";
  const std::string truthPath =
      dataDir + "/fusion360_brepnet/123091_2ebff124_3.freecad_tess.labels.yml";
  if (!fileExists(meshPath) || !fileExists(truthPath))
    GTEST_SKIP() << "labelled mesh not found: " << meshPath;

  Expected<TriangleSoup> soup = readMeshFile(meshPath);
  ASSERT_TRUE(soup.ok()) << soup.error().message;
  Expected<Mesh> mesh = buildMesh(soup.value(), WeldOptions{}, meshPath);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  Expected<GroundTruth> rawTruth = readGroundTruthFile(truthPath, mesh.value());
  ASSERT_TRUE(rawTruth.ok()) << rawTruth.error().message;
  const GroundTruth truth = mergeSameSurfaceSegments(mesh.value(), rawTruth.value());
  ASSERT_GT(truth.surfaces.size(), 1u);

  SegmentOptions options;
  options.stop = StopRule::kClusterCount;
  options.clusterCount = static_cast<uint32_t>(truth.surfaces.size());
  Expected<SegmentationRun> run = segmentMesh(mesh.value(), options);
  ASSERT_TRUE(run.ok()) << run.error().message;
  const Segmentation& segmentation = run.value().segmentation;
  ASSERT_EQ(segmentation.faceLabels.size(), mesh.value().faceCount());

  const QualityReport report = evaluateSegmentation(mesh.value(), truth, segmentation);
  std::printf(
      "[ quality  ] %u segments, %u clusters: seg mIoU %.4f, type accuracy %.4f (segments) "
      "%.4f (area)\n",
      report.truthSegmentCount, report.predictedClusterCount, report.segMeanIoU,
      report.typeAccuracySegments, report.typeAccuracyArea);
  EXPECT_GE(report.segMeanIoU, kOracleMeanIoUFloor) << worstSegments(report, truth);
  EXPECT_GE(report.typeAccuracyArea, kOracleTypeAccuracyAreaFloor) << worstSegments(report, truth);
}

}  // namespace
}  // namespace primseg
