#include "js_convert.h"

#include <cmath>

#include <emscripten/val.h>

#include "primseg/cluster_colors.h"

namespace primseg::wasm {

using emscripten::val;

namespace {

template <class T>
val copyToTypedArray(const char* constructorName, const std::vector<T>& values) {
  val array = val::global(constructorName).new_(values.size());
  if (!values.empty()) {
    // The memory view is used at once and dropped: `set` copies before anything can grow memory.
    array.call<void>("set", val(emscripten::typed_memory_view(values.size(), values.data())));
  }
  return array;
}

val vectorToJs(const Eigen::Vector3d& v) {
  val array = val::array();
  array.set(0, v.x());
  array.set(1, v.y());
  array.set(2, v.z());
  return array;
}

bool hasKey(const val& object, const char* key) {
  return !object[key].isUndefined() && !object[key].isNull();
}

}  // namespace

val toUint32Array(const std::vector<uint32_t>& values) {
  return copyToTypedArray("Uint32Array", values);
}

val toFloat32Array(const std::vector<float>& values) {
  return copyToTypedArray("Float32Array", values);
}

val toUint8Array(const std::vector<uint8_t>& values) {
  return copyToTypedArray("Uint8Array", values);
}

std::vector<uint8_t> bytesFromJs(const val& bytes) {
  const size_t length = bytes["length"].as<size_t>();
  std::vector<uint8_t> buffer(length);
  if (length > 0) {
    val(emscripten::typed_memory_view(length, buffer.data())).call<void>("set", bytes);
  }
  return buffer;
}

val errorToJs(const Error& error) {
  return errorToJs(error.code, error.message);
}

val errorToJs(ErrorCode code, const std::string& message) {
  val details = val::object();
  details.set("code", std::string(errorCodeName(code)));
  details.set("message", message);
  val result = val::object();
  result.set("error", details);
  return result;
}

val meshToJs(const Mesh& mesh) {
  std::vector<float> positions;
  positions.reserve(mesh.vertices.size() * 3);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    positions.push_back(static_cast<float>(v.x()));
    positions.push_back(static_cast<float>(v.y()));
    positions.push_back(static_cast<float>(v.z()));
  }
  std::vector<uint32_t> indices;
  indices.reserve(mesh.faces.size() * 3);
  for (const Triangle& face : mesh.faces) {
    indices.insert(indices.end(), face.begin(), face.end());
  }

  val repairs = val::object();
  repairs.set("inputVertices", static_cast<double>(mesh.repairs.inputVertices));
  repairs.set("weldedVertices", static_cast<double>(mesh.repairs.weldedVertices));
  repairs.set("unusedVertices", static_cast<double>(mesh.repairs.unusedVertices));
  repairs.set("degenerateFaces", static_cast<double>(mesh.repairs.degenerateFaces));
  repairs.set("duplicateFaces", static_cast<double>(mesh.repairs.duplicateFaces));
  repairs.set("nonManifoldEdges", static_cast<double>(mesh.repairs.nonManifoldEdges));
  repairs.set("boundaryEdges", static_cast<double>(mesh.repairs.boundaryEdges));
  repairs.set("flippedFaces", static_cast<double>(mesh.repairs.flippedFaces));

  val result = val::object();
  result.set("faces", static_cast<double>(mesh.faceCount()));
  result.set("vertices", static_cast<double>(mesh.vertexCount()));
  result.set("components", mesh.componentCount);
  result.set("bboxMin", vectorToJs(mesh.bboxMin));
  result.set("bboxMax", vectorToJs(mesh.bboxMax));
  result.set("bboxDiagonal", mesh.bboxDiagonal());
  result.set("repairs", repairs);
  result.set("positions", toFloat32Array(positions));
  result.set("indices", toUint32Array(indices));
  return result;
}

val primitiveToJs(const Primitive& primitive) {
  val result = val::object();
  result.set("type", std::string(primitiveTypeName(primitive.type)));
  switch (primitive.type) {
    case PrimitiveType::kPlane:
      result.set("point", vectorToJs(primitive.point));
      result.set("normal", vectorToJs(primitive.axis));
      break;
    case PrimitiveType::kSphere:
      result.set("center", vectorToJs(primitive.point));
      result.set("radius", primitive.radius);
      break;
    case PrimitiveType::kCylinder:
      result.set("point", vectorToJs(primitive.point));
      result.set("axis", vectorToJs(primitive.axis));
      result.set("radius", primitive.radius);
      result.set("axialMin", primitive.axialMin);
      result.set("axialMax", primitive.axialMax);
      break;
    case PrimitiveType::kCone:
      result.set("apex", vectorToJs(primitive.point));
      result.set("axis", vectorToJs(primitive.axis));
      result.set("halfAngle", primitive.halfAngle);
      result.set("axialMin", primitive.axialMin);
      result.set("axialMax", primitive.axialMax);
      break;
  }
  return result;
}

