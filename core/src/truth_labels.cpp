// Reader of ABC-style YAML ground truth (ABC `*_features_*.yml` and the derived `*.labels.yml`,
// see shared/data/SOURCES.md "Ground-truth label formats").
//
// A full YAML library would be a dependency for a handful of constructs, so this is a small
// parser of exactly the subset those files use: block mappings and sequences by indentation
// (`- key: value` items included), flow sequences `[1, 2]` that may span lines, plain and quoted
// scalars, comments and a leading `---`. Anything else (anchors, tags, flow mappings, block
// scalars) is rejected with the line, never guessed.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "primseg/evaluation.h"

namespace primseg {
namespace {

struct YamlNode {
  enum class Kind { kNull, kScalar, kSequence, kMapping };
  Kind kind = Kind::kNull;
  std::string scalar;
  std::vector<YamlNode> items;    // kSequence
  std::vector<std::string> keys;  // kMapping, parallel to `values`
  std::vector<YamlNode> values;
  uint32_t line = 0;  // 1-based

  const YamlNode* find(const std::string& key) const {
    for (size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == key) return &values[i];
    return nullptr;
  }
};

class YamlSubsetParser {
 public:
  YamlSubsetParser(const std::string& text, const std::string& name) : name_(name) {
    splitLines(text);
  }

  Expected<YamlNode> parseDocument() {
    if (error_) return *error_;
    YamlNode root;
    if (lines_.empty()) return fail(1, "no YAML content");
    root.line = lines_[0].number;
    if (!parseNodeAt(root)) return *error_;
    if (pos_ < lines_.size()) {
      if (root.kind == YamlNode::Kind::kScalar)
        return fail(root.line, "expected 'key: value' (not a YAML label file?)");
      return fail(lines_[pos_].number, "unexpected content (bad indentation?)");
    }
    return root;
  }

 private:
  struct Line {
    size_t indent;
    std::string content;  // without indentation, comment and trailing blanks
    uint32_t number;
  };

  Error fail(uint32_t line, const std::string& message) {
    Error error{ErrorCode::kInvalidTruth, name_ + ":" + std::to_string(line) + ": " + message};
    if (!error_) error_ = error;
    return error;
  }

  void splitLines(const std::string& text) {
    size_t start = 0;
    uint32_t number = 0;
    while (start < text.size() && !error_) {
      size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string raw = text.substr(start, end - start);
      start = end + 1;
      ++number;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      size_t indent = 0;
      while (indent < raw.size() && raw[indent] == ' ') ++indent;
      if (indent < raw.size() && raw[indent] == '\t') {
        fail(number, "tab character in indentation");
        return;
      }
      std::string content = stripComment(raw.substr(indent));
      if (content.empty()) continue;
      if (indent == 0 && (content == "---" || content[0] == '%')) continue;
      if (indent == 0 && content == "...") break;
      if (content.find('\0') != std::string::npos) {
        fail(number, "NUL byte (not a text file?)");
        return;
      }
      lines_.push_back({indent, content, number});
    }
  }

  // A '#' starts a comment at the start of the content or after a blank, outside quotes.
  static std::string stripComment(const std::string& s) {
    char quote = 0;
    size_t end = s.size();
    for (size_t i = 0; i < s.size(); ++i) {
      const char c = s[i];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '\'' || c == '"') {
        if (i == 0 || s[i - 1] == ' ' || s[i - 1] == '[' || s[i - 1] == ',' || s[i - 1] == ':')
          quote = c;
      } else if (c == '#' && (i == 0 || s[i - 1] == ' ' || s[i - 1] == '\t')) {
        end = i;
        break;
      }
    }
    while (end > 0 && (s[end - 1] == ' ' || s[end - 1] == '\t')) --end;
    return s.substr(0, end);
  }

  static bool isSequenceItem(const std::string& content) {
    return content == "-" || (content.size() >= 2 && content[0] == '-' && content[1] == ' ');
  }

  // Position of the ':' that separates a mapping key from its value, or npos.
  static size_t findMappingColon(const std::string& content) {
    if (content.empty() || content[0] == '[' || content[0] == '{') return std::string::npos;
    char quote = 0;
    for (size_t i = 0; i < content.size(); ++i) {
      const char c = content[i];
      if (quote) {
        if (c == quote) quote = 0;
      } else if ((c == '\'' || c == '"') && i == 0) {
        quote = c;
      } else if (c == ':' && (i + 1 == content.size() || content[i + 1] == ' ')) {
        return i;
      }
    }
    return std::string::npos;
  }

