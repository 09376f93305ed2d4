// The CLI's commands. Each takes its own arguments (arguments[0] is the command name) and
// returns the process exit code (exit_codes.h).
#pragma once

#include <string>
#include <vector>

namespace primseg::cli {

int runSegmentCommand(const std::vector<std::string>& arguments);
int runInfoCommand(const std::vector<std::string>& arguments);

/// Help texts, printed by `--help` (stdout) and referenced by usage errors.
void printMainHelp();
void printSegmentHelp();
void printInfoHelp();

}  // namespace primseg::cli
