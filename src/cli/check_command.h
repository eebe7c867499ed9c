// The LP check of Q1 (check/lp_check.h) as the command line runs and reports it: the `check`
// command, and `--verify` on evaluate and search.
#pragma once

#include <check/lp_check.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/result.h>

#include <nlohmann/json.hpp>

#include <iosfwd>

namespace holdfast::cli {

// The kernel's claim for a set it has just evaluated, with the critical directions it returned.
check::Claim claim_of(const Quality& quality, const Directions& directions);

// The check with the default options (the tolerances the README states).
check::CheckResult run_check(const Eigen::MatrixXd& wrenches, const check::Claim& claim);

// search --verify: the reported Q1 of `result`'s set, checked; the critical directions come from
// one more evaluation of the set through `problem` (after the search, so its counts are kept).
check::CheckResult verify_result(const Problem& problem, const Result& result);

nlohmann::json check_json(const check::CheckResult& result);
void print_check(std::ostream& out, const check::CheckResult& result);

}  // namespace holdfast::cli