  bool rejectUnsupported(const std::string& text, uint32_t line) {
    const char c = text.empty() ? 0 : text[0];
    if (c == '&' || c == '*' || c == '!') {
      fail(line, "YAML anchors, aliases and tags are not supported");
      return false;
    }
    if (c == '|' || c == '>') {
      fail(line, "YAML block scalars are not supported");
      return false;
    }
    if (c == '{') {
      fail(line, "YAML flow mappings are not supported");
      return false;
    }
    return true;
  }

  // Nesting deeper than any label file needs is rejected, so hostile input cannot exhaust the
  // stack through the recursion below.
  static constexpr int kMaxDepth = 64;

  bool enter(uint32_t line) {
    if (++depth_ <= kMaxDepth) return true;
    fail(line, "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    return false;
  }

  // Parses the block node that starts at lines_[pos_].
  bool parseNodeAt(YamlNode& out) {
    if (!enter(lines_[pos_].number)) return false;
    const bool parsed = parseNodeAtUnguarded(out);
    --depth_;
    return parsed;
  }

  bool parseNodeAtUnguarded(YamlNode& out) {
    const Line& line = lines_[pos_];
    out.line = line.number;
    if (isSequenceItem(line.content)) return parseSequence(line.indent, out);
    if (findMappingColon(line.content) != std::string::npos) return parseMapping(line.indent, out);
    const size_t indent = line.indent;
    const uint32_t number = line.number;
    const std::string text = line.content;
    ++pos_;
    return parseInlineValue(text, number, indent, out);
  }

  bool parseSequence(size_t indent, YamlNode& out) {
    out.kind = YamlNode::Kind::kSequence;
    while (pos_ < lines_.size() && lines_[pos_].indent == indent &&
           isSequenceItem(lines_[pos_].content)) {
      Line& line = lines_[pos_];
      YamlNode item;
      item.line = line.number;
      size_t restStart = 1;
      while (restStart < line.content.size() && line.content[restStart] == ' ') ++restStart;
      if (restStart >= line.content.size()) {
        ++pos_;
        if (pos_ < lines_.size() && lines_[pos_].indent > indent && !parseNodeAt(item))
          return false;
      } else {
        // "- key: v" or "- 12": the rest is a node indented to where it starts.
        line.indent = indent + restStart;
        line.content = line.content.substr(restStart);
        if (!parseNodeAt(item)) return false;
      }
      out.items.push_back(std::move(item));
      if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
        fail(lines_[pos_].number, "unexpected indentation");
        return false;
      }
    }
    return true;
  }

