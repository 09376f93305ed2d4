// primseg command-line entry: dispatches to the commands (segment, info, eval).
#include <cstdio>
#include <string>
#include <vector>

#include "command_line.h"
#include "commands.h"
#include "eval_command.h"
#include "exit_codes.h"

int main(int argc, char** argv) {
  using namespace primseg::cli;
  if (argc < 2) {
    printUsageError("", "missing command (segment, info or eval)");
    return kExitUsage;
  }
  const std::string command = argv[1];
  // Each command sees its own arguments with arguments[0] = the command name.
  const std::vector<std::string> arguments(argv + 1, argv + argc);
  if (command == "--help" || command == "-h" || command == "help") {
    printMainHelp();
    return kExitOk;
  }
  if (command == "--version" || command == "-V") {
    std::printf("primseg %s\n", PRIMSEG_VERSION);
    return kExitOk;
  }
  if (command == "segment") return runSegmentCommand(arguments);
  if (command == "info") return runInfoCommand(arguments);
  if (command == "eval") return runEvalCommand(argc - 1, argv + 1);  // argv[0] = "eval"
  printUsageError("", "unknown command '" + command + "' (segment, info or eval)");
  return kExitUsage;
}
