#include "cluster_results.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "merge_cost.h"
#include "primitive_fitter.h"
#include "refit.h"

namespace primseg {
namespace {

/// At most this many points per cluster drive the nonlinear refit (a deterministic stride);
/// all points are still measured afterwards.
constexpr size_t kMaxRefitPoints = 2000;

/// A cone of small half-angle sharing the cylinder's axis and its radius at `cylinder.point`,
/// opening towards `sign`·axis.
Primitive coneAround(const Primitive& cylinder, double sign) {
  constexpr double kStartHalfAngle = 5.0 * 3.14159265358979323846 / 180.0;
  Primitive cone;
  cone.type = PrimitiveType::kCone;
  cone.axis = sign * cylinder.axis;
  cone.halfAngle = kStartHalfAngle;
  cone.point = cylinder.point - cone.axis * (cylinder.radius / std::tan(kStartHalfAngle));
  return cone;
}

std::vector<std::vector<uint32_t>> verticesOfClusters(const Mesh& mesh,
                                                      const std::vector<uint32_t>& labels,
                                                      size_t clusterCount) {
  std::vector<std::vector<uint32_t>> vertices(clusterCount);
  std::vector<uint32_t> lastClusterOfVertex(mesh.vertexCount(), UINT32_MAX);
  // A vertex touching a cluster through several faces is listed once per run; sort+unique
  // removes the rest.
  for (size_t f = 0; f < mesh.faceCount(); ++f)
    for (uint32_t v : mesh.faces[f])
      if (lastClusterOfVertex[v] != labels[f]) {
        lastClusterOfVertex[v] = labels[f];
        vertices[labels[f]].push_back(v);
      }
  for (auto& list : vertices) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return vertices;
}

/// Points whose refit decides the type: fewer than the final refit, it only has to rank.
constexpr size_t kMaxTypeDecisionPoints = 300;
/// Levenberg–Marquardt iterations for ranking the alternative types.
constexpr int kTypeDecisionIterations = 12;
/// The final refit starts from the ranked fit, already close: a few more iterations suffice.
constexpr int kFinalRefitIterations = 8;
/// Clusters fitting their recorded primitive this well (RMS relative to the diagonal: the
/// level of a fine tessellation) keep its type without trying the others.
constexpr double kExactRms = 1e-5;

/// The undesired cases of eq. 5, checked again after the refit moved the parameters.
bool isDesired(const Primitive& p, const std::vector<Eigen::Vector3d>& points) {
  switch (p.type) {
    case PrimitiveType::kPlane:
      return true;
    case PrimitiveType::kCylinder:
    case PrimitiveType::kSphere:
      return std::isfinite(p.radius) && p.radius > 0.0 && p.radius <= fit_limits::kMaxRadius;
    case PrimitiveType::kCone: {
      if (!(p.halfAngle >= fit_limits::kMinConeHalfAngle &&
            p.halfAngle <= fit_limits::kMaxConeHalfAngle))
        return false;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& q : points) mean += q;
      mean /= static_cast<double>(std::max<size_t>(1, points.size()));
      return (mean - p.point).norm() <= fit_limits::kMaxApexDistance;
    }
  }
  return false;
}

/// The type whose refit explains the points best, weighted by priority (alpha_pri of eq. 5),
/// among the recorded primitive and the alternatives. The recorded one wins ties. The points
/// are vertices and face centroids: vertices alone would let a sphere through the eight
/// corners of a cube claim it with zero error, while its face centroids lie far inside.
Primitive decideType(const ClusterFits& fits, const std::vector<Eigen::Vector3d>& vertices,
                     const std::vector<Eigen::Vector3d>& centroids) {
  std::vector<Eigen::Vector3d> points;
  for (const auto* list : {&vertices, &centroids}) {
    const size_t stride = std::max<size_t>(1, list->size() / (kMaxTypeDecisionPoints / 2));
    for (size_t i = 0; i < list->size(); i += stride) points.push_back((*list)[i]);
  }
  const auto priority = [](const Primitive& p) {
    return primitiveFitters()[static_cast<int>(p.type)]->priority();
  };
  Primitive best = refitPrimitive(fits.recorded, points);
  double bestScore = priority(best) * sumOfSquaredDistances(best, points);
  const double count = static_cast<double>(std::max<size_t>(1, points.size()));
  if (fits.alternatives.empty() || bestScore / count <= kExactRms * kExactRms) return best;
  for (const Primitive& alternative : fits.alternatives) {
    const Primitive candidate = refitPrimitive(alternative, points, kTypeDecisionIterations);
    if (!isDesired(candidate, points)) continue;
    const double score = priority(candidate) * sumOfSquaredDistances(candidate, points);
    if (score < bestScore) {
      best = candidate;
      bestScore = score;
    }
  }
  return best;
}

Primitive toModelFrame(Primitive p, const NormalizedFrame& frame) {
  p.point = frame.toModel(p.point);
  p.radius *= frame.diagonal;
  p.axialMin *= frame.diagonal;
  p.axialMax *= frame.diagonal;
  return p;
}

}  // namespace

