#include "command_line.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace primseg::cli {

namespace {

std::string toLower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string oneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

std::optional<double> parseFiniteNumber(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

std::optional<uint32_t> parsePositiveInteger(const std::string& text) {
  if (text.empty() || text.size() > 20) return std::nullopt;
  uint64_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + static_cast<uint64_t>(c - '0');
  }
  if (value == 0 || value > std::numeric_limits<uint32_t>::max()) return std::nullopt;
  return static_cast<uint32_t>(value);
}

std::optional<double> parsePositiveNumber(const std::string& text) {
  const std::optional<double> value = parseFiniteNumber(text);
  if (!value || *value <= 0.0) return std::nullopt;
  return value;
}

std::optional<double> parseNonNegativeNumber(const std::string& text) {
  const std::optional<double> value = parseFiniteNumber(text);
  if (!value || *value < 0.0) return std::nullopt;
  return value;
}

std::optional<PrimitiveTypeMask> parseTypeList(const std::string& text, std::string& problem) {
  PrimitiveTypeMask mask = 0;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string name =
        toLower(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (name.empty()) {
      problem = "empty primitive type name in --types '" + text +
                "' (expected a comma-separated list of plane, cylinder, sphere, cone)";
      return std::nullopt;
    }
    if (name == "all") {
      mask |= kAllPrimitiveTypes;
    } else {
      const std::optional<PrimitiveType> type = primitiveTypeFromName(name);
      if (!type) {
        problem = "unknown primitive type '" + name +
                  "' in --types (known: plane, cylinder, sphere, cone)";
        return std::nullopt;
      }
      mask |= typeBit(*type);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return mask;
}

std::optional<OptionToken> splitOption(const std::string& argument) {
  if (argument.size() < 2 || argument[0] != '-') return std::nullopt;
  OptionToken option;
  const size_t equals = argument.find('=');
  if (argument[1] == '-' && equals != std::string::npos) {
    option.name = argument.substr(0, equals);
    option.inlineValue = argument.substr(equals + 1);
  } else {
    option.name = argument;
  }
  return option;
}

std::optional<std::string> takeOptionValue(const OptionToken& option,
                                           const std::vector<std::string>& arguments,
                                           size_t& index) {
  if (option.inlineValue) return option.inlineValue;
  if (index + 1 >= arguments.size()) return std::nullopt;
  const std::string& candidate = arguments[index + 1];
  if (candidate.size() > 2 && candidate[0] == '-' && candidate[1] == '-') return std::nullopt;
  ++index;
  return candidate;
}

void printError(const std::string& message) {
  std::fprintf(stderr, "primseg: %s\n", oneLine(message).c_str());
}

void printUsageError(const std::string& command, const std::string& message) {
  const std::string help = command.empty() ? "primseg --help" : "primseg " + command + " --help";
  std::fprintf(stderr, "primseg%s%s: %s (see '%s')\n", command.empty() ? "" : " ", command.c_str(),
               oneLine(message).c_str(), help.c_str());
}

}  // namespace primseg::cli
