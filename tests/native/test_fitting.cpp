// Primitive fitters: recovery of known parameters from synthetic surfaces, with and without
// noise, and rejection of the paper's undesired cases.
#include <cmath>

#include <gtest/gtest.h>

#include "cluster_stats.h"
#include "primitive_fitter.h"
#include "refit.h"
#include "synthetic_meshes.h"

namespace primseg {
namespace {

constexpr double kPi = 3.14159265358979323846;

ClusterStats statsOfAllFaces(const Mesh& mesh, NormalizedFrame* frameOut = nullptr) {
  const NormalizedFrame frame = NormalizedFrame::ofMesh(mesh);
  ClusterStats stats = ClusterStats::ofFace(mesh, 0, frame);
  for (uint32_t f = 1; f < mesh.faceCount(); ++f)
    stats.absorb(ClusterStats::ofFace(mesh, f, frame));
  if (frameOut) *frameOut = frame;
  return stats;
}

// The side of coneWithBase: every triangle not touching the base centre (its last vertex).
TriangleSoup coneSide(double radius, double height, int segments, int rings) {
  TriangleSoup soup = synthetic::coneWithBase(radius, height, segments, rings);
  const uint32_t centre = static_cast<uint32_t>(soup.positions.size() - 1);
  std::vector<Triangle> side;
  for (const Triangle& t : soup.triangles)
    if (t[0] != centre && t[1] != centre && t[2] != centre) side.push_back(t);
  soup.triangles = side;
  return soup;
}

double relativeRms(const PrimitiveFit& fit, const ClusterStats& stats) {
  return std::sqrt(fit.errorSum / stats.area());
}

TEST(PlaneFit, FlatGridHasZeroErrorAndTheRightNormal) {
  const Mesh cube = synthetic::toMesh(synthetic::cube(2.0, 3));
  NormalizedFrame frame = NormalizedFrame::ofMesh(cube);
  ClusterStats side = ClusterStats::ofFace(cube, 0, frame);
  for (uint32_t f = 1; f < 18; ++f) side.absorb(ClusterStats::ofFace(cube, f, frame));
  const PrimitiveFit fit = planeFitter().fit(side);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.errorSum, 0.0, 1e-15);
  EXPECT_NEAR(std::abs(fit.primitive.axis.x()), 1.0, 1e-9);
}

TEST(CylinderFit, RecoversAxisAndRadiusOfATessellatedPatch) {
  NormalizedFrame frame;
  const Mesh mesh = synthetic::toMesh(synthetic::cylinderPatch(2.0, kPi, 5.0, 48, 10));
  const ClusterStats stats = statsOfAllFaces(mesh, &frame);
  const PrimitiveFit fit = cylinderFitter().fit(stats);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(std::abs(fit.primitive.axis.z()), 1.0, 1e-6);
  EXPECT_NEAR(fit.primitive.radius * frame.diagonal, 2.0, 0.01);  // chords: slightly inside
  EXPECT_LT(relativeRms(fit, stats), 1e-3);
  // A plane explains a half cylinder far worse.
  EXPECT_GT(planeFitter().fit(stats).errorSum, 100.0 * fit.errorSum);
}

TEST(SphereFit, RecoversCentreAndRadius) {
  NormalizedFrame frame;
  const Mesh mesh =
      synthetic::toMesh(synthetic::uvSphere(3.0, 48, 24, Eigen::Vector3d(1.0, -2.0, 0.5)));
  const ClusterStats stats = statsOfAllFaces(mesh, &frame);
  const PrimitiveFit fit = sphereFitter().fit(stats);
  ASSERT_TRUE(fit.valid);
  EXPECT_LT((frame.toModel(fit.primitive.point) - Eigen::Vector3d(1.0, -2.0, 0.5)).norm(), 1e-3);
  EXPECT_NEAR(fit.primitive.radius * frame.diagonal, 3.0, 0.02);
  EXPECT_FALSE(cylinderFitter().fit(stats).valid &&
               cylinderFitter().fit(stats).errorSum < fit.errorSum);
}

TEST(ConeFit, RecoversApexAxisAndHalfAngle) {
  NormalizedFrame frame;
  // Side of a cone only (drop the base fan, which is the last `segments` triangles).
  TriangleSoup soup = coneSide(2.0, 3.0, 64, 12);
  const Mesh mesh = synthetic::toMesh(soup);
  const ClusterStats stats = statsOfAllFaces(mesh, &frame);
  const PrimitiveFit fit = coneFitter().fit(stats);
  ASSERT_TRUE(fit.valid);
  EXPECT_LT((frame.toModel(fit.primitive.point) - Eigen::Vector3d(0, 0, 3.0)).norm(), 0.02);
  EXPECT_NEAR(fit.primitive.axis.z(), -1.0, 1e-3);  // from the apex into the cone
  EXPECT_NEAR(fit.primitive.halfAngle, std::atan2(2.0, 3.0), 2e-3);
}

TEST(ConeFit, NearlyFlatOrNearlyCylindricalConesAreUndesired) {
  TriangleSoup flat = coneSide(5.0, 0.05, 64, 8);  // ~89.4 degrees
  EXPECT_FALSE(coneFitter().fit(statsOfAllFaces(synthetic::toMesh(flat))).valid);
  const Mesh cylinder = synthetic::toMesh(synthetic::cylinderPatch(1.0, 2 * kPi * 0.9, 4.0, 60, 8));
  EXPECT_FALSE(coneFitter().fit(statsOfAllFaces(cylinder)).valid);
}

TEST(CylinderFit, HugeRadiusIsAPlane) {
  // A very shallow arc: its best cylinder is wider than the part itself.
  const Mesh mesh = synthetic::toMesh(synthetic::cylinderPatch(500.0, 0.004, 2.0, 8, 4));
  EXPECT_FALSE(cylinderFitter().fit(statsOfAllFaces(mesh)).valid);
  EXPECT_TRUE(planeFitter().fit(statsOfAllFaces(mesh)).valid);
}

TEST(CylinderFit, TwoFlatFacesAtASharpEdgeAreNotACylinder) {
  // Positions alone would let a circle through three cross-section points; the samples inside
  // the two flat faces and the normals must refuse it (DESIGN "Fitting").
  const Mesh cube = synthetic::toMesh(synthetic::cube(2.0, 1));
  const NormalizedFrame frame = NormalizedFrame::ofMesh(cube);
  ClusterStats edge = ClusterStats::ofFace(cube, 0, frame);
  edge.absorb(ClusterStats::ofFace(cube, 4, frame));  // a face of an adjacent side
  const PrimitiveFit cylinder = cylinderFitter().fit(edge);
  const PrimitiveFit plane = planeFitter().fit(edge);
  EXPECT_TRUE(!cylinder.valid || cylinder.errorSum > 1e-3 * edge.area());
  EXPECT_GT(plane.errorSum, 0.0);
}

TEST(CylinderFit, NoisyPatchStaysWithinTolerance) {
  TriangleSoup soup = synthetic::cylinderPatch(2.0, kPi, 5.0, 48, 10);
  synthetic::addNoise(soup, 0.01);
  NormalizedFrame frame;
  const Mesh mesh = synthetic::toMesh(soup);
  const ClusterStats stats = statsOfAllFaces(mesh, &frame);
  const PrimitiveFit fit = cylinderFitter().fit(stats);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(std::abs(fit.primitive.axis.z()), 1.0, 2e-3);
  EXPECT_NEAR(fit.primitive.radius * frame.diagonal, 2.0, 0.05);
}

TEST(Refit, LevenbergMarquardtReachesTheTrueCylinderOnItsVertices) {
  TriangleSoup soup = synthetic::cylinderPatch(2.0, kPi, 5.0, 48, 10);
  NormalizedFrame frame;
  const Mesh mesh = synthetic::toMesh(soup);
  const ClusterStats stats = statsOfAllFaces(mesh, &frame);
  const PrimitiveFit fit = cylinderFitter().fit(stats);
  std::vector<Eigen::Vector3d> points;
  for (const auto& v : mesh.vertices) points.push_back(frame.toNormalized(v));
  const Primitive refined = refitPrimitive(fit.primitive, points);
  // Vertices lie exactly on the surface: the refit finds it to float precision.
  double worst = 0.0;
  for (const auto& p : points) worst = std::max(worst, distanceToPrimitive(refined, p));
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(refined.radius * frame.diagonal, 2.0, 1e-5);
}

TEST(PrimitiveDistance, ConeDistanceIsEuclidean) {
  Primitive cone;
  cone.type = PrimitiveType::kCone;
  cone.point = Eigen::Vector3d::Zero();
  cone.axis = Eigen::Vector3d::UnitZ();
  cone.halfAngle = kPi / 4;
  // A point on the axis at height h is h·sin(45°) from the surface.
  EXPECT_NEAR(distanceToPrimitive(cone, Eigen::Vector3d(0, 0, 2.0)), 2.0 * std::sqrt(0.5), 1e-12);
  // On the surface.
  EXPECT_NEAR(distanceToPrimitive(cone, Eigen::Vector3d(1.0, 0, 1.0)), 0.0, 1e-12);
  // Behind the apex, the apex is nearest.
  EXPECT_NEAR(distanceToPrimitive(cone, Eigen::Vector3d(0, 0, -3.0)), 3.0, 1e-12);
}

}  // namespace
}  // namespace primseg