  bool parseMapping(size_t indent, YamlNode& out) {
    out.kind = YamlNode::Kind::kMapping;
    while (pos_ < lines_.size() && lines_[pos_].indent == indent &&
           !isSequenceItem(lines_[pos_].content)) {
      const Line& line = lines_[pos_];
      const uint32_t number = line.number;
      const size_t colon = findMappingColon(line.content);
      if (colon == std::string::npos) {
        fail(number, "expected 'key: value', got '" + abbreviate(line.content) + "'");
        return false;
      }
      std::string key;
      if (!unquoteScalar(trim(line.content.substr(0, colon)), number, key)) return false;
      if (out.find(key)) {
        fail(number, "duplicate key '" + key + "'");
        return false;
      }
      const std::string rest = trim(line.content.substr(colon + 1));
      ++pos_;
      YamlNode value;
      value.line = number;
      if (rest.empty()) {
        if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
          if (!parseNodeAt(value)) return false;
        } else if (pos_ < lines_.size() && lines_[pos_].indent == indent &&
                   isSequenceItem(lines_[pos_].content)) {
          // YAML lets a mapping's sequence value sit at the key's own indentation.
          if (!parseSequence(indent, value)) return false;
        }
      } else if (!parseInlineValue(rest, number, indent, value)) {
        return false;
      }
      out.keys.push_back(std::move(key));
      out.values.push_back(std::move(value));
      if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
        fail(lines_[pos_].number, "unexpected indentation");
        return false;
      }
    }
    return true;
  }

  // A scalar or a flow sequence; a flow sequence may continue on following, deeper lines.
  bool parseInlineValue(std::string text, uint32_t number, size_t ownerIndent, YamlNode& out) {
    out.line = number;
    if (!rejectUnsupported(text, number)) return false;
    if (text[0] != '[') {
      out.kind = YamlNode::Kind::kScalar;
      return unquoteScalar(text, number, out.scalar);
    }
    FlowBracketScan scan;
    scan.feed(text);
    while (scan.depth > 0) {
      if (pos_ >= lines_.size() || lines_[pos_].indent <= ownerIndent) {
        fail(number, "unterminated flow sequence '['");
        return false;
      }
      text += ' ';
      text += lines_[pos_].content;
      scan.feed(lines_[pos_].content);  // only the new part: long lists stay linear
      ++pos_;
    }
    size_t i = 0;
    if (!parseFlowSequence(text, i, number, out)) return false;
    skipBlanks(text, i);
    if (i != text.size()) {
      fail(number, "unexpected text after flow sequence: '" + abbreviate(text.substr(i)) + "'");
      return false;
    }
    return true;
  }

  // Bracket depth of a flow sequence read so far (quotes respected), fed line by line.
  struct FlowBracketScan {
    int depth = 0;
    char quote = 0;
    void feed(const std::string& text) {
      for (char c : text) {
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '\'' || c == '"') {
          quote = c;
        } else if (c == '[') {
          ++depth;
        } else if (c == ']') {
          --depth;
        }
      }
    }
  };

  bool parseFlowSequence(const std::string& text, size_t& i, uint32_t number, YamlNode& out) {
    if (!enter(number)) return false;
    const bool parsed = parseFlowSequenceUnguarded(text, i, number, out);
    --depth_;
    return parsed;
  }

  bool parseFlowSequenceUnguarded(const std::string& text, size_t& i, uint32_t number,
                                  YamlNode& out) {
    out.kind = YamlNode::Kind::kSequence;
    out.line = number;
    ++i;  // '['
    while (true) {
      skipBlanks(text, i);
      if (i >= text.size()) {
        fail(number, "unterminated flow sequence '['");
        return false;
      }
      if (text[i] == ']') {
        ++i;
        return true;
      }
      YamlNode item;
      item.line = number;
      if (text[i] == '[') {
        if (!parseFlowSequence(text, i, number, item)) return false;
      } else if (text[i] == '{') {
        fail(number, "YAML flow mappings are not supported");
        return false;
      } else {
        const size_t start = i;
        char quote = 0;
        while (i < text.size()) {
          const char c = text[i];
          if (quote) {
            if (c == quote) quote = 0;
          } else if (c == '\'' || c == '"') {
            quote = c;
          } else if (c == ',' || c == ']' || c == '[') {
            break;
          }
          ++i;
        }
        const std::string token = trim(text.substr(start, i - start));
        if (token.empty()) {
          fail(number, "empty element in flow sequence");
          return false;
        }
        item.kind = YamlNode::Kind::kScalar;
        if (!unquoteScalar(token, number, item.scalar)) return false;
      }
      out.items.push_back(std::move(item));
      skipBlanks(text, i);
      if (i < text.size() && text[i] == ',') {
        ++i;
      } else if (i < text.size() && text[i] == ']') {
        ++i;
        return true;
      } else {
        fail(number, "expected ',' or ']' in flow sequence");
        return false;
      }
    }
  }

  bool unquoteScalar(const std::string& text, uint32_t number, std::string& out) {
    if (text.empty() || (text[0] != '\'' && text[0] != '"')) {
      if (!rejectUnsupported(text, number)) return false;
      out = text;
      return true;
    }
    const char quote = text[0];
    out.clear();
    size_t i = 1;
    for (; i < text.size(); ++i) {
      const char c = text[i];
      if (c == quote) {
        if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
          out += '\'';
          ++i;
          continue;
        }
        break;
      }
      if (quote == '"' && c == '\\' && i + 1 < text.size()) {
        const char escaped = text[++i];
        out += escaped == 'n' ? '\n' : escaped == 't' ? '\t' : escaped;
        continue;
      }
      out += c;
    }
    if (i >= text.size()) {
      fail(number, "unterminated quoted string");
      return false;
    }
    if (i + 1 != text.size()) {
      fail(number, "unexpected text after quoted string");
      return false;
    }
    return true;
  }

  static void skipBlanks(const std::string& text, size_t& i) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  }

  static std::string trim(const std::string& s) {
    size_t begin = 0;
    size_t end = s.size();
    while (begin < end && (s[begin] == ' ' || s[begin] == '\t')) ++begin;
    while (end > begin && (s[end - 1] == ' ' || s[end - 1] == '\t')) --end;
    return s.substr(begin, end - begin);
  }

  static std::string abbreviate(const std::string& s) {
    return s.size() <= 40 ? s : s.substr(0, 37) + "...";
  }

  std::string name_;
  std::vector<Line> lines_;
  size_t pos_ = 0;
  int depth_ = 0;
  std::optional<Error> error_;
};