val segmentationToJs(const Segmentation& segmentation) {
  val clusters = val::array();
  for (size_t i = 0; i < segmentation.clusters.size(); ++i) {
    const Cluster& cluster = segmentation.clusters[i];
    val item = val::object();
    item.set("id", cluster.id);
    item.set("type", std::string(primitiveTypeName(cluster.primitive.type)));
    item.set("faces", cluster.faceCount);
    item.set("area", cluster.area);
    item.set("rms", cluster.rms);
    item.set("maxError", cluster.maxError);
    item.set("primitive", primitiveToJs(cluster.primitive));
    clusters.set(static_cast<unsigned>(i), item);
  }
  // Colours come from the core's palette so that the page and the PLY export agree.
  std::vector<uint8_t> colors;
  colors.reserve(segmentation.clusters.size() * 3);
  for (const Cluster& cluster : segmentation.clusters) {
    const Rgb8 rgb = clusterColor(cluster.id);
    colors.insert(colors.end(), rgb.begin(), rgb.end());
  }
  val result = val::object();
  result.set("faceLabels", toUint32Array(segmentation.faceLabels));
  result.set("clusterColors", toUint8Array(colors));
  result.set("vertexError", toFloat32Array(segmentation.vertexError));
  result.set("clusters", clusters);
  result.set("clusterCount", static_cast<double>(segmentation.clusters.size()));
  result.set("boundaryLength", segmentation.boundaryLength);
  result.set("bdRate", segmentation.bdRate);
  return result;
}

val mergeTreeToJs(const MergeTree& tree) {
  const size_t stepCount = tree.steps.size();
  std::vector<uint32_t> left(stepCount), right(stepCount);
  std::vector<float> cost(stepCount), relativeRms(stepCount);
  std::vector<uint8_t> type(stepCount);
  for (size_t i = 0; i < stepCount; ++i) {
    left[i] = tree.steps[i].left;
    right[i] = tree.steps[i].right;
    cost[i] = tree.steps[i].cost;
    relativeRms[i] = tree.steps[i].relativeRms;
    type[i] = static_cast<uint8_t>(tree.steps[i].type);
  }
  val result = val::object();
  result.set("faceCount", tree.faceCount);
  result.set("componentCount", tree.componentCount);
  result.set("minClusterCount", tree.minClusterCount());
  result.set("automaticClusterCount", tree.automaticClusterCount);
  result.set("left", toUint32Array(left));
  result.set("right", toUint32Array(right));
  result.set("cost", toFloat32Array(cost));
  result.set("relativeRms", toFloat32Array(relativeRms));
  result.set("type", toUint8Array(type));
  return result;
}

Expected<SegmentOptions> optionsFromJs(const val& options) {
  SegmentOptions result;
  if (options.isUndefined() || options.isNull()) return result;

  if (hasKey(options, "stop")) {
    const std::string stop = options["stop"].as<std::string>();
    if (stop == "automatic") {
      result.stop = StopRule::kAutomatic;
    } else if (stop == "clusters") {
      result.stop = StopRule::kClusterCount;
    } else if (stop == "error") {
      result.stop = StopRule::kErrorBound;
    } else {
      return Error{ErrorCode::kInvalidOption,
                   "option stop: '" + stop + "' is not one of automatic, clusters, error"};
    }
  }
  if (hasKey(options, "clusterCount")) {
    const double count = options["clusterCount"].as<double>();
    if (!(count >= 0.0) || count > 4294967295.0 || std::floor(count) != count) {
      return Error{ErrorCode::kInvalidOption, "option clusterCount: must be a whole number >= 1"};
    }
    result.clusterCount = static_cast<uint32_t>(count);
  }
  if (hasKey(options, "maxError")) result.maxError = options["maxError"].as<double>();
  if (hasKey(options, "types")) {
    const val types = options["types"];
    const unsigned length = types["length"].as<unsigned>();
    PrimitiveTypeMask mask = 0;
    for (unsigned i = 0; i < length; ++i) {
      const std::string name = types[i].as<std::string>();
      const std::optional<PrimitiveType> type = primitiveTypeFromName(name);
      if (!type) {
        return Error{ErrorCode::kInvalidOption,
                     "option types: '" + name + "' is not one of plane, cylinder, sphere, cone"};
      }
      mask = static_cast<PrimitiveTypeMask>(mask | typeBit(*type));
    }
    result.allowedTypes = mask;
  }
  if (hasKey(options, "smoothness")) result.boundarySmoothness = options["smoothness"].as<bool>();
  if (hasKey(options, "refineBoundaries")) {
    result.refineBoundaries = options["refineBoundaries"].as<bool>();
  }
  if (std::optional<Error> invalid = validateOptions(result)) return *invalid;
  return result;
}

val optionsToJs(const SegmentOptions& options) {
  val result = val::object();
  switch (options.stop) {
    case StopRule::kAutomatic:
      result.set("stop", std::string("automatic"));
      break;
    case StopRule::kClusterCount:
      result.set("stop", std::string("clusters"));
      break;
    case StopRule::kErrorBound:
      result.set("stop", std::string("error"));
      break;
  }
  result.set("clusterCount", options.clusterCount);
  result.set("maxError", options.maxError);
  val types = val::array();
  unsigned typeIndex = 0;
  for (int t = 0; t < kPrimitiveTypeCount; ++t) {
    const PrimitiveType type = static_cast<PrimitiveType>(t);
    if (options.allowedTypes & typeBit(type)) {
      types.set(typeIndex++, std::string(primitiveTypeName(type)));
    }
  }
  result.set("types", types);
  result.set("smoothness", options.boundarySmoothness);
  result.set("refineBoundaries", options.refineBoundaries);
  return result;
}

}  // namespace primseg::wasm