std::vector<ClusterFits> fitClusterPrimitives(const Mesh& mesh, const NormalizedFrame& frame,
                                              const std::vector<uint32_t>& faceLabels,
                                              const std::vector<PrimitiveType>& clusterTypes,
                                              PrimitiveTypeMask allowedTypes,
                                              const std::vector<ClusterFits>* previous,
                                              const std::vector<uint8_t>* changed) {
  const size_t clusterCount = clusterTypes.size();
  std::vector<ClusterStats> stats(clusterCount);
  std::vector<bool> started(clusterCount, false);
  const auto keep = [&](size_t c) { return previous && changed && !(*changed)[c]; };
  for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
    const uint32_t c = faceLabels[f];
    if (keep(c)) continue;
    if (!started[c]) {
      stats[c] = ClusterStats::ofFace(mesh, f, frame);
      started[c] = true;
    } else {
      stats[c].addFace(mesh, f, frame);
    }
  }
  std::vector<ClusterFits> fits(clusterCount);
  for (size_t c = 0; c < clusterCount; ++c) {
    if (keep(c)) {
      fits[c] = (*previous)[c];
      continue;
    }
    PrimitiveFit fit = primitiveFitters()[static_cast<int>(clusterTypes[c])]->fit(stats[c]);
    if (!fit.valid) {
      const ClusterSummary none{PrimitiveType::kPlane, 0.0, 0.0};
      PrimitiveChoice choice = choosePrimitive(stats[c], none, none, allowedTypes);
      fit = choice.valid ? choice.fit : planeFitter().fit(stats[c]);
    }
    fits[c].recorded = fit.primitive;
    for (const PrimitiveFitter* fitter : primitiveFitters()) {
      if (fitter->type() == fit.primitive.type || !(allowedTypes & typeBit(fitter->type())))
        continue;
      const PrimitiveFit alternative = fitter->fit(stats[c]);
      if (alternative.valid) fits[c].alternatives.push_back(alternative.primitive);
    }
    // A cone over a narrow arc has nearly coplanar normals, so its moment fit is poorly
    // conditioned; a slightly opened cylinder is a better start for the refit.
    if ((allowedTypes & typeBit(PrimitiveType::kCone)) &&
        fit.primitive.type == PrimitiveType::kCylinder)
      for (double sign : {1.0, -1.0})
        fits[c].alternatives.push_back(coneAround(fit.primitive, sign));
  }
  return fits;
}

