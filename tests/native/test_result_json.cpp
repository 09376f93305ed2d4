// The JSON result schema (issue #2 item 6): keys, primitive forms, escaping, non-finite numbers.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "json_check.h"
#include "json_writer.h"
#include "primseg/result_json.h"

namespace primseg {
namespace {

using testing::JsonReader;
using testing::JsonValue;

Mesh twoTriangleMesh() {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  mesh.faces = {{0, 1, 2}, {0, 2, 3}};
  mesh.faceAreas = {1.0, 1.0};
  mesh.componentCount = 1;
  mesh.bboxMin = {0, 0, 0};
  mesh.bboxMax = {2, 1, 0};
  mesh.repairs.inputVertices = 5;
  mesh.repairs.weldedVertices = 1;
  mesh.repairs.boundaryEdges = 4;
  return mesh;
}

Cluster makeCluster(uint32_t id, PrimitiveType type) {
  Cluster cluster;
  cluster.id = id;
  cluster.primitive.type = type;
  cluster.primitive.point = {1.0 + id, 2.0, 3.0};
  cluster.primitive.axis = {0.0, 0.0, 1.0};
  cluster.primitive.radius = 0.5 * (id + 1);
  cluster.primitive.halfAngle = 0.25;
  cluster.primitive.axialMin = -1.0;
  cluster.primitive.axialMax = 2.5;
  cluster.faceCount = 1;
  cluster.area = 1.0;
  cluster.rms = 1e-6 * (id + 1);
  cluster.maxError = 2e-6 * (id + 1);
  return cluster;
}

JsonValue parseOrFail(const std::string& text) {
  std::string problem;
  std::optional<JsonValue> value = JsonReader::parse(text, &problem);
  EXPECT_TRUE(value) << problem << "\n" << text;
  return value ? *value : JsonValue{};
}

TEST(ResultJson, HasTheIssueSchema) {
  const Mesh mesh = twoTriangleMesh();
  SegmentOptions options;
  options.stop = StopRule::kClusterCount;
  options.clusterCount = 4;
  options.allowedTypes = typeBit(PrimitiveType::kPlane) | typeBit(PrimitiveType::kCone);
  options.boundarySmoothness = false;
  Segmentation segmentation;
  segmentation.faceLabels = {3, 1};
  for (uint32_t id = 0; id < 4; ++id) {
    segmentation.clusters.push_back(makeCluster(id, static_cast<PrimitiveType>(id)));
  }
  segmentation.boundaryLength = 2.2360679775;
  segmentation.bdRate = segmentation.boundaryLength / std::sqrt(5.0);
  MergeTree tree;
  tree.faceCount = 2;
  tree.automaticClusterCount = 1;

  ResultJsonInput input;
  input.fileName = "part.obj";
  input.mesh = &mesh;
  input.options = &options;
  input.segmentation = &segmentation;
  input.tree = &tree;
  input.requestedClusterCount = 4;
  input.loadSeconds = 0.5;
  input.segmentSeconds = 1.25;
  input.totalSeconds = 2.0;

  const JsonValue json = parseOrFail(segmentationToJson(input));
  ASSERT_TRUE(json.isObject());
  EXPECT_EQ(json["version"].text, PRIMSEG_VERSION);
  const JsonValue& in = json["input"];
  EXPECT_EQ(in["file"].text, "part.obj");
  EXPECT_EQ(in["faces"].number, 2);
  EXPECT_EQ(in["vertices"].number, 4);
  EXPECT_EQ(in["components"].number, 1);
  const JsonValue& repairs = in["repairs"];
  EXPECT_EQ(repairs["input_vertices"].number, 5);
  EXPECT_EQ(repairs["welded_vertices"].number, 1);
  EXPECT_EQ(repairs["boundary_edges"].number, 4);
  for (const char* key : {"unused_vertices", "degenerate_faces", "duplicate_faces",
                          "non_manifold_edges", "flipped_faces"}) {
    EXPECT_EQ(repairs[key].number, 0) << key;
  }
  EXPECT_NEAR(json["bbox_diagonal"].number, std::sqrt(5.0), 1e-8);

  const JsonValue& opts = json["options"];
  EXPECT_EQ(opts["stop"].text, "cluster_count");
  EXPECT_EQ(opts["cluster_count"].number, 4);
  EXPECT_TRUE(opts["max_error"].isNull());
  ASSERT_EQ(opts["types"].items.size(), 2u);
  EXPECT_EQ(opts["types"][0].text, "plane");
  EXPECT_EQ(opts["types"][1].text, "cone");
  EXPECT_FALSE(opts["smoothness"].boolean);
  EXPECT_TRUE(opts["refine"].boolean);

  ASSERT_EQ(json["face_labels"].items.size(), 2u);
  EXPECT_EQ(json["face_labels"][0].number, 3);
  EXPECT_EQ(json["face_labels"][1].number, 1);
  EXPECT_EQ(json["automatic_cluster_count"].number, 1);
  EXPECT_EQ(json["min_cluster_count"].number, 2);
  EXPECT_EQ(json["requested_cluster_count"].number, 4);

  const JsonValue& clusters = json["clusters"];
  ASSERT_EQ(clusters.items.size(), 4u);
  const JsonValue& plane = clusters[0];
  EXPECT_EQ(plane["type"].text, "plane");
  EXPECT_EQ(plane["primitive"]["type"].text, "plane");
  EXPECT_EQ(plane["primitive"]["point"].items.size(), 3u);
  EXPECT_EQ(plane["primitive"]["normal"][2].number, 1.0);
  EXPECT_NEAR(plane["rms"].number, 1e-6, 1e-15);
  EXPECT_NEAR(plane["max_error"].number, 2e-6, 1e-15);
  EXPECT_EQ(plane["color"].text.size(), 7u);

  const JsonValue& cylinder = clusters[1]["primitive"];
  EXPECT_EQ(cylinder["type"].text, "cylinder");
  EXPECT_EQ(cylinder["point"][0].number, 2.0);
  EXPECT_EQ(cylinder["axis"][2].number, 1.0);
  EXPECT_EQ(cylinder["radius"].number, 1.0);
  EXPECT_EQ(cylinder["axial_extent"][1].number, 2.5);

  const JsonValue& sphere = clusters[2]["primitive"];
  EXPECT_EQ(sphere["type"].text, "sphere");
  EXPECT_EQ(sphere["center"][0].number, 3.0);
  EXPECT_EQ(sphere["radius"].number, 1.5);
  EXPECT_FALSE(sphere.has("axis"));

  const JsonValue& cone = clusters[3]["primitive"];
  EXPECT_EQ(cone["type"].text, "cone");
  EXPECT_EQ(cone["apex"][0].number, 4.0);
  EXPECT_EQ(cone["axis"][2].number, 1.0);
  EXPECT_EQ(cone["half_angle"].number, 0.25);
  EXPECT_EQ(cone["axial_extent"][0].number, -1.0);

  EXPECT_NEAR(json["stats"]["bd_rate"].number, segmentation.bdRate, 1e-8);
  EXPECT_NEAR(json["stats"]["boundary_length"].number, 2.2360679775, 1e-8);
  EXPECT_EQ(json["timing"]["load_s"].number, 0.5);
  EXPECT_EQ(json["timing"]["segment_s"].number, 1.25);
  EXPECT_EQ(json["timing"]["total_s"].number, 2.0);
}

TEST(ResultJson, AutomaticStopWritesNullCountsAndAllTypes) {
  const Mesh mesh = twoTriangleMesh();
  SegmentOptions options;
  Segmentation segmentation;
  segmentation.faceLabels = {0, 0};
  segmentation.clusters.push_back(makeCluster(0, PrimitiveType::kPlane));
  ResultJsonInput input;
  input.mesh = &mesh;
  input.options = &options;
  input.segmentation = &segmentation;
  const JsonValue json = parseOrFail(segmentationToJson(input));
  EXPECT_EQ(json["options"]["stop"].text, "automatic");
  EXPECT_TRUE(json["options"]["cluster_count"].isNull());
  EXPECT_TRUE(json["options"]["max_error"].isNull());
  EXPECT_EQ(json["options"]["types"].items.size(), 4u);
  EXPECT_TRUE(json["automatic_cluster_count"].isNull());  // no tree given
  EXPECT_TRUE(json["requested_cluster_count"].isNull());
}

TEST(ResultJson, MissingInputsGiveNull) {
  EXPECT_EQ(segmentationToJson(ResultJsonInput{}), "null");
}

TEST(ResultJson, NonFiniteNumbersBecomeNullAndFileNamesAreEscaped) {
  const Mesh mesh = twoTriangleMesh();
  SegmentOptions options;
  options.stop = StopRule::kErrorBound;
  options.maxError = 0.001;
  Segmentation segmentation;
  segmentation.faceLabels = {0, 0};
  Cluster cluster = makeCluster(0, PrimitiveType::kSphere);
  cluster.rms = std::numeric_limits<double>::quiet_NaN();
  cluster.primitive.radius = std::numeric_limits<double>::infinity();
  segmentation.clusters.push_back(cluster);
  ResultJsonInput input;
  input.fileName = "dir\\my \"part\"\n.stl";
  input.mesh = &mesh;
  input.options = &options;
  input.segmentation = &segmentation;
  const JsonValue json = parseOrFail(segmentationToJson(input));
  EXPECT_EQ(json["input"]["file"].text, input.fileName);
  EXPECT_EQ(json["options"]["max_error"].number, 0.001);
  EXPECT_TRUE(json["options"]["cluster_count"].isNull());
  EXPECT_TRUE(json["clusters"][0]["rms"].isNull());
  EXPECT_TRUE(json["clusters"][0]["primitive"]["radius"].isNull());
  EXPECT_TRUE(json["stats"]["max_rms"].isNumber());
}

TEST(JsonWriter, EscapesStringsAndKeepsOutputValid) {
  const std::string awkward = std::string("a\"b\\c\nd\te\x01") + "\xff" + "caf\xc3\xa9";
  const std::string quoted = jsonQuoted(awkward);
  EXPECT_EQ(quoted, "\"a\\\"b\\\\c\\nd\\te\\u0001\\ufffdcaf\xc3\xa9\"");
  const JsonValue parsed = parseOrFail(quoted);
  EXPECT_TRUE(parsed.isString());
}

TEST(JsonWriter, NumbersHaveNineDigitsAndNonFiniteIsNull) {
  EXPECT_EQ(jsonNumber(0.1), "0.1");
  EXPECT_EQ(jsonNumber(1.0 / 3.0), "0.333333333");
  EXPECT_EQ(jsonNumber(-2.5e-12), "-2.5e-12");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(jsonNumber(-std::numeric_limits<double>::infinity()), "null");
}

TEST(JsonWriter, NestsWithCommas) {
  JsonWriter json;
  json.beginObject();
  json.key("a");
  json.beginArray();
  json.value(1);
  json.value(static_cast<size_t>(2));
  json.beginObject();
  json.endObject();
  json.beginArray();
  json.endArray();
  json.null();
  json.value(true);
  json.endArray();
  json.key("b");
  json.value("x");
  json.key("c");
  json.uintArray({4, 5, 6});
  json.key("d");
  json.value(Eigen::Vector3d(1.5, -2, 0));
  json.endObject();
  EXPECT_EQ(json.text(),
            "{\"a\":[1,2,{},[],null,true],\"b\":\"x\",\"c\":[4,5,6],\"d\":[1.5,-2,0]}");
}

}  // namespace
}  // namespace primseg
