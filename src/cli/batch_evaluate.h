#pragma once

// evaluate --sets FILE: many contact sets of one model in one process, one output row per set.

#include "commands.h"

#include <ostream>

namespace holdfast::cli {

// Each line of options.sets is one set: element ids ("3,17,42" or "3 17 42") or the path of a
// contacts file (relative to the sets file's folder). Every line is read and checked before the
// first row is written, and so is every set (the rows go out at the end), so a bad line or a set
// the kernel refuses (named by file and line) leaves no partial output. Rows are CSV with a
// header, or JSON Lines with --json. SIGINT or SIGTERM stops the evaluation: the rows of the sets
// evaluated before the first one missing are written whole, `err` says how many, and it returns
// 130 or 143.
int evaluate_sets_command(const EvaluateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace holdfast::cli
