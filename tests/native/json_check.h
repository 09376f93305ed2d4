// A minimal strict JSON reader for tests: parses the whole text (RFC 8259 syntax, no
// extensions) into a small tree so tests can check keys, types and array lengths of the
// result files. Not for production use: no performance concerns, no \u surrogate decoding.
#pragma once

#include <cctype>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace primseg::testing {

struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  std::vector<JsonValue> items;              // array
  std::map<std::string, JsonValue> members;  // object (duplicate keys rejected)

  bool has(const std::string& key) const { return members.count(key) != 0; }
  const JsonValue& operator[](const std::string& key) const { return members.at(key); }
  const JsonValue& operator[](size_t index) const { return items.at(index); }
  bool isNumber() const { return kind == Kind::kNumber; }
  bool isString() const { return kind == Kind::kString; }
  bool isArray() const { return kind == Kind::kArray; }
  bool isObject() const { return kind == Kind::kObject; }
  bool isNull() const { return kind == Kind::kNull; }
  bool isBool() const { return kind == Kind::kBool; }
};

class JsonReader {
 public:
  /// The parsed value, or nothing with `error()` describing the first syntax error.
  static std::optional<JsonValue> parse(const std::string& text, std::string* error = nullptr) {
    JsonReader reader(text);
    JsonValue value;
    bool ok = reader.parseValue(value, 0);
    if (ok) {
      reader.skipSpace();
      if (reader.position_ != text.size()) ok = reader.fail("trailing characters");
    }
    if (!ok) {
      if (error) *error = reader.error_;
      return std::nullopt;
    }
    return value;
  }

 private:
  explicit JsonReader(const std::string& text) : text_(text) {}

  bool fail(const std::string& what) {
    if (error_.empty()) error_ = what + " at offset " + std::to_string(position_);
    return false;
  }
  void skipSpace() {
    while (position_ < text_.size() && (text_[position_] == ' ' || text_[position_] == '\t' ||
                                        text_[position_] == '\n' || text_[position_] == '\r')) {
      ++position_;
    }
  }
  bool consume(const char* word) {
    const std::string expected(word);
    if (text_.compare(position_, expected.size(), expected) != 0) return false;
    position_ += expected.size();
    return true;
  }

  bool parseValue(JsonValue& value, int depth) {
    if (depth > 64) return fail("nesting too deep");
    skipSpace();
    if (position_ >= text_.size()) return fail("unexpected end");
    const char c = text_[position_];
    if (c == '{') return parseObject(value, depth);
    if (c == '[') return parseArray(value, depth);
    if (c == '"') {
      value.kind = JsonValue::Kind::kString;
      return parseString(value.text);
    }
    if (consume("null")) {
      value.kind = JsonValue::Kind::kNull;
      return true;
    }
    if (consume("true") || consume("false")) {
      value.kind = JsonValue::Kind::kBool;
      value.boolean = text_[position_ - 1] == 'e' && text_[position_ - 2] == 'u';
      return true;
    }
    return parseNumber(value);
  }

  bool parseNumber(JsonValue& value) {
    const size_t start = position_;
    const auto digits = [&]() {
      const size_t from = position_;
      while (position_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[position_])))
        ++position_;
      return position_ - from;
    };
    if (position_ < text_.size() && text_[position_] == '-') ++position_;
    if (position_ < text_.size() && text_[position_] == '0') {
      ++position_;
    } else if (digits() == 0) {
      return fail("invalid number");
    }
    if (position_ < text_.size() && text_[position_] == '.') {
      ++position_;
      if (digits() == 0) return fail("invalid fraction");
    }
    if (position_ < text_.size() && (text_[position_] == 'e' || text_[position_] == 'E')) {
      ++position_;
      if (position_ < text_.size() && (text_[position_] == '+' || text_[position_] == '-'))
        ++position_;
      if (digits() == 0) return fail("invalid exponent");
    }
    value.kind = JsonValue::Kind::kNumber;
    value.number = std::strtod(text_.substr(start, position_ - start).c_str(), nullptr);
    return true;
  }

  bool parseString(std::string& out) {
    ++position_;  // opening quote
    while (position_ < text_.size()) {
      const unsigned char c = static_cast<unsigned char>(text_[position_++]);
      if (c == '"') return true;
      if (c < 0x20) return fail("control character in string");
      if (c != '\\') {
        out.push_back(static_cast<char>(c));
        continue;
      }
      if (position_ >= text_.size()) break;
      const char escape = text_[position_++];
      switch (escape) {
        case '"':
          out.push_back('"');
          break;
        case '\\':
          out.push_back('\\');
          break;
        case '/':
          out.push_back('/');
          break;
        case 'b':
          out.push_back('\b');
          break;
        case 'f':
          out.push_back('\f');
          break;
        case 'n':
          out.push_back('\n');
          break;
        case 'r':
          out.push_back('\r');
          break;
        case 't':
          out.push_back('\t');
          break;
        case 'u': {
          if (position_ + 4 > text_.size()) return fail("short \\u escape");
          for (int k = 0; k < 4; ++k) {
            if (!std::isxdigit(static_cast<unsigned char>(text_[position_ + k])))
              return fail("bad \\u escape");
          }
          out += "\\u" + text_.substr(position_, 4);  // kept escaped: tests compare raw
          position_ += 4;
          break;
        }
        default:
          return fail("bad escape");
      }
    }
    return fail("unterminated string");
  }

  bool parseArray(JsonValue& value, int depth) {
    value.kind = JsonValue::Kind::kArray;
    ++position_;
    skipSpace();
    if (position_ < text_.size() && text_[position_] == ']') {
      ++position_;
      return true;
    }
    while (true) {
      JsonValue item;
      if (!parseValue(item, depth + 1)) return false;
      value.items.push_back(std::move(item));
      skipSpace();
      if (position_ >= text_.size()) return fail("unterminated array");
      if (text_[position_] == ',') {
        ++position_;
        continue;
      }
      if (text_[position_] == ']') {
        ++position_;
        return true;
      }
      return fail("expected , or ]");
    }
  }

  bool parseObject(JsonValue& value, int depth) {
    value.kind = JsonValue::Kind::kObject;
    ++position_;
    skipSpace();
    if (position_ < text_.size() && text_[position_] == '}') {
      ++position_;
      return true;
    }
    while (true) {
      skipSpace();
      if (position_ >= text_.size() || text_[position_] != '"') return fail("expected a key");
      std::string key;
      if (!parseString(key)) return false;
      if (value.members.count(key)) return fail("duplicate key '" + key + "'");
      skipSpace();
      if (position_ >= text_.size() || text_[position_] != ':') return fail("expected :");
      ++position_;
      JsonValue member;
      if (!parseValue(member, depth + 1)) return false;
      value.members.emplace(key, std::move(member));
      skipSpace();
      if (position_ >= text_.size()) return fail("unterminated object");
      if (text_[position_] == ',') {
        ++position_;
        continue;
      }
      if (text_[position_] == '}') {
        ++position_;
        return true;
      }
      return fail("expected , or }");
    }
  }

  const std::string& text_;
  size_t position_ = 0;
  std::string error_;
};

}  // namespace primseg::testing
