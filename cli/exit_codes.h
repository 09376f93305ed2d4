// Process exit codes of the primseg CLI (documented in `primseg --help` and the README).
#pragma once

namespace primseg::cli {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;     // unreadable/malformed input, or an output file not written
constexpr int kExitUsage = 2;        // unknown command/option, missing or out-of-range value
constexpr int kExitCancelled = 130;  // interrupted (Ctrl-C), as shells report SIGINT

}  // namespace primseg::cli
