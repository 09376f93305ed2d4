#include "json_writer.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>

namespace primseg {

namespace {

// Length of the valid UTF-8 sequence starting at `s[i]`, or 0 when the bytes there are not one
// (overlong forms, surrogates and code points above U+10FFFF count as invalid).
size_t utf8SequenceLength(const std::string& s, size_t i) {
  const auto byteAt = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byteAt(i);
  size_t length = 0;
  uint32_t codePoint = 0;
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
    codePoint = lead & 0x1Fu;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    codePoint = lead & 0x0Fu;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    codePoint = lead & 0x07u;
  } else {
    return 0;
  }
  if (i + length > s.size()) return 0;
  for (size_t k = 1; k < length; ++k) {
    const unsigned char continuation = byteAt(i + k);
    if ((continuation & 0xC0u) != 0x80u) return 0;
    codePoint = (codePoint << 6) | (continuation & 0x3Fu);
  }
  if (length == 3 && (codePoint < 0x800 || (codePoint >= 0xD800 && codePoint <= 0xDFFF))) return 0;
  if (length == 4 && (codePoint < 0x10000 || codePoint > 0x10FFFF)) return 0;
  return length;
}

// The two-character escape JSON defines for `c`, or nullptr.
const char* shortEscape(unsigned char c) {
  switch (c) {
    case '"':
      return "\\\"";
    case '\\':
      return "\\\\";
    case '\b':
      return "\\b";
    case '\f':
      return "\\f";
    case '\n':
      return "\\n";
    case '\r':
      return "\\r";
    case '\t':
      return "\\t";
    default:
      return nullptr;
  }
}

void appendQuoted(std::string& out, const std::string& text) {
  out.push_back('"');
  size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (const char* escape = shortEscape(c)) {
      out += escape;
      ++i;
      continue;
    }
    if (c < 0x20 || c == 0x7F) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
      out += escaped;
      ++i;
      continue;
    }
    const size_t length = utf8SequenceLength(text, i);
    if (length == 0) {
      out += "\\ufffd";
      ++i;
      continue;
    }
    out.append(text, i, length);
    i += length;
  }
  out.push_back('"');
}

void appendNumber(std::string& out, double number) {
  if (!std::isfinite(number)) {
    out += "null";
    return;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", number);
  out += buffer;
}

}  // namespace

std::string jsonQuoted(const std::string& text) {
  std::string out;
  appendQuoted(out, text);
  return out;
}

std::string jsonNumber(double number) {
  std::string out;
  appendNumber(out, number);
  return out;
}

void JsonWriter::beforeValue() {
  if (afterKey_) {
    afterKey_ = false;
    return;
  }
  if (!hasElement_.empty()) {
    if (hasElement_.back()) out_.push_back(',');
    hasElement_.back() = true;
  }
}

void JsonWriter::beginObject() {
  beforeValue();
  out_.push_back('{');
  hasElement_.push_back(false);
}

void JsonWriter::endObject() {
  out_.push_back('}');
  if (!hasElement_.empty()) hasElement_.pop_back();
}

void JsonWriter::beginArray() {
  beforeValue();
  out_.push_back('[');
  hasElement_.push_back(false);
}

void JsonWriter::endArray() {
  out_.push_back(']');
  if (!hasElement_.empty()) hasElement_.pop_back();
}

void JsonWriter::key(const std::string& name) {
  beforeValue();
  appendQuoted(out_, name);
  out_.push_back(':');
  afterKey_ = true;
}

void JsonWriter::value(const std::string& text) {
  beforeValue();
  appendQuoted(out_, text);
}

void JsonWriter::value(const char* text) {
  value(std::string(text ? text : ""));
}

void JsonWriter::value(double number) {
  beforeValue();
  appendNumber(out_, number);
}

void JsonWriter::unsignedValue(uint64_t number) {
  beforeValue();
  char buffer[24];
  std::snprintf(buffer, sizeof buffer, "%" PRIu64, number);
  out_ += buffer;
}

void JsonWriter::signedValue(int64_t number) {
  beforeValue();
  char buffer[24];
  std::snprintf(buffer, sizeof buffer, "%" PRId64, number);
  out_ += buffer;
}

void JsonWriter::value(bool flag) {
  beforeValue();
  out_ += flag ? "true" : "false";
}

void JsonWriter::null() {
  beforeValue();
  out_ += "null";
}

void JsonWriter::value(const Eigen::Vector3d& vector) {
  beginArray();
  for (int k = 0; k < 3; ++k) value(vector[k]);
  endArray();
}

void JsonWriter::uintArray(const std::vector<uint32_t>& values) {
  beforeValue();
  out_.push_back('[');
  out_.reserve(out_.size() + values.size() * 4 + 2);
  char buffer[16];
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out_.push_back(',');
    const int length = std::snprintf(buffer, sizeof buffer, "%" PRIu32, values[i]);
    out_.append(buffer, static_cast<size_t>(length));
  }
  out_.push_back(']');
}

}  // namespace primseg
