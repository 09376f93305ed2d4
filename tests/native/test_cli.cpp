// End-to-end tests of the primseg executable: exit codes, the one-line diagnostics for each
// kind of bad input and bad usage, and the result files of a good run.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json_check.h"

namespace fs = std::filesystem;
using primseg::testing::JsonReader;
using primseg::testing::JsonValue;

namespace {

struct CliResult {
  bool exited = false;  // false when the process died from a signal (a crash)
  int exitCode = -1;
  std::string out;
  std::string err;
};

std::string readWholeFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted.push_back(c);
    }
  }
  return quoted + "'";
}

std::vector<std::string> nonEmptyLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::temp_directory_path() /
                 ("primseg_cli_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(directory_, ignored);
  }

  fs::path path(const std::string& name) const { return directory_ / name; }

  fs::path writeFile(const std::string& name, const std::string& bytes) const {
    const fs::path file = path(name);
    std::ofstream out(file, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file;
  }

  /// Runs the CLI with `arguments` (each shell-quoted) in the test directory.
  CliResult run(const std::vector<std::string>& arguments) const {
    std::string command =
        "cd " + shellQuoted(directory_.string()) + " && " + shellQuoted(PRIMSEG_CLI_PATH);
    for (const std::string& argument : arguments) command += " " + shellQuoted(argument);
    const fs::path outPath = directory_ / ".stdout";
    const fs::path errPath = directory_ / ".stderr";
    command += " >" + shellQuoted(outPath.string()) + " 2>" + shellQuoted(errPath.string()) +
               " </dev/null";
    const int status = std::system(command.c_str());
    CliResult result;
    result.exited = status != -1 && WIFEXITED(status);
    result.exitCode = result.exited ? WEXITSTATUS(status) : -1;
    result.out = readWholeFile(outPath);
    result.err = readWholeFile(errPath);
    fs::remove(outPath);
    fs::remove(errPath);
    return result;
  }

  /// A bad input file must end with exit 1 and exactly one stderr line naming the file,
  /// for both commands that read a mesh.
  void expectBadInput(const std::string& fileName, const std::string& alsoMentioned = "") {
    for (const char* command : {"info", "segment"}) {
      SCOPED_TRACE(std::string(command) + " " + fileName);
      const CliResult result = run({command, fileName});
      ASSERT_TRUE(result.exited) << "the CLI crashed";
      EXPECT_EQ(result.exitCode, 1);
      const std::vector<std::string> lines = nonEmptyLines(result.err);
      ASSERT_EQ(lines.size(), 1u) << "stderr: " << result.err;
      EXPECT_NE(lines[0].find(fileName), std::string::npos) << lines[0];
      if (!alsoMentioned.empty()) {
        EXPECT_NE(lines[0].find(alsoMentioned), std::string::npos) << lines[0];
      }
      EXPECT_TRUE(result.out.empty()) << "stdout: " << result.out;
    }
  }

  /// Bad usage: exit 2, one line on stderr, nothing written to stdout.
  void expectUsageError(const std::vector<std::string>& arguments,
                        const std::string& alsoMentioned = "") {
    std::string joined;
    for (const std::string& argument : arguments) joined += argument + " ";
    SCOPED_TRACE(joined);
    const CliResult result = run(arguments);
    ASSERT_TRUE(result.exited) << "the CLI crashed";
    EXPECT_EQ(result.exitCode, 2) << "stderr: " << result.err;
    const std::vector<std::string> lines = nonEmptyLines(result.err);
    ASSERT_EQ(lines.size(), 1u) << "stderr: " << result.err;
    if (!alsoMentioned.empty()) {
      EXPECT_NE(lines[0].find(alsoMentioned), std::string::npos) << lines[0];
    }
    EXPECT_TRUE(result.out.empty()) << "stdout: " << result.out;
  }

  fs::path directory_;
};

// The unit cube as six quads (12 triangles once fan-triangulated).
const char* const kCubeObj =
    "# unit cube\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

