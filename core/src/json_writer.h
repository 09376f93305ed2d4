// A small streaming JSON writer for the result files: objects, arrays, strings, numbers.
// Pure (builds a std::string, no I/O), so the CLI and the wasm module produce the same bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace primseg {

/// Writes compact JSON. Commas between members/elements are inserted automatically; the caller
/// only has to pair begin/end calls and give every object member a key first.
///
/// Numbers: doubles with 9 significant digits (%.9g, round-trips a float, ~1e-9 relative for a
/// double); a non-finite value is written as `null` because JSON has no NaN/inf.
/// Strings: `"` `\` and control characters escaped; invalid UTF-8 bytes become U+FFFD so the
/// output is always valid JSON whatever bytes a file name contains.
class JsonWriter {
 public:
  void beginObject();
  void endObject();
  void beginArray();
  void endArray();

  /// The key of the next object member.
  void key(const std::string& name);

  void value(const std::string& text);
  void value(const char* text);
  void value(double number);
  void value(bool flag);
  /// Any integer type (size_t differs between native and wasm32, so no fixed overload set).
  template <class Integer,
            std::enable_if_t<
                std::is_integral<Integer>::value && !std::is_same<Integer, bool>::value, int> = 0>
  void value(Integer number) {
    if (std::is_signed<Integer>::value) {
      signedValue(static_cast<int64_t>(number));
    } else {
      unsignedValue(static_cast<uint64_t>(number));
    }
  }
  void null();
  void value(const Eigen::Vector3d& vector);  // [x, y, z]

  /// Array of unsigned integers (per-face labels), written without per-element overhead.
  void uintArray(const std::vector<uint32_t>& values);

  const std::string& text() const { return out_; }
  std::string release() { return std::move(out_); }

 private:
  void beforeValue();
  void signedValue(int64_t number);
  void unsignedValue(uint64_t number);

  std::string out_;
  // One entry per open container: true once it holds an element (so the next needs a comma).
  std::vector<bool> hasElement_;
  bool afterKey_ = false;
};

/// `text` as a quoted, escaped JSON string (see JsonWriter for the rules).
std::string jsonQuoted(const std::string& text);

/// A double as a JSON number (%.9g), or `null` when it is not finite.
std::string jsonNumber(double number);

}  // namespace primseg
