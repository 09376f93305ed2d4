// Stable names of error codes: they appear in the CLI's JSON and as the JS Error's `code`, so they
// must never change once published.
#include "primseg/status.h"

namespace primseg {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kFileNotFound:
      return "file_not_found";
    case ErrorCode::kNotAFile:
      return "not_a_file";
    case ErrorCode::kEmptyFile:
      return "empty_file";
    case ErrorCode::kUnknownFormat:
      return "unknown_format";
    case ErrorCode::kTruncated:
      return "truncated";
    case ErrorCode::kParseError:
      return "parse_error";
    case ErrorCode::kIndexOutOfRange:
      return "index_out_of_range";
    case ErrorCode::kNonFiniteCoordinate:
      return "non_finite_coordinate";
    case ErrorCode::kNoFaces:
      return "no_faces";
    case ErrorCode::kInvalidOption:
      return "invalid_option";
    case ErrorCode::kCancelled:
      return "cancelled";
    case ErrorCode::kInvalidTruth:
      return "invalid_truth";
  }
  return "unknown_error";
}

}  // namespace primseg