void appendUint32(std::string& out, uint32_t value) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((value >> (8 * k)) & 0xFFu));
}

void appendFloat(std::string& out, float value) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  appendUint32(out, bits);
}

/// A binary STL whose header claims `claimedCount` facets and which holds `actualCount` whole
/// facets plus `extraBytes` bytes of a partial one.
std::string binaryStl(uint32_t claimedCount, uint32_t actualCount, size_t extraBytes = 0) {
  std::string bytes(80, ' ');
  appendUint32(bytes, claimedCount);
  for (uint32_t facet = 0; facet < actualCount; ++facet) {
    const float shift = static_cast<float>(facet);
    const float corners[12] = {0, 0, 1, shift, 0, 0, shift + 1, 0, 0, shift, 1, 0};
    for (float value : corners) appendFloat(bytes, value);
    bytes.append(2, '\0');  // attribute byte count
  }
  bytes.append(extraBytes, '\x01');
  return bytes;
}

}  // namespace

TEST_F(CliTest, HelpAndVersionExitZero) {
  const CliResult help = run({"--help"});
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("segment"), std::string::npos);
  EXPECT_NE(help.out.find("info"), std::string::npos);
  const CliResult segmentHelp = run({"segment", "--help"});
  EXPECT_EQ(segmentHelp.exitCode, 0);
  EXPECT_NE(segmentHelp.out.find("--clusters"), std::string::npos);
  const CliResult version = run({"--version"});
  EXPECT_EQ(version.exitCode, 0);
  EXPECT_NE(version.out.find(PRIMSEG_VERSION), std::string::npos);
}

TEST_F(CliTest, MissingFile) {
  expectBadInput("missing.stl");
}

TEST_F(CliTest, Directory) {
  fs::create_directories(path("folder.obj"));
  expectBadInput("folder.obj");
}

TEST_F(CliTest, EmptyFile) {
  writeFile("empty.stl", "");
  expectBadInput("empty.stl");
}

TEST_F(CliTest, TruncatedBinaryStl) {
  writeFile("truncated.stl", binaryStl(3, 2, 17));
  expectBadInput("truncated.stl");
}

TEST_F(CliTest, BinaryStlClaimingMoreTrianglesThanItHolds) {
  writeFile("overclaim.stl", binaryStl(1000, 2));
  expectBadInput("overclaim.stl");
}

TEST_F(CliTest, AsciiStlWithGarbageNumbers) {
  writeFile("garbage.stl",
            "solid broken\n"
            " facet normal 0 0 1\n"
            "  outer loop\n"
            "   vertex 0 0 0\n"
            "   vertex 1 0 zero\n"
            "   vertex 0 1 0\n"
            "  endloop\n"
            " endfacet\n"
            "endsolid broken\n");
  expectBadInput("garbage.stl", "5");  // the line of the bad number
}

