// Errors are values in the core: a code and a human message naming the problem (and, for files,
// the file and the line or byte offset). Nothing in the core throws on user input or aborts.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace primseg {

enum class ErrorCode {
  kFileNotFound = 1,     // path does not exist or cannot be opened
  kNotAFile,             // path is a directory or another non-regular file
  kEmptyFile,            // zero bytes
  kUnknownFormat,        // extension / content not STL, OBJ or OFF
  kTruncated,            // the file ends before its own header says it should
  kParseError,           // malformed number or token
  kIndexOutOfRange,      // face refers to a vertex that does not exist (or index 0 in OBJ)
  kNonFiniteCoordinate,  // NaN or inf in a vertex position
  kNoFaces,              // a mesh without any (non-degenerate) triangle
  kInvalidOption,        // an option value outside its documented range
  kCancelled,            // the progress callback asked to stop
  kInvalidTruth,         // ground-truth label file malformed or not matching the mesh
};

/// Stable lower-case identifier of a code, for JSON and the JS Error's `code` field.
const char* errorCodeName(ErrorCode code);

struct Error {
  ErrorCode code;
  std::string message;  // one line, names the file and position where it applies
};

/// A value or an Error. Minimal on purpose: `ok()`, `value()`, `error()`.
template <class T>
class Expected {
 public:
  Expected(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design
  Expected(Error error) : state_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  const Error& error() const { return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

}  // namespace primseg
