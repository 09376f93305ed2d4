// STL reader, binary and ASCII.
//
// Binary or ASCII is decided by size, not by the word "solid": a binary file is exactly
// 84 + 50·n bytes, n being the count at byte 80, and many binary exporters start their 80-byte
// header with "solid". A file of another size is read as ASCII only if it starts with "solid"
// and looks like text; otherwise it is reported as a binary file of the wrong size.
#include <cmath>
#include <cstring>
#include <string>

#include "mesh_readers.h"

namespace primseg {
namespace detail {
namespace {

constexpr size_t kBinaryHeaderBytes = 84;
constexpr size_t kBinaryFacetBytes = 50;

bool startsWithSolid(const uint8_t* bytes, size_t size) {
  size_t i = 0;
  while (i < size && isLineSpace(bytes[i])) ++i;
  return size - i >= 5 && std::memcmp(bytes + i, "solid", 5) == 0;
}

/// Text has no control bytes other than whitespace; binary facets are full of zero bytes.
bool looksLikeText(const uint8_t* bytes, size_t size) {
  const size_t checked = size < 4096 ? size : 4096;
  for (size_t i = 0; i < checked; ++i) {
    const uint8_t c = bytes[i];
    if (c < 0x20 && c != '\n' && !isLineSpace(c)) return false;
  }
  return true;
}

uint32_t readUint32(const uint8_t* bytes) {
  return static_cast<uint32_t>(bytes[0]) | (static_cast<uint32_t>(bytes[1]) << 8) |
         (static_cast<uint32_t>(bytes[2]) << 16) | (static_cast<uint32_t>(bytes[3]) << 24);
}

float readFloat(const uint8_t* bytes) {
  const uint32_t bits = readUint32(bytes);  // STL is little-endian whatever the host is
  float value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

Expected<TriangleSoup> readBinaryStl(const uint8_t* bytes, size_t triangleCount,
                                     const std::string& name) {
  if (triangleCount == 0) {
    return lineError(ErrorCode::kNoFaces, name, 0, "binary STL with 0 triangles");
  }
  TriangleSoup soup;
  soup.positions.reserve(3 * triangleCount);
  soup.triangles.reserve(triangleCount);
  for (size_t t = 0; t < triangleCount; ++t) {
    const size_t facetOffset = kBinaryHeaderBytes + kBinaryFacetBytes * t;
    const uint8_t* corner = bytes + facetOffset + 12;  // skip the facet normal
    const uint32_t first = static_cast<uint32_t>(soup.positions.size());
    for (int k = 0; k < 3; ++k, corner += 12) {
      const Eigen::Vector3d position(readFloat(corner), readFloat(corner + 4),
                                     readFloat(corner + 8));
      if (!position.allFinite()) {
        return lineError(ErrorCode::kNonFiniteCoordinate, name, 0,
                         "triangle " + std::to_string(t) + " vertex " + std::to_string(k) +
                             " (byte offset " +
                             std::to_string(static_cast<size_t>(corner - bytes)) +
                             ") has a non-finite coordinate");
      }
      soup.positions.push_back(position);
    }
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  return soup;
}

/// Reads one ASCII STL: solid name / facet normal n n n / outer loop / vertex x y z (3 or more) /
/// endloop / endfacet ... / endsolid name; several solids may follow each other.
class AsciiStlReader {
 public:
  AsciiStlReader(const uint8_t* bytes, size_t size, const std::string& name)
      : scanner_(bytes, size), name_(name) {}

  Expected<TriangleSoup> read() {
    // Each facet takes at least ~100 bytes of text; reserve for that, never from a claim.
    std::string_view token = scanner_.nextToken();
    if (!tokenIs(token, "solid")) return parseError("expected 'solid', found " + quoteToken(token));
    scanner_.skipRestOfLine();
    for (;;) {
      token = scanner_.nextToken();
      if (token.empty()) {
        return Error{lineError(ErrorCode::kTruncated, name_, scanner_.line(),
                               "file ends before 'endsolid'")};
      }
      if (tokenIs(token, "endsolid")) {
        scanner_.skipRestOfLine();
        token = scanner_.nextToken();
        if (token.empty()) break;
        if (!tokenIs(token, "solid")) {
          return parseError("expected 'solid' or the end of the file after 'endsolid', found " +
                            quoteToken(token));
        }
        scanner_.skipRestOfLine();
        continue;
      }
      if (!tokenIs(token, "facet")) {
        return parseError("expected 'facet' or 'endsolid', found " + quoteToken(token));
      }
      if (auto error = readFacet()) return *error;
    }
    if (soup_.triangles.empty()) {
      return lineError(ErrorCode::kNoFaces, name_, 0, "ASCII STL without any facet");
    }
    return std::move(soup_);
  }

 private:
  // Returns an error, or nothing when the facet was read.
  MaybeError readFacet() {
    if (auto error = expect("normal")) return error;
    for (int i = 0; i < 3; ++i) {
      // Normals are recomputed from the vertices; some exporters write "nan" for degenerate
      // facets, so any number is accepted here.
      double ignored;
      if (auto error = readNumber(&ignored)) return error;
    }
    if (auto error = expect("outer")) return error;
    if (auto error = expect("loop")) return error;
    const uint32_t first = static_cast<uint32_t>(soup_.positions.size());
    size_t cornerCount = 0;
    std::string_view token;
    for (;;) {
      token = scanner_.nextToken();
      if (!tokenIs(token, "vertex")) break;
      Eigen::Vector3d position;
      for (int i = 0; i < 3; ++i) {
        if (auto error = readNumber(&position[i])) return error;
      }
      if (!position.allFinite()) {
        return lineError(ErrorCode::kNonFiniteCoordinate, name_, scanner_.line(),
                         "vertex has a non-finite coordinate");
      }
      soup_.positions.push_back(position);
      ++cornerCount;
    }
    if (token.empty()) return truncated("file ends inside a facet");
    if (!tokenIs(token, "endloop")) {
      return lineError(ErrorCode::kParseError, name_, scanner_.line(),
                       "expected 'vertex' or 'endloop', found " + quoteToken(token));
    }
    if (cornerCount < 3) {
      return lineError(
          ErrorCode::kParseError, name_, scanner_.line(),
          "facet has " + std::to_string(cornerCount) + " vertices, at least 3 are needed");
    }
    // A polygon facet (rare) becomes a fan of consecutive triangles, in place.
    for (size_t k = 1; k + 1 < cornerCount; ++k) {
      soup_.triangles.push_back(
          {first, first + static_cast<uint32_t>(k), first + static_cast<uint32_t>(k + 1)});
    }
    return expect("endfacet");
  }

  MaybeError expect(const char* keyword) {
    const std::string_view token = scanner_.nextToken();
    if (token.empty())
      return truncated(std::string("file ends where '") + keyword + "' is expected");
    if (tokenIs(token, keyword)) return std::nullopt;
    return lineError(ErrorCode::kParseError, name_, scanner_.line(),
                     std::string("expected '") + keyword + "', found " + quoteToken(token));
  }

  MaybeError readNumber(double* value) {
    const std::string_view token = scanner_.nextToken();
    if (token.empty()) return truncated("file ends where a number is expected");
    if (parseDouble(token, value)) return std::nullopt;
    return lineError(ErrorCode::kParseError, name_, scanner_.line(),
                     quoteToken(token) + " is not a number");
  }

  MaybeError truncated(const std::string& message) {
    return lineError(ErrorCode::kTruncated, name_, scanner_.line(), message);
  }

  Error parseError(const std::string& message) {
    return lineError(ErrorCode::kParseError, name_, scanner_.line(), message);
  }

  TextScanner scanner_;
  const std::string& name_;
  TriangleSoup soup_;
};

}  // namespace

Expected<TriangleSoup> readStl(const uint8_t* bytes, size_t size, const std::string& name) {
  const bool hasHeader = size >= kBinaryHeaderBytes;
  const uint64_t claimedTriangles = hasHeader ? readUint32(bytes + 80) : 0;
  const uint64_t binarySize = kBinaryHeaderBytes + kBinaryFacetBytes * claimedTriangles;
  if (hasHeader && binarySize == size) {
    return readBinaryStl(bytes, static_cast<size_t>(claimedTriangles), name);
  }
  const bool solid = startsWithSolid(bytes, size);
  if (solid && looksLikeText(bytes, size)) return AsciiStlReader(bytes, size, name).read();

  std::string notAscii;
  if (solid) {
    notAscii = " (it starts with 'solid' but is not ASCII text either)";
  } else if (looksLikeText(bytes, size)) {
    notAscii = " (it looks like text but does not start with 'solid', so it is no ASCII STL)";
  }
  if (!hasHeader) {
    return lineError(ErrorCode::kTruncated, name, 0,
                     "truncated STL: " + std::to_string(size) +
                         " bytes is shorter than the 84-byte binary header" + notAscii);
  }
  const std::string claim = "binary STL header claims " + std::to_string(claimedTriangles) +
                            " triangles (" + std::to_string(binarySize) +
                            " bytes) but the file has " + std::to_string(size) + " bytes";
  if (binarySize > size) {
    return lineError(ErrorCode::kTruncated, name, 0,
                     "truncated " + claim + " (" +
                         std::to_string((size - kBinaryHeaderBytes) / kBinaryFacetBytes) +
                         " complete triangles)" + notAscii);
  }
  return lineError(ErrorCode::kParseError, name, 0,
                   claim + ": unexpected trailing bytes" + notAscii);
}

}  // namespace detail
}  // namespace primseg
