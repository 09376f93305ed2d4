// Parsing helpers shared by the CLI commands: option values and one-line diagnostics.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "primseg/primitive.h"

namespace primseg::cli {

/// "12" -> 12. Decimal digits only (no sign, no fraction), 1 <= value <= UINT32_MAX.
std::optional<uint32_t> parsePositiveInteger(const std::string& text);

/// "0.001", "1e-3" -> the number. Whole text consumed, finite and > 0.
std::optional<double> parsePositiveNumber(const std::string& text);

/// "0", "1e-6" -> the number. Whole text consumed, finite and >= 0.
std::optional<double> parseNonNegativeNumber(const std::string& text);

/// "plane,cylinder" -> mask. Names are case-insensitive; "all" means every type. On an unknown
/// or empty name, returns nothing and sets `problem` to a message naming it.
std::optional<PrimitiveTypeMask> parseTypeList(const std::string& text, std::string& problem);

/// An option as typed: "--name" or "--name=value" (the value then inline), or "-h".
struct OptionToken {
  std::string name;                        // "--clusters"
  std::optional<std::string> inlineValue;  // "12" from "--clusters=12"
};

/// `argument` split as an option, or nothing when it is a positional argument ("file.stl", "-").
std::optional<OptionToken> splitOption(const std::string& argument);

/// The value of `option`: its inline value, else `arguments[index + 1]` (advancing `index`)
/// unless that is missing or is itself a long option ("--...").
std::optional<std::string> takeOptionValue(const OptionToken& option,
                                           const std::vector<std::string>& arguments,
                                           size_t& index);

/// Prints "primseg: <message>" as one line on stderr (newlines in `message` become spaces).
void printError(const std::string& message);

/// Prints a usage problem as one line on stderr, with a pointer to the help of `command`.
void printUsageError(const std::string& command, const std::string& message);

}  // namespace primseg::cli