TEST_F(CliTest, ObjFaceIndexZero) {
  writeFile("index0.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  expectBadInput("index0.obj", "4");
}

TEST_F(CliTest, ObjFaceIndexOutOfRange) {
  writeFile("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n");
  expectBadInput("range.obj", "5");
}

TEST_F(CliTest, NanCoordinate) {
  writeFile("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  expectBadInput("nan.obj");
}

TEST_F(CliTest, InfCoordinate) {
  writeFile("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n");
  expectBadInput("inf.off");
}

TEST_F(CliTest, VerticesButNoFaces) {
  writeFile("nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  expectBadInput("nofaces.obj");
}

TEST_F(CliTest, UnknownExtension) {
  writeFile("mesh.xyz", kCubeObj);
  expectBadInput("mesh.xyz");
}

TEST_F(CliTest, UsageErrorsExitTwo) {
  writeFile("cube.obj", kCubeObj);
  expectUsageError({});
  expectUsageError({"frobnicate"}, "frobnicate");
  expectUsageError({"segment"}, "INPUT");
  expectUsageError({"info"}, "INPUT");
  expectUsageError({"segment", "cube.obj", "--bogus"}, "--bogus");
  expectUsageError({"info", "cube.obj", "--bogus"}, "--bogus");
  expectUsageError({"segment", "cube.obj", "--clusters"}, "--clusters");
  expectUsageError({"segment", "cube.obj", "--clusters", "--no-refine"}, "--clusters");
  for (const char* badCount : {"0", "-3", "1.5", "abc", "", "12x", "99999999999"}) {
    expectUsageError({"segment", "cube.obj", "--clusters", badCount}, "--clusters");
  }
  expectUsageError({"segment", "cube.obj", "--clusters=0"}, "--clusters");
  for (const char* badError : {"0", "-1", "abc", "nan", "inf", "1e-3x"}) {
    expectUsageError({"segment", "cube.obj", "--max-error", badError}, "--max-error");
  }
  expectUsageError({"segment", "cube.obj", "--types", "plane,torus"}, "torus");
  expectUsageError({"segment", "cube.obj", "--types", "plane,,cone"}, "--types");
  expectUsageError({"segment", "cube.obj", "--clusters", "6", "--max-error", "0.01"},
                   "--max-error");
  expectUsageError({"segment", "cube.obj", "other.obj"}, "other.obj");
  expectUsageError({"segment", "cube.obj", "--json"}, "--json");
  expectUsageError({"segment", "cube.obj", "--no-refine=yes"}, "--no-refine");
}

TEST_F(CliTest, RefusesToOverwriteTheInput) {
  const fs::path input = writeFile("cube.obj", kCubeObj);
  expectUsageError({"segment", "cube.obj", "--json", "cube.obj"}, "INPUT");
  expectUsageError({"segment", "cube.obj", "--ply", "./cube.obj"}, "INPUT");
  expectUsageError({"segment", "cube.obj", "--json", "out.x", "--ply", "out.x"}, "same file");
  EXPECT_EQ(readWholeFile(input), kCubeObj);
}

TEST_F(CliTest, UnwritableOutputIsABadInputAndLeavesNoFile) {
  writeFile("cube.obj", kCubeObj);
  const CliResult result = run({"segment", "cube.obj", "--json", "no/such/dir/out.json"});
  ASSERT_TRUE(result.exited);
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_EQ(nonEmptyLines(result.err).size(), 1u) << result.err;
  EXPECT_NE(result.err.find("no/such/dir"), std::string::npos) << result.err;
}

TEST_F(CliTest, InfoOnACube) {
  writeFile("cube.obj", kCubeObj);
  const CliResult result = run({"info", "cube.obj"});
  ASSERT_TRUE(result.exited);
  EXPECT_EQ(result.exitCode, 0) << result.err;
  bool facesLine = false;
  bool verticesLine = false;
  for (const std::string& line : nonEmptyLines(result.out)) {
    std::istringstream words(line);
    std::string key, value;
    words >> key >> value;
    if (key == "faces") facesLine = value == "12";
    if (key == "vertices") verticesLine = value == "8";
  }
  EXPECT_TRUE(facesLine) << result.out;
  EXPECT_TRUE(verticesLine) << result.out;
}

// At a fixed count the output files do not depend on the automatic stop rule.
TEST_F(CliTest, SegmentACubeAtSixClustersWritesJsonAndPly) {
  writeFile("cube.obj", kCubeObj);
  const CliResult result =
      run({"segment", "cube.obj", "--clusters", "6", "--json", "cube.json", "--ply", "cube.ply"});
  ASSERT_TRUE(result.exited);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("6 clusters"), std::string::npos) << result.out;

  // Written atomically: the final files exist, no temporary is left behind.
  EXPECT_FALSE(fs::exists(path("cube.json.tmp")));
  EXPECT_FALSE(fs::exists(path("cube.ply.tmp")));

  std::string problem;
  const std::optional<JsonValue> parsed =
      JsonReader::parse(readWholeFile(path("cube.json")), &problem);
  ASSERT_TRUE(parsed) << problem;
  const JsonValue& json = *parsed;
  for (const char* key : {"version", "input", "bbox_diagonal", "options", "face_labels", "clusters",
                          "stats", "timing"}) {
    EXPECT_TRUE(json.has(key)) << key;
  }
  EXPECT_EQ(json["version"].text, PRIMSEG_VERSION);
  EXPECT_EQ(json["input"]["faces"].number, 12);
  EXPECT_EQ(json["input"]["vertices"].number, 8);
  EXPECT_EQ(json["input"]["components"].number, 1);
  EXPECT_NEAR(json["bbox_diagonal"].number, std::sqrt(3.0), 1e-6);
  EXPECT_EQ(json["options"]["stop"].text, "cluster_count");
  EXPECT_EQ(json["options"]["cluster_count"].number, 6);

  const JsonValue& labels = json["face_labels"];
  ASSERT_TRUE(labels.isArray());
  ASSERT_EQ(labels.items.size(), 12u);
  const JsonValue& clusters = json["clusters"];
  ASSERT_TRUE(clusters.isArray());
  ASSERT_EQ(clusters.items.size(), 6u);
  for (size_t i = 0; i < clusters.items.size(); ++i) {
    const JsonValue& cluster = clusters[i];
    EXPECT_EQ(cluster["id"].number, static_cast<double>(i));
    EXPECT_EQ(cluster["type"].text, "plane");
    EXPECT_EQ(cluster["faces"].number, 2);
    EXPECT_NEAR(cluster["area"].number, 1.0, 1e-9);
    EXPECT_LT(cluster["max_error"].number, 1e-9);
    EXPECT_TRUE(cluster["primitive"].has("normal"));
  }
  // Each quad (two consecutive triangles in input order) is one cluster, all six distinct.
  std::set<double> seen;
  for (size_t quad = 0; quad < 6; ++quad) {
    EXPECT_EQ(labels[2 * quad].number, labels[2 * quad + 1].number) << "quad " << quad;
    seen.insert(labels[2 * quad].number);
  }
  EXPECT_EQ(seen.size(), 6u);

  const std::string ply = readWholeFile(path("cube.ply"));
  const std::string endHeader = "end_header\n";
  const size_t headerEnd = ply.find(endHeader);
  ASSERT_NE(headerEnd, std::string::npos);
  EXPECT_EQ(ply.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_EQ(ply.size(), headerEnd + endHeader.size() + 8 * 12 + 12 * (1 + 12 + 3));
}

TEST_F(CliTest, AutomaticCountOnACubeIsSixPlanes) {
  writeFile("cube.obj", kCubeObj);
  const CliResult result = run({"segment", "cube.obj", "--json", "cube.json"});
  ASSERT_TRUE(result.exited);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::optional<JsonValue> parsed = JsonReader::parse(readWholeFile(path("cube.json")));
  ASSERT_TRUE(parsed);
  EXPECT_EQ((*parsed)["options"]["stop"].text, "automatic");
  const JsonValue& clusters = (*parsed)["clusters"];
  ASSERT_EQ(clusters.items.size(), 6u) << result.out;
  for (const JsonValue& cluster : clusters.items) EXPECT_EQ(cluster["type"].text, "plane");
}

TEST_F(CliTest, JsonToStdoutKeepsStdoutParseable) {
  writeFile("cube.obj", kCubeObj);
  const CliResult result = run({"segment", "cube.obj", "--clusters", "6", "--json", "-"});
  ASSERT_TRUE(result.exited);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  std::string problem;
  const std::optional<JsonValue> parsed = JsonReader::parse(result.out, &problem);
  ASSERT_TRUE(parsed) << problem << "\n" << result.out;
  EXPECT_EQ((*parsed)["options"]["stop"].text, "cluster_count");
  EXPECT_EQ((*parsed)["options"]["cluster_count"].number, 6);
  EXPECT_NE(result.err.find("clusters"), std::string::npos) << result.err;
}
