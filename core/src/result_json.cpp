#include "primseg/result_json.h"

#include <algorithm>

#include "json_writer.h"
#include "primseg/cluster_colors.h"
#include "primseg/primitive.h"

namespace primseg {

namespace {

void writeRepairs(JsonWriter& json, const RepairReport& repairs) {
  json.beginObject();
  json.key("input_vertices");
  json.value(repairs.inputVertices);
  json.key("welded_vertices");
  json.value(repairs.weldedVertices);
  json.key("unused_vertices");
  json.value(repairs.unusedVertices);
  json.key("degenerate_faces");
  json.value(repairs.degenerateFaces);
  json.key("duplicate_faces");
  json.value(repairs.duplicateFaces);
  json.key("non_manifold_edges");
  json.value(repairs.nonManifoldEdges);
  json.key("boundary_edges");
  json.value(repairs.boundaryEdges);
  json.key("flipped_faces");
  json.value(repairs.flippedFaces);
  json.endObject();
}

void writeInput(JsonWriter& json, const ResultJsonInput& input) {
  const Mesh& mesh = *input.mesh;
  json.beginObject();
  json.key("file");
  json.value(input.fileName);
  json.key("faces");
  json.value(mesh.faceCount());
  json.key("vertices");
  json.value(mesh.vertexCount());
  json.key("components");
  json.value(mesh.componentCount);
  json.key("bbox");
  json.beginObject();
  json.key("min");
  json.value(mesh.bboxMin);
  json.key("max");
  json.value(mesh.bboxMax);
  json.endObject();
  json.key("repairs");
  writeRepairs(json, mesh.repairs);
  json.endObject();
}

void writeOptions(JsonWriter& json, const SegmentOptions& options, const WeldOptions& weld) {
  json.beginObject();
  json.key("stop");
  json.value(stopRuleName(options.stop));
  json.key("cluster_count");
  if (options.stop == StopRule::kClusterCount) {
    json.value(options.clusterCount);
  } else {
    json.null();
  }
  json.key("max_error");
  if (options.stop == StopRule::kErrorBound) {
    json.value(options.maxError);
  } else {
    json.null();
  }
  json.key("types");
  json.beginArray();
  for (int t = 0; t < kPrimitiveTypeCount; ++t) {
    const PrimitiveType type = static_cast<PrimitiveType>(t);
    if (options.allowedTypes & typeBit(type)) json.value(primitiveTypeName(type));
  }
  json.endArray();
  json.key("smoothness");
  json.value(options.boundarySmoothness);
  json.key("refine");
  json.value(options.refineBoundaries);
  json.key("weld_tolerance");
  json.value(weld.relativeTolerance);
  json.endObject();
}

void writeAxialExtent(JsonWriter& json, const Primitive& primitive) {
  json.key("axial_extent");
  json.beginArray();
  json.value(primitive.axialMin);
  json.value(primitive.axialMax);
  json.endArray();
}

void writePrimitive(JsonWriter& json, const Primitive& primitive) {
  json.beginObject();
  json.key("type");
  json.value(primitiveTypeName(primitive.type));
  switch (primitive.type) {
    case PrimitiveType::kPlane:
      json.key("point");
      json.value(primitive.point);
      json.key("normal");
      json.value(primitive.axis);
      break;
    case PrimitiveType::kSphere:
      json.key("center");
      json.value(primitive.point);
      json.key("radius");
      json.value(primitive.radius);
      break;
    case PrimitiveType::kCylinder:
      json.key("point");
      json.value(primitive.point);
      json.key("axis");
      json.value(primitive.axis);
      json.key("radius");
      json.value(primitive.radius);
      writeAxialExtent(json, primitive);
      break;
    case PrimitiveType::kCone:
      json.key("apex");
      json.value(primitive.point);
      json.key("axis");
      json.value(primitive.axis);
      json.key("half_angle");
      json.value(primitive.halfAngle);
      writeAxialExtent(json, primitive);
      break;
  }
  json.endObject();
}

void writeCluster(JsonWriter& json, const Cluster& cluster) {
  json.beginObject();
  json.key("id");
  json.value(cluster.id);
  json.key("type");
  json.value(primitiveTypeName(cluster.primitive.type));
  json.key("faces");
  json.value(cluster.faceCount);
  json.key("area");
  json.value(cluster.area);
  json.key("rms");
  json.value(cluster.rms);
  json.key("max_error");
  json.value(cluster.maxError);
  json.key("color");
  json.value(clusterColorHex(cluster.id));
  json.key("primitive");
  writePrimitive(json, cluster.primitive);
  json.endObject();
}

void writeOptionalCount(JsonWriter& json, const char* name, bool known, uint32_t count) {
  json.key(name);
  if (known) {
    json.value(count);
  } else {
    json.null();
  }
}

}  // namespace

const char* stopRuleName(StopRule rule) {
  switch (rule) {
    case StopRule::kAutomatic:
      return "automatic";
    case StopRule::kClusterCount:
      return "cluster_count";
    case StopRule::kErrorBound:
      return "error_bound";
  }
  return "automatic";
}

std::string segmentationToJson(const ResultJsonInput& input) {
  if (input.mesh == nullptr || input.options == nullptr || input.segmentation == nullptr) {
    return "null";
  }
  const Segmentation& segmentation = *input.segmentation;
  const MergeTree* tree = input.tree;

  JsonWriter json;
  json.beginObject();
  json.key("version");
  json.value(PRIMSEG_VERSION);
  json.key("input");
  writeInput(json, input);
  json.key("bbox_diagonal");
  json.value(input.mesh->bboxDiagonal());
  json.key("options");
  writeOptions(json, *input.options, input.weld);

  json.key("cluster_count");
  json.value(segmentation.clusters.size());
  writeOptionalCount(json, "requested_cluster_count", input.requestedClusterCount.has_value(),
                     input.requestedClusterCount.value_or(0));
  writeOptionalCount(json, "automatic_cluster_count", tree != nullptr,
                     tree ? tree->automaticClusterCount : 0);
  writeOptionalCount(json, "min_cluster_count", tree != nullptr,
                     tree ? tree->minClusterCount() : 0);

  json.key("face_labels");
  json.uintArray(segmentation.faceLabels);

  double maxRms = 0.0;
  double maxError = 0.0;
  json.key("clusters");
  json.beginArray();
  for (const Cluster& cluster : segmentation.clusters) {
    writeCluster(json, cluster);
    maxRms = std::max(maxRms, cluster.rms);
    maxError = std::max(maxError, cluster.maxError);
  }
  json.endArray();

  json.key("stats");
  json.beginObject();
  json.key("bd_rate");
  json.value(segmentation.bdRate);
  json.key("boundary_length");
  json.value(segmentation.boundaryLength);
  json.key("max_rms");
  json.value(maxRms);
  json.key("max_error");
  json.value(maxError);
  json.endObject();

  json.key("timing");
  json.beginObject();
  json.key("load_s");
  json.value(input.loadSeconds);
  json.key("segment_s");
  json.value(input.segmentSeconds);
  json.key("total_s");
  json.value(input.totalSeconds);
  json.endObject();

  json.endObject();
  return json.release();
}

}  // namespace primseg