// ---- From the YAML tree to the ground truth ---------------------------------------------------

class TruthBuilder {
 public:
  explicit TruthBuilder(const std::string& name) : name_(name) {}

  Error fail(uint32_t line, const std::string& message) const {
    return Error{ErrorCode::kInvalidTruth, name_ + ":" + std::to_string(line) + ": " + message};
  }

  bool number(const YamlNode& node, const std::string& what, double& out, Error& error) const {
    if (node.kind != YamlNode::Kind::kScalar || node.scalar.empty()) {
      error = fail(node.line, what + ": expected a number");
      return false;
    }
    const char* begin = node.scalar.c_str();
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(begin, &end);
    if (end != begin + node.scalar.size() || !std::isfinite(value)) {
      error = fail(node.line, what + ": '" + node.scalar + "' is not a finite number");
      return false;
    }
    out = value;
    return true;
  }

  bool vector3(const YamlNode& node, const std::string& what, Eigen::Vector3d& out,
               Error& error) const {
    if (node.kind != YamlNode::Kind::kSequence || node.items.size() != 3) {
      error = fail(node.line, what + ": expected a list of 3 numbers");
      return false;
    }
    for (int k = 0; k < 3; ++k)
      if (!number(node.items[static_cast<size_t>(k)], what, out[k], error)) return false;
    return true;
  }

  bool faceIndex(const YamlNode& node, size_t faceCount, uint32_t& out, Error& error) const {
    const std::string& s = node.scalar;
    bool digits = node.kind == YamlNode::Kind::kScalar && !s.empty() && s.size() <= 10;
    for (char c : s) digits = digits && std::isdigit(static_cast<unsigned char>(c));
    if (!digits) {
      error = fail(node.line, "face_indices: '" + s + "' is not a non-negative integer");
      return false;
    }
    const unsigned long long value = std::strtoull(s.c_str(), nullptr, 10);
    if (value >= faceCount) {
      error = fail(node.line, "face index " + s + " is out of range (the mesh has " +
                                  std::to_string(faceCount) + " faces)");
      return false;
    }
    out = static_cast<uint32_t>(value);
    return true;
  }

 private:
  std::string name_;
};

std::optional<PrimitiveType> targetTypeFromName(const std::string& name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "plane") return PrimitiveType::kPlane;
  if (lower == "cylinder") return PrimitiveType::kCylinder;
  if (lower == "sphere") return PrimitiveType::kSphere;
  if (lower == "cone") return PrimitiveType::kCone;
  return std::nullopt;
}

}  // namespace

