// Internal to the mesh readers: one reader per format, and the small text scanner they share.
//
// The scanner works directly on the file's bytes (no iostreams, no per-token allocation): the
// speed issue needs million-face files read in about a second. Numbers are parsed with an exact
// fast path (Clinger: a mantissa of at most 2^53 scaled by an exactly representable power of
// ten is correctly rounded by one IEEE operation) and otherwise with strtod on a bounded copy,
// which is also correctly rounded; so every build (native and wasm) reads the same doubles.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

#include "primseg/mesh.h"
#include "primseg/status.h"

namespace primseg {
namespace detail {

/// An error, or nothing when the step succeeded.
using MaybeError = std::optional<Error>;

Expected<TriangleSoup> readStl(const uint8_t* bytes, size_t size, const std::string& name);
Expected<TriangleSoup> readObj(const uint8_t* bytes, size_t size, const std::string& name);
Expected<TriangleSoup> readOff(const uint8_t* bytes, size_t size, const std::string& name);

/// Builds "name:line: message" (or "name: message" when line is 0).
inline Error lineError(ErrorCode code, const std::string& name, size_t line,
                       const std::string& message) {
  std::string text = name;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  text += message;
  return Error{code, std::move(text)};
}

/// A token for an error message: quoted, cut to a readable length, non-printable bytes escaped.
inline std::string quoteToken(std::string_view token) {
  constexpr size_t kMaxShown = 40;
  std::string quoted = "'";
  for (size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      quoted += static_cast<char>(c);
    } else {
      static const char kHex[] = "0123456789abcdef";
      quoted += "\\x";
      quoted += kHex[c >> 4];
      quoted += kHex[c & 15];
    }
  }
  if (token.size() > kMaxShown) quoted += "...";
  quoted += "'";
  return quoted;
}

inline bool isLineSpace(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// Whitespace-separated tokens over a byte buffer, counting 1-based lines. With a comment
/// character, everything from it to the end of the line is treated as whitespace.
class TextScanner {
 public:
  TextScanner(const uint8_t* bytes, size_t size, char commentChar = '\0')
      : cursor_(reinterpret_cast<const char*>(bytes)),
        end_(reinterpret_cast<const char*>(bytes) + size),
        commentChar_(commentChar) {}

  size_t line() const { return line_; }

  /// Next token, crossing line ends. Empty at the end of the input.
  std::string_view nextToken() {
    skipSpace(/*crossLines=*/true);
    return takeToken();
  }

  /// Next token on the current line. Empty at the end of the line (the newline is not consumed).
  std::string_view nextTokenOnLine() {
    skipSpace(/*crossLines=*/false);
    return takeToken();
  }

  /// Moves to the start of the next line.
  void skipRestOfLine() {
    const void* newline = std::memchr(cursor_, '\n', static_cast<size_t>(end_ - cursor_));
    if (newline == nullptr) {
      cursor_ = end_;
      return;
    }
    cursor_ = static_cast<const char*>(newline) + 1;
    ++line_;
  }

 private:
  void skipSpace(bool crossLines) {
    while (cursor_ < end_) {
      const unsigned char c = static_cast<unsigned char>(*cursor_);
      if (isLineSpace(c)) {
        ++cursor_;
      } else if (c == '\n') {
        if (!crossLines) return;
        ++cursor_;
        ++line_;
      } else if (commentChar_ != '\0' && c == static_cast<unsigned char>(commentChar_)) {
        const void* newline = std::memchr(cursor_, '\n', static_cast<size_t>(end_ - cursor_));
        cursor_ = newline ? static_cast<const char*>(newline) : end_;
      } else {
        return;
      }
    }
  }

  std::string_view takeToken() {
    const char* start = cursor_;
    while (cursor_ < end_) {
      const unsigned char c = static_cast<unsigned char>(*cursor_);
      if (isLineSpace(c) || c == '\n') break;
      if (commentChar_ != '\0' && c == static_cast<unsigned char>(commentChar_)) break;
      ++cursor_;
    }
    return std::string_view(start, static_cast<size_t>(cursor_ - start));
  }

  const char* cursor_;
  const char* end_;
  char commentChar_;
  size_t line_ = 1;
};

/// Case-insensitive comparison of a token with a lower-case ASCII keyword.
inline bool tokenIs(std::string_view token, const char* lowerKeyword) {
  const size_t length = std::strlen(lowerKeyword);
  if (token.size() != length) return false;
  for (size_t i = 0; i < length; ++i) {
    char c = token[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != lowerKeyword[i]) return false;
  }
  return true;
}

/// Parses a whole token as a double ("1", "-2.5e-3", "nan", "inf", ...). False if the token is
/// not entirely a number. Non-finite results are returned as such; the caller decides.
inline bool parseDouble(std::string_view token, double* value) {
  if (token.empty()) return false;
  const char* p = token.data();
  const char* end = p + token.size();
  bool negative = false;
  if (*p == '+' || *p == '-') {
    negative = *p == '-';
    ++p;
  }
  uint64_t mantissa = 0;
  int significantDigits = 0;
  int decimalExponent = 0;
  bool anyDigit = false;
  bool exact = true;
  for (; p < end && *p >= '0' && *p <= '9'; ++p) {
    anyDigit = true;
    if (mantissa == 0 && *p == '0') continue;
    if (significantDigits < 19) {
      mantissa = mantissa * 10 + static_cast<uint64_t>(*p - '0');
      ++significantDigits;
    } else {
      exact = false;
    }
  }
  if (p < end && *p == '.') {
    for (++p; p < end && *p >= '0' && *p <= '9'; ++p) {
      anyDigit = true;
      if (mantissa == 0 && *p == '0') {
        --decimalExponent;
        continue;
      }
      if (significantDigits < 19) {
        mantissa = mantissa * 10 + static_cast<uint64_t>(*p - '0');
        ++significantDigits;
        --decimalExponent;
      } else {
        exact = false;
      }
    }
  }
  if (anyDigit && p < end && (*p == 'e' || *p == 'E')) {
    const char* exponentStart = ++p;
    bool exponentNegative = false;
    if (p < end && (*p == '+' || *p == '-')) {
      exponentNegative = *p == '-';
      ++p;
    }
    int exponent = 0;
    bool exponentDigit = false;
    for (; p < end && *p >= '0' && *p <= '9'; ++p) {
      exponentDigit = true;
      if (exponent < 100000) exponent = exponent * 10 + (*p - '0');
    }
    if (!exponentDigit) {
      p = exponentStart - 1;  // not an exponent: let the end check reject the token
    } else {
      decimalExponent += exponentNegative ? -exponent : exponent;
    }
  }
  if (anyDigit && p == end && exact && mantissa <= (uint64_t(1) << 53) && decimalExponent >= -22 &&
      decimalExponent <= 22) {
    static const double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                          1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                          1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    double result = static_cast<double>(mantissa);
    if (decimalExponent >= 0) {
      result *= kPowersOfTen[decimalExponent];
    } else {
      result /= kPowersOfTen[-decimalExponent];
    }
    *value = negative ? -result : result;
    return true;
  }
  // Slow but correctly rounded: long mantissas, large exponents, nan/inf, hex floats.
  char buffer[128];
  std::string longCopy;
  const char* text = buffer;
  if (token.size() < sizeof(buffer)) {
    std::memcpy(buffer, token.data(), token.size());
    buffer[token.size()] = '\0';
  } else {
    longCopy.assign(token.data(), token.size());
    text = longCopy.c_str();
  }
  char* parsedEnd = nullptr;
  const double result = std::strtod(text, &parsedEnd);
  if (parsedEnd != text + token.size()) return false;
  *value = result;
  return true;
}

/// Parses a whole token as a signed integer that fits in int64 (at most 18 digits).
inline bool parseInteger(std::string_view token, int64_t* value) {
  size_t i = 0;
  bool negative = false;
  if (i < token.size() && (token[i] == '+' || token[i] == '-')) {
    negative = token[i] == '-';
    ++i;
  }
  if (i == token.size() || token.size() - i > 18) return false;
  int64_t result = 0;
  for (; i < token.size(); ++i) {
    if (token[i] < '0' || token[i] > '9') return false;
    result = result * 10 + (token[i] - '0');
  }
  *value = negative ? -result : result;
  return true;
}

}  // namespace detail
}  // namespace primseg
