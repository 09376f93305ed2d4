// OFF reader (Geomview Object File Format, text form).
//
//   OFF                      header; also COFF, NOFF, CNOFF, STOFF... (extra per-vertex values
//   nv nf [ne]               are skipped); counts may follow "OFF" on the same line
//   x y z [...]              nv vertex lines
//   n i0 i1 ... [colour]     nf face lines, 0-based indices, polygons fan-triangulated in place
//
// '#' starts a comment. Each vertex and face is one line; whatever follows the values a line
// needs (colours, normals, texture coordinates) is ignored. Counts in the header are claims:
// nothing is allocated from them beyond what the file's size can hold.
#include <algorithm>
#include <string>
#include <vector>

#include "mesh_readers.h"

namespace primseg {
namespace detail {
namespace {

class OffReader {
 public:
  OffReader(const uint8_t* bytes, size_t size, const std::string& name)
      : scanner_(bytes, size, '#'), size_(size), name_(name) {}

  Expected<TriangleSoup> read() {
    int64_t vertexCount = 0;
    int64_t faceCount = 0;
    if (auto failure = readHeader(&vertexCount, &faceCount)) return *failure;
    // The shortest vertex line ("0 0 0\n") has 6 bytes, the shortest face line 8.
    soup_.positions.reserve(static_cast<size_t>(std::min<int64_t>(vertexCount, size_ / 6)));
    soup_.triangles.reserve(static_cast<size_t>(std::min<int64_t>(faceCount, size_ / 8)));
    for (int64_t i = 0; i < vertexCount; ++i) {
      if (auto failure = readVertex(i, vertexCount)) return *failure;
    }
    for (int64_t j = 0; j < faceCount; ++j) {
      if (auto failure = readFace(j, faceCount)) return *failure;
    }
    if (soup_.triangles.empty()) {
      return lineError(ErrorCode::kNoFaces, name_, 0,
                       "the file has " + std::to_string(vertexCount) + " vertices but no faces");
    }
    return std::move(soup_);
  }

 private:
  MaybeError readHeader(int64_t* vertexCount, int64_t* faceCount) {
    std::string_view token = scanner_.nextToken();
    if (token.size() >= 3 && tokenIs(token.substr(token.size() - 3), "off")) {
      if (auto failure = checkHeaderPrefix(token)) return failure;
      token = scanner_.nextToken();
      if (tokenIs(token, "binary")) {
        return error(ErrorCode::kUnknownFormat, "binary OFF is not supported (only text OFF)");
      }
    } else {
      int64_t ignored;
      if (!parseInteger(token, &ignored)) {  // the header keyword is optional in old files
        return error(ErrorCode::kParseError,
                     "expected the 'OFF' header, found " + quoteToken(token));
      }
    }
    if (auto failure = readCount(token, "vertex count", vertexCount)) return failure;
    if (auto failure = readCount(scanner_.nextToken(), "face count", faceCount)) return failure;
    scanner_.skipRestOfLine();  // the edge count, when present, is not needed
    return std::nullopt;
  }

  MaybeError checkHeaderPrefix(std::string_view header) {
    const std::string_view prefix = header.substr(0, header.size() - 3);
    for (const char c : prefix) {
      if (c == '4') {
        return error(ErrorCode::kUnknownFormat,
                     quoteToken(header) + ": 4-dimensional OFF is not supported");
      }
      if (c == 'n') {
        return error(ErrorCode::kUnknownFormat,
                     quoteToken(header) + ": n-dimensional OFF is not supported");
      }
      if (c != 'C' && c != 'N' && c != 'S' && c != 'T') {
        return error(ErrorCode::kParseError, "unknown OFF header " + quoteToken(header));
      }
    }
    return std::nullopt;
  }

  MaybeError readCount(std::string_view token, const char* what, int64_t* count) {
    if (token.empty()) {
      return error(ErrorCode::kTruncated, std::string("file ends before the ") + what);
    }
    if (!parseInteger(token, count) || *count < 0 || *count > int64_t(UINT32_MAX)) {
      return error(ErrorCode::kParseError,
                   std::string("invalid ") + what + " " + quoteToken(token) + " in the header");
    }
    return std::nullopt;
  }

  MaybeError readVertex(int64_t index, int64_t vertexCount) {
    Eigen::Vector3d position;
    for (int i = 0; i < 3; ++i) {
      const std::string_view token = i == 0 ? scanner_.nextToken() : scanner_.nextTokenOnLine();
      if (token.empty()) {
        if (i == 0) {
          return error(ErrorCode::kTruncated, "file ends after " + std::to_string(index) + " of " +
                                                  std::to_string(vertexCount) + " vertices");
        }
        return error(
            ErrorCode::kParseError,
            "vertex " + std::to_string(index) + " needs 3 coordinates, found " + std::to_string(i));
      }
      if (!parseDouble(token, &position[i])) {
        return error(ErrorCode::kParseError, quoteToken(token) + " is not a number");
      }
    }
    if (!position.allFinite()) {
      return error(ErrorCode::kNonFiniteCoordinate,
                   "vertex " + std::to_string(index) + " has a non-finite coordinate");
    }
    soup_.positions.push_back(position);
    scanner_.skipRestOfLine();
    return std::nullopt;
  }

  MaybeError readFace(int64_t index, int64_t faceCount) {
    const std::string_view countToken = scanner_.nextToken();
    if (countToken.empty()) {
      return error(ErrorCode::kTruncated, "file ends after " + std::to_string(index) + " of " +
                                              std::to_string(faceCount) + " faces");
    }
    int64_t cornerCount = 0;
    if (!parseInteger(countToken, &cornerCount)) {
      return error(ErrorCode::kParseError, "expected the corner count of face " +
                                               std::to_string(index) + ", found " +
                                               quoteToken(countToken));
    }
    if (cornerCount < 3) {
      return error(ErrorCode::kParseError, "face " + std::to_string(index) + " has " +
                                               std::to_string(cornerCount) +
                                               " corners, at least 3 are needed");
    }
    corners_.clear();
    const int64_t vertexCount = static_cast<int64_t>(soup_.positions.size());
    for (int64_t k = 0; k < cornerCount; ++k) {
      const std::string_view token = scanner_.nextTokenOnLine();
      if (token.empty()) {
        return error(ErrorCode::kParseError, "face " + std::to_string(index) + " claims " +
                                                 std::to_string(cornerCount) +
                                                 " corners but the line has " + std::to_string(k));
      }
      int64_t vertex = 0;
      if (!parseInteger(token, &vertex)) {
        return error(ErrorCode::kParseError, quoteToken(token) + " is not a vertex index");
      }
      if (vertex < 0 || vertex >= vertexCount) {
        return error(ErrorCode::kIndexOutOfRange,
                     "face index " + std::to_string(vertex) + " is out of range (the file has " +
                         std::to_string(vertexCount) + " vertices, OFF indices start at 0)");
      }
      corners_.push_back(static_cast<uint32_t>(vertex));
    }
    for (size_t k = 1; k + 1 < corners_.size(); ++k) {
      soup_.triangles.push_back({corners_[0], corners_[k], corners_[k + 1]});
    }
    scanner_.skipRestOfLine();  // optional face colour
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
};

}  // namespace

Expected<TriangleSoup> readOff(const uint8_t* bytes, size_t size, const std::string& name) {
  return OffReader(bytes, size, name).read();
}

}  // namespace detail
}  // namespace primseg