Expected<GroundTruth> parseGroundTruth(const std::string& text, const std::string& nameForMessages,
                                       size_t faceCount, const std::vector<double>& faceAreas) {
  Expected<YamlNode> parsed = YamlSubsetParser(text, nameForMessages).parseDocument();
  if (!parsed.ok()) return parsed.error();
  const YamlNode& root = parsed.value();
  const TruthBuilder builder(nameForMessages);
  Error error;

  if (root.kind != YamlNode::Kind::kMapping)
    return builder.fail(root.line, "expected a mapping with a 'surfaces:' list at the top level");
  const YamlNode* surfacesNode = root.find("surfaces");
  if (!surfacesNode) return builder.fail(root.line, "no 'surfaces:' list in the file");
  if (surfacesNode->kind != YamlNode::Kind::kSequence || surfacesNode->items.empty())
    return builder.fail(surfacesNode->line, "'surfaces' must be a non-empty list");

  GroundTruth truth;
  if (const YamlNode* scaleNode = root.find("mesh_to_step_scale")) {
    if (!builder.number(*scaleNode, "mesh_to_step_scale", truth.meshToFileScale, error))
      return error;
    if (!(truth.meshToFileScale > 0.0))
      return builder.fail(scaleNode->line, "mesh_to_step_scale must be positive");
  }
  const double toMesh = 1.0 / truth.meshToFileScale;

  truth.faceSurface.assign(faceCount, kNoTruthLabel);
  std::vector<uint32_t> claimLine(faceCount, 0);
  for (size_t k = 0; k < surfacesNode->items.size(); ++k) {
    const YamlNode& item = surfacesNode->items[k];
    const std::string label = "surface " + std::to_string(k);
    if (item.kind != YamlNode::Kind::kMapping)
      return builder.fail(item.line, label + ": expected a mapping with 'type' and 'face_indices'");
    TruthSurface surface;
    surface.sourceLine = item.line;
    surface.sourceSurfaces.push_back(static_cast<uint32_t>(k));

    const YamlNode* typeNode = item.find("type");
    if (!typeNode || typeNode->kind != YamlNode::Kind::kScalar || typeNode->scalar.empty())
      return builder.fail(item.line, label + ": missing 'type'");
    surface.typeName = typeNode->scalar;
    surface.type = targetTypeFromName(surface.typeName);

    if (const YamlNode* node = item.find("location")) {
      if (!builder.vector3(*node, "location", surface.location, error)) return error;
      surface.location *= toMesh;
      surface.hasLocation = true;
    }
    if (const YamlNode* node = item.find("z_axis")) {
      if (!builder.vector3(*node, "z_axis", surface.axis, error)) return error;
      const double length = surface.axis.norm();
      if (!(length > 0.0)) return builder.fail(node->line, "z_axis has zero length");
      surface.axis /= length;
      surface.hasAxis = true;
    }
    if (const YamlNode* node = item.find("apex")) {
      if (!builder.vector3(*node, "apex", surface.apex, error)) return error;
      surface.apex *= toMesh;
      surface.hasApex = true;
    }
    if (const YamlNode* node = item.find("radius")) {
      if (!builder.number(*node, "radius", surface.radius, error)) return error;
      surface.radius *= toMesh;
      surface.hasRadius = true;
    }
    if (const YamlNode* node = item.find("angle")) {
      if (!builder.number(*node, "angle", surface.angle, error)) return error;
      surface.hasAngle = true;
    }

    const YamlNode* facesNode = item.find("face_indices");
    if (!facesNode) return builder.fail(item.line, label + ": missing 'face_indices'");
    if (facesNode->kind == YamlNode::Kind::kSequence) {
      surface.faces.reserve(facesNode->items.size());
      for (const YamlNode& indexNode : facesNode->items) {
        uint32_t face = 0;
        if (!builder.faceIndex(indexNode, faceCount, face, error)) return error;
        if (truth.faceSurface[face] != kNoTruthLabel) {
          const uint32_t other = truth.faceSurface[face];
          return builder.fail(indexNode.line,
                              "face " + std::to_string(face) + " is claimed by surface " +
                                  std::to_string(other) + " (line " +
                                  std::to_string(claimLine[face]) + ") and by " + label);
        }
        truth.faceSurface[face] = static_cast<uint32_t>(k);
        claimLine[face] = indexNode.line;
        surface.faces.push_back(face);
      }
    } else if (facesNode->kind != YamlNode::Kind::kNull) {
      return builder.fail(facesNode->line, label + ": 'face_indices' must be a list");
    }
    std::sort(surface.faces.begin(), surface.faces.end());
    if (faceAreas.size() == faceCount)
      for (uint32_t face : surface.faces) surface.area += faceAreas[face];
    truth.surfaces.push_back(std::move(surface));
  }
  truth.unlabelledFaces = static_cast<size_t>(
      std::count(truth.faceSurface.begin(), truth.faceSurface.end(), kNoTruthLabel));
  return truth;
}

Expected<GroundTruth> readGroundTruthFile(const std::string& path, const Mesh& mesh) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return Error{ErrorCode::kFileNotFound, path + ": cannot open ground-truth file"};
  std::string text;
  char buffer[1 << 16];
  size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, got);
  const bool readFailed = std::ferror(file) != 0;
  std::fclose(file);
  if (readFailed)
    return Error{ErrorCode::kNotAFile, path + ": cannot read (a directory or not a regular file?)"};
  if (text.empty()) return Error{ErrorCode::kEmptyFile, path + ": ground-truth file is empty"};
  return parseGroundTruth(text, path, mesh.faceCount(), mesh.faceAreas);
}

}  // namespace primseg
