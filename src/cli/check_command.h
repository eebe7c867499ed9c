// The LP check of Q1 as the command line prints it: the `check` command's text, and the check
// of `--verify` on evaluate and search (computed and written as JSON by api/verification.h).
#pragma once

#include <api/verification.h>

#include <iosfwd>

namespace holdfast::cli {

using api::check_json;
using api::claim_of;
using api::run_check;
using api::verify_result;
using api::verify_task_factor;

void print_check(std::ostream& out, const check::CheckResult& result);
// The task check's line: the kernel's task factor (limited by task wrench `kernel_wrench`) against the ray LPs'.
void print_task_check(std::ostream& out, const check::TaskCheck& task, int kernel_wrench);

}  // namespace holdfast::cli
