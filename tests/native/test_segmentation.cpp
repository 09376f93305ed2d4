// The clustering end to end: hand-built meshes with an obvious answer, the merge tree
// (cutting at K gives exactly K connected clusters), determinism and the face-order contract.
#include <algorithm>
#include <map>
#include <numeric>

#include <gtest/gtest.h>

#include "primseg/segment.h"
#include "synthetic_meshes.h"

namespace primseg {
namespace {

std::map<PrimitiveType, int> typeCounts(const Segmentation& segmentation) {
  std::map<PrimitiveType, int> counts;
  for (const Cluster& c : segmentation.clusters) ++counts[c.primitive.type];
  return counts;
}

SegmentationRun segmentOrFail(const Mesh& mesh, const SegmentOptions& options = {}) {
  Expected<SegmentationRun> run = segmentMesh(mesh, options);
  if (!run) ADD_FAILURE() << run.error().message;
  return std::move(run).value();
}

// Every cluster is one connected region of faces sharing edges.
bool clustersAreConnected(const Mesh& mesh, const Segmentation& segmentation) {
  const size_t faceCount = mesh.faceCount();
  std::vector<uint32_t> parent(faceCount);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto root = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (size_t e = 0; e < mesh.edgeVertices.size(); ++e)
    for (uint32_t i = mesh.edgeFaceOffsets[e]; i + 1 < mesh.edgeFaceOffsets[e + 1]; ++i) {
      const uint32_t f = mesh.edgeFaceList[i], g = mesh.edgeFaceList[i + 1];
      if (segmentation.faceLabels[f] == segmentation.faceLabels[g]) parent[root(f)] = root(g);
    }
  std::vector<int> rootsPerCluster(segmentation.clusters.size(), 0);
  for (uint32_t f = 0; f < faceCount; ++f)
    if (root(f) == f) ++rootsPerCluster[segmentation.faceLabels[f]];
  return std::all_of(rootsPerCluster.begin(), rootsPerCluster.end(), [](int n) { return n == 1; });
}

TEST(Segmentation, CubeIsSixPlanes) {
  const Mesh mesh = synthetic::toMesh(synthetic::cube(2.0, 4));
  const SegmentationRun run = segmentOrFail(mesh);
  ASSERT_EQ(run.segmentation.clusters.size(), 6u);
  EXPECT_EQ(typeCounts(run.segmentation)[PrimitiveType::kPlane], 6);
  for (const Cluster& c : run.segmentation.clusters) {
    EXPECT_EQ(c.faceCount, 32u);
    EXPECT_LT(c.maxError, 1e-9);
  }
}

TEST(Segmentation, CappedCylinderIsOneCylinderAndTwoPlanes) {
  const Mesh mesh = synthetic::toMesh(synthetic::cappedCylinder(1.0, 3.0, 48, 6));
  const SegmentationRun run = segmentOrFail(mesh);
  ASSERT_EQ(run.segmentation.clusters.size(), 3u);
  auto counts = typeCounts(run.segmentation);
  EXPECT_EQ(counts[PrimitiveType::kCylinder], 1);
  EXPECT_EQ(counts[PrimitiveType::kPlane], 2);
  for (const Cluster& c : run.segmentation.clusters)
    if (c.primitive.type == PrimitiveType::kCylinder) {
      EXPECT_NEAR(c.primitive.radius, 1.0, 1e-6);
      EXPECT_NEAR(std::abs(c.primitive.axis.z()), 1.0, 1e-6);
      EXPECT_EQ(c.faceCount, 48u * 6u * 2u);
      EXPECT_LT(c.rms, 1e-6);
    }
}

TEST(Segmentation, ConeWithBaseIsOneConeAndOnePlane) {
  const Mesh mesh = synthetic::toMesh(synthetic::coneWithBase(2.0, 3.0, 48, 8));
  const SegmentationRun run = segmentOrFail(mesh);
  ASSERT_EQ(run.segmentation.clusters.size(), 2u);
  auto counts = typeCounts(run.segmentation);
  EXPECT_EQ(counts[PrimitiveType::kCone], 1);
  EXPECT_EQ(counts[PrimitiveType::kPlane], 1);
  for (const Cluster& c : run.segmentation.clusters)
    if (c.primitive.type == PrimitiveType::kCone) {
      EXPECT_NEAR(c.primitive.halfAngle, std::atan2(2.0, 3.0), 1e-4);
      EXPECT_LT((c.primitive.point - Eigen::Vector3d(0, 0, 3)).norm(), 1e-4);
      EXPECT_LT(c.primitive.axis.z(), -0.999);  // from the apex into the cone
    }
}

TEST(Segmentation, SphereIsOneSphere) {
  const Mesh mesh = synthetic::toMesh(synthetic::uvSphere(2.0, 40, 20));
  const SegmentationRun run = segmentOrFail(mesh);
  ASSERT_EQ(run.segmentation.clusters.size(), 1u);
  const Cluster& c = run.segmentation.clusters[0];
  EXPECT_EQ(c.primitive.type, PrimitiveType::kSphere);
  EXPECT_NEAR(c.primitive.radius, 2.0, 1e-6);
  EXPECT_LT(c.primitive.point.norm(), 1e-6);
}

TEST(Segmentation, NoisyCappedCylinderStillHasThreeSurfaces) {
  TriangleSoup soup = synthetic::cappedCylinder(1.0, 3.0, 48, 12);
  synthetic::addNoise(soup, 0.003);
  const Mesh mesh = synthetic::toMesh(soup);
  SegmentOptions options;
  options.stop = StopRule::kClusterCount;
  options.clusterCount = 3;
  const SegmentationRun run = segmentOrFail(mesh, options);
  auto counts = typeCounts(run.segmentation);
  EXPECT_EQ(counts[PrimitiveType::kCylinder], 1);
  EXPECT_EQ(counts[PrimitiveType::kPlane], 2);
  for (const Cluster& c : run.segmentation.clusters)
    if (c.primitive.type == PrimitiveType::kCylinder) {
      EXPECT_NEAR(c.primitive.radius, 1.0, 0.01);
    }
}

TEST(Segmentation, PlanesOnlyOptionIsRespected) {
  const Mesh mesh = synthetic::toMesh(synthetic::cappedCylinder(1.0, 3.0, 24, 2));
  SegmentOptions options;
  options.allowedTypes = typeBit(PrimitiveType::kPlane);
  options.stop = StopRule::kClusterCount;
  options.clusterCount = 10;
  const SegmentationRun run = segmentOrFail(mesh, options);
  EXPECT_EQ(run.segmentation.clusters.size(), 10u);
  EXPECT_EQ(typeCounts(run.segmentation)[PrimitiveType::kPlane], 10);
}

TEST(MergeTree, CuttingAtKGivesKConnectedClusters) {
  const Mesh mesh = synthetic::toMesh(synthetic::cappedCylinder(1.0, 3.0, 32, 4));
  SegmentOptions options;
  const SegmentationRun run = segmentOrFail(mesh, options);
  EXPECT_EQ(run.tree.steps.size(), mesh.faceCount() - 1);  // one component merges fully
  for (uint32_t k : {1u, 2u, 3u, 7u, 20u, 100u, static_cast<uint32_t>(mesh.faceCount())}) {
    const Segmentation cut = cutMergeTree(mesh, run.tree, k, options);
    ASSERT_EQ(cut.clusters.size(), k) << "K = " << k;
    EXPECT_TRUE(clustersAreConnected(mesh, cut)) << "K = " << k;
    uint32_t faces = 0;
    for (const Cluster& c : cut.clusters) faces += c.faceCount;
    EXPECT_EQ(faces, mesh.faceCount());
  }
}

TEST(MergeTree, CountsAreClampedToWhatTheMeshAllows) {
  // Two separate cubes can never become one cluster.
  TriangleSoup soup = synthetic::cube(1.0, 1);
  TriangleSoup second = synthetic::cube(1.0, 1);
  const uint32_t offset = static_cast<uint32_t>(soup.positions.size());
  for (auto p : second.positions) soup.positions.push_back(p + Eigen::Vector3d(5, 0, 0));
  for (auto t : second.triangles)
    soup.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const Mesh mesh = synthetic::toMesh(soup);
  SegmentOptions options;
  options.stop = StopRule::kClusterCount;
  options.clusterCount = 1;
  const SegmentationRun run = segmentOrFail(mesh, options);
  EXPECT_EQ(run.tree.minClusterCount(), 2u);
  EXPECT_EQ(run.segmentation.clusters.size(), 2u);
}

TEST(Segmentation, SameInputGivesSameLabels) {
  TriangleSoup soup = synthetic::cappedCylinder(1.0, 2.0, 40, 5);
  synthetic::addNoise(soup, 0.002, 7);
  const Mesh mesh = synthetic::toMesh(soup);
  const SegmentationRun first = segmentOrFail(mesh);
  const SegmentationRun second = segmentOrFail(mesh);
  EXPECT_EQ(first.segmentation.faceLabels, second.segmentation.faceLabels);
}

TEST(Segmentation, LabelsFollowInputFaceOrder) {
  // Reversing the triangle order must reverse the labels' face order (the partition is a
  // property of the faces, not of their position in the file).
  TriangleSoup soup = synthetic::cappedCylinder(1.0, 2.0, 24, 3);
  const Mesh forward = synthetic::toMesh(soup);
  std::reverse(soup.triangles.begin(), soup.triangles.end());
  const Mesh backward = synthetic::toMesh(soup);
  const auto a = segmentOrFail(forward).segmentation, b = segmentOrFail(backward).segmentation;
  ASSERT_EQ(a.faceLabels.size(), b.faceLabels.size());
  const size_t n = a.faceLabels.size();
  // Same partition: faces f and g together in one iff together in the other.
  std::map<uint32_t, uint32_t> mapping;
  for (size_t f = 0; f < n; ++f) {
    auto [it, inserted] = mapping.try_emplace(a.faceLabels[f], b.faceLabels[n - 1 - f]);
    EXPECT_EQ(it->second, b.faceLabels[n - 1 - f]) << "face " << f;
  }
  EXPECT_EQ(mapping.size(), a.clusters.size());
}

TEST(Segmentation, ErrorBoundKeepsEveryClusterWithinIt) {
  const Mesh mesh = synthetic::toMesh(synthetic::cappedCylinder(1.0, 3.0, 32, 4));
  SegmentOptions options;
  options.stop = StopRule::kErrorBound;
  options.maxError = 1e-3;
  const SegmentationRun run = segmentOrFail(mesh, options);
  EXPECT_EQ(run.segmentation.clusters.size(), 3u);
  for (const Cluster& c : run.segmentation.clusters) EXPECT_LE(c.rms, 1e-3 * mesh.bboxDiagonal());
}

TEST(Segmentation, InvalidOptionsAreErrors) {
  const Mesh mesh = synthetic::toMesh(synthetic::cube(1.0, 1));
  SegmentOptions options;
  options.stop = StopRule::kClusterCount;
  options.clusterCount = 0;
  EXPECT_EQ(segmentMesh(mesh, options).error().code, ErrorCode::kInvalidOption);
  options = {};
  options.allowedTypes = 0;
  EXPECT_EQ(segmentMesh(mesh, options).error().code, ErrorCode::kInvalidOption);
  options = {};
  options.stop = StopRule::kErrorBound;
  options.maxError = -1.0;
  EXPECT_EQ(segmentMesh(mesh, options).error().code, ErrorCode::kInvalidOption);
}

TEST(Segmentation, ProgressIsReportedAndCancelStops) {
  const Mesh mesh = synthetic::toMesh(synthetic::cappedCylinder(1.0, 3.0, 48, 10));
  int calls = 0;
  double last = -1.0;
  bool monotone = true;
  auto run = segmentMesh(mesh, {}, [&](double fraction) {
    monotone = monotone && fraction >= last;
    last = fraction;
    ++calls;
    return true;
  });
  ASSERT_TRUE(run.ok());
  EXPECT_GT(calls, 10);
  EXPECT_TRUE(monotone);
  EXPECT_DOUBLE_EQ(last, 1.0);
  int cancelCalls = 0;
  auto cancelled = segmentMesh(mesh, {}, [&](double) { return ++cancelCalls < 5; });
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.error().code, ErrorCode::kCancelled);
}

}  // namespace
}  // namespace primseg

namespace primseg {
namespace {

TEST(AutomaticCount, NoisyScanOfAPartFindsItsSurfaces) {
  // Noise well above float round-off: the automatic stop must tolerate it rather than leave
  // hundreds of noise-sized clusters.
  TriangleSoup soup = synthetic::cappedCylinder(1.0, 3.0, 128, 64);
  synthetic::addNoise(soup, 0.01, 3);
  const Mesh mesh = synthetic::toMesh(soup);
  const Expected<SegmentationRun> run = segmentMesh(mesh, {});
  ASSERT_TRUE(run.ok());
  EXPECT_GE(run.value().segmentation.clusters.size(), 3u);
  EXPECT_LE(run.value().segmentation.clusters.size(), 6u);
}

}  // namespace
}  // namespace primseg
