// `primseg eval`: segment a mesh and score it against ground-truth B-rep labels (issue #3).
#pragma once

namespace primseg::cli {

/// `primseg eval INPUT --truth LABELS.yml [--clusters K | --oracle | --auto] [--types LIST]
/// [--no-smoothness] [--no-refine] [--segments] [--json OUT]`. `argv[0]` is "eval".
/// Prints one JSON line with every metric, then a readable table, on stdout.
/// Returns 0 on success, 1 on bad input (one line on stderr), 2 on bad usage.
int runEvalCommand(int argc, char** argv);

}  // namespace primseg::cli