Segmentation finishSegmentation(const Mesh& mesh, const NormalizedFrame& frame,
                                std::vector<uint32_t> faceLabels,
                                const std::vector<ClusterFits>& fits) {
  const size_t clusterCount = fits.size();
  Segmentation result;
  result.clusters.resize(clusterCount);
  const auto clusterVertices = verticesOfClusters(mesh, faceLabels, clusterCount);
  std::vector<std::vector<uint32_t>> clusterFaces(clusterCount);
  for (uint32_t f = 0; f < mesh.faceCount(); ++f) clusterFaces[faceLabels[f]].push_back(f);

  std::vector<float> vertexError(mesh.vertexCount(), std::numeric_limits<float>::infinity());
  for (size_t c = 0; c < clusterCount; ++c) {
    const auto& vertexIds = clusterVertices[c];
    std::vector<Eigen::Vector3d> points;
    const size_t stride = std::max<size_t>(1, vertexIds.size() / kMaxRefitPoints);
    for (size_t i = 0; i < vertexIds.size(); i += stride)
      points.push_back(frame.toNormalized(mesh.vertices[vertexIds[i]]));
    std::vector<Eigen::Vector3d> centroids;
    const auto& faceIds = clusterFaces[c];
    const size_t faceStride = std::max<size_t>(1, faceIds.size() / kMaxTypeDecisionPoints);
    for (size_t i = 0; i < faceIds.size(); i += faceStride) {
      const Triangle& t = mesh.faces[faceIds[i]];
      if (mesh.faceIsDegenerate[faceIds[i]]) continue;
      centroids.push_back(frame.toNormalized(
          (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0));
    }
    Primitive primitive =
        refitPrimitive(decideType(fits[c], points, centroids), points, kFinalRefitIterations);

    Cluster& cluster = result.clusters[c];
    cluster.id = static_cast<uint32_t>(c);
    double sumSquares = 0.0, maxDistance = 0.0;
    double axialMin = std::numeric_limits<double>::infinity(), axialMax = -axialMin;
    for (uint32_t v : vertexIds) {
      const Eigen::Vector3d p = frame.toNormalized(mesh.vertices[v]);
      const double d = distanceToPrimitive(primitive, p);
      sumSquares += d * d;
      maxDistance = std::max(maxDistance, d);
      const double axial = (p - primitive.point).dot(primitive.axis);
      axialMin = std::min(axialMin, axial);
      axialMax = std::max(axialMax, axial);
      vertexError[v] = std::min(vertexError[v], static_cast<float>(d * frame.diagonal));
    }
    if (primitive.type == PrimitiveType::kCylinder && !vertexIds.empty()) {
      // Report the axis point at the middle of the cluster's extent.
      primitive.point += 0.5 * (axialMin + axialMax) * primitive.axis;
      const double half = 0.5 * (axialMax - axialMin);
      axialMin = -half;
      axialMax = half;
    }
    if ((primitive.type == PrimitiveType::kCylinder || primitive.type == PrimitiveType::kCone) &&
        !vertexIds.empty()) {
      primitive.axialMin = axialMin;
      primitive.axialMax = axialMax;
    }
    cluster.primitive = toModelFrame(primitive, frame);
    const double count = std::max<double>(1.0, static_cast<double>(vertexIds.size()));
    cluster.rms = std::sqrt(sumSquares / count) * frame.diagonal;
    cluster.maxError = maxDistance * frame.diagonal;
  }
  for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
    Cluster& cluster = result.clusters[faceLabels[f]];
    ++cluster.faceCount;
    cluster.area += mesh.faceAreas[f];
  }
  for (float& e : vertexError)
    if (!std::isfinite(e)) e = 0.0f;  // vertices no face uses
  result.vertexError = std::move(vertexError);

  for (size_t e = 0; e < mesh.edgeVertices.size(); ++e) {
    const uint32_t begin = mesh.edgeFaceOffsets[e], end = mesh.edgeFaceOffsets[e + 1];
    bool between = false;
    for (uint32_t i = begin + 1; i < end && !between; ++i)
      between = faceLabels[mesh.edgeFaceList[i]] != faceLabels[mesh.edgeFaceList[begin]];
    if (between) {
      const auto& ev = mesh.edgeVertices[e];
      result.boundaryLength += (mesh.vertices[ev[0]] - mesh.vertices[ev[1]]).norm();
    }
  }
  const double diagonal = mesh.bboxDiagonal();
  result.bdRate = diagonal > 0.0 ? result.boundaryLength / diagonal : 0.0;
  result.faceLabels = std::move(faceLabels);
  return result;
}

}  // namespace primseg
