// Wavefront OBJ reader: `v x y z [w]` and `f` lines; everything else (vn, vt, g, o, usemtl, s,
// mtllib, l, p, comments) is skipped. Corners may be `v`, `v/vt`, `v//vn` or `v/vt/vn`, indices
// 1-based or negative (relative to the vertices read so far). A polygon with n corners becomes
// n-2 consecutive triangles (a fan from its first corner), so triangle order = `f` line order.
#include <string>
#include <vector>

#include "mesh_readers.h"

namespace primseg {
namespace detail {
namespace {

class ObjReader {
 public:
  ObjReader(const uint8_t* bytes, size_t size, const std::string& name)
      : scanner_(bytes, size, '#'), size_(size), name_(name) {}

  Expected<TriangleSoup> read() {
    // A vertex line takes at least 8 bytes and a face line at least 8; never trust more.
    soup_.positions.reserve(size_ / 64);
    soup_.triangles.reserve(size_ / 64);
    for (;;) {
      const std::string_view keyword = scanner_.nextToken();
      if (keyword.empty()) break;
      if (keyword == "v") {
        if (auto error = readVertex()) return *error;
      } else if (keyword == "f") {
        if (auto error = readFace()) return *error;
      }
      scanner_.skipRestOfLine();
    }
    // Positive indices may point forward (a few exporters write faces first); check them now.
    if (largestForwardIndex_ > soup_.positions.size()) {
      return lineError(ErrorCode::kIndexOutOfRange, name_, largestForwardIndexLine_,
                       "face index " + std::to_string(largestForwardIndex_) +
                           " is out of range (the file has " +
                           std::to_string(soup_.positions.size()) + " vertices)");
    }
    if (soup_.triangles.empty()) {
      if (soup_.positions.empty()) {
        return lineError(ErrorCode::kNoFaces, name_, 0,
                         "no vertices and no faces found (no 'v' or 'f' lines)");
      }
      return lineError(
          ErrorCode::kNoFaces, name_, 0,
          "the file has " + std::to_string(soup_.positions.size()) + " vertices but no faces");
    }
    return std::move(soup_);
  }

 private:
  MaybeError readVertex() {
    Eigen::Vector3d position;
    for (int i = 0; i < 3; ++i) {
      const std::string_view token = scanner_.nextTokenOnLine();
      if (token.empty()) {
        return error(ErrorCode::kParseError,
                     "vertex needs 3 coordinates, found " + std::to_string(i));
      }
      if (!parseDouble(token, &position[i])) {
        return error(ErrorCode::kParseError, quoteToken(token) + " is not a number");
      }
    }
    if (!position.allFinite()) {
      return error(
          ErrorCode::kNonFiniteCoordinate,
          "vertex " + std::to_string(soup_.positions.size() + 1) + " has a non-finite coordinate");
    }
    // An optional w (and the vertex colours some tools append) are ignored.
    soup_.positions.push_back(position);
    return std::nullopt;
  }

  MaybeError readFace() {
    corners_.clear();
    for (;;) {
      const std::string_view token = scanner_.nextTokenOnLine();
      if (token.empty()) break;
      uint32_t vertex = 0;
      if (auto failure = parseCorner(token, &vertex)) return failure;
      corners_.push_back(vertex);
    }
    if (corners_.size() < 3) {
      return error(ErrorCode::kParseError, "face has " + std::to_string(corners_.size()) +
                                               " corners, at least 3 are needed");
    }
    for (size_t k = 1; k + 1 < corners_.size(); ++k) {
      soup_.triangles.push_back({corners_[0], corners_[k], corners_[k + 1]});
    }
    return std::nullopt;
  }

  /// "7", "7/2", "7//3", "7/2/3", "-1": the position index, made 0-based.
  MaybeError parseCorner(std::string_view token, uint32_t* vertex) {
    const size_t slash = token.find('/');
    const std::string_view indexText = token.substr(0, slash);
    int64_t index = 0;
    if (!parseInteger(indexText, &index)) {
      return error(ErrorCode::kParseError,
                   "face corner " + quoteToken(token) + " does not start with a vertex index");
    }
    if (slash != std::string_view::npos) {
      for (const char c : token.substr(slash)) {
        if (c != '/' && c != '-' && (c < '0' || c > '9')) {
          return error(ErrorCode::kParseError,
                       "face corner " + quoteToken(token) + " is not of the form v/vt/vn");
        }
      }
    }
    const int64_t known = static_cast<int64_t>(soup_.positions.size());
    if (index == 0) {
      return error(ErrorCode::kIndexOutOfRange,
                   "face index 0 is not valid (OBJ indices start at 1)");
    }
    if (index < 0) {
      if (-index > known) {
        return error(ErrorCode::kIndexOutOfRange,
                     "relative face index " + std::to_string(index) + " is out of range (only " +
                         std::to_string(known) + " vertices read so far)");
      }
      *vertex = static_cast<uint32_t>(known + index);
      return std::nullopt;
    }
    if (index > static_cast<int64_t>(UINT32_MAX)) {
      return error(ErrorCode::kIndexOutOfRange,
                   "face index " + std::to_string(index) + " is out of range");
    }
    if (index > known && static_cast<uint64_t>(index) > largestForwardIndex_) {
      largestForwardIndex_ = static_cast<uint64_t>(index);
      largestForwardIndexLine_ = scanner_.line();
    }
    *vertex = static_cast<uint32_t>(index - 1);
    return std::nullopt;
  }

  Error error(ErrorCode code, const std::string& message) const {
    return lineError(code, name_, scanner_.line(), message);
  }

  TextScanner scanner_;
  size_t size_;
  const std::string& name_;
  TriangleSoup soup_;
  std::vector<uint32_t> corners_;
  uint64_t largestForwardIndex_ = 0;
  size_t largestForwardIndexLine_ = 0;
};

}  // namespace

Expected<TriangleSoup> readObj(const uint8_t* bytes, size_t size, const std::string& name) {
  return ObjReader(bytes, size, name).read();
}

}  // namespace detail
}  // namespace primseg
