// The LP check of Q1 (check/lp_check.h) as every front end runs and reports it: the `check`
// command, and `verify` on evaluate and search.
#pragma once

#include "api/contact_set.h"

#include <check/lp_check.h>
#include <check/task_check.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/result.h>

#include <atomic>
#include <optional>

#include <nlohmann/json.hpp>

namespace holdfast::api {

// The kernel's claim for a set it has just evaluated, with the critical directions it returned.
check::Claim claim_of(const Quality& quality, const Directions& directions);

// The check with the default options (the tolerances the README states), under the force norm of
// the wrenches' table (the L-infinity LP for `table.settings().force_norm` linf); `cancel`, when
// set, stops it (CheckResult::cancelled).
check::CheckResult run_check(const Eigen::MatrixXd& wrenches, const check::Claim& claim, const WrenchTable& table,
                             const std::atomic<bool>* cancel = nullptr);

// search --verify: the reported Q1 of `result`'s set, checked; the critical directions come from
// one more evaluation of the set through `problem` (after the search, so its counts are kept).
check::CheckResult verify_result(const Problem& problem, const Result& result);
// search --verify with task wrenches: the reported task factor of `result`'s set against a ray LP
// per task wrench (check_task_factor); empty without a task.
std::optional<check::TaskCheck> verify_task_factor(const Problem& problem, const Result& result);
// evaluate --verify and check: `claim` about the whole of `table`'s set checked (run_check) and,
// with task wrenches, `quality`'s task factor against a ray LP per task wrench. `cancel`, when
// set, stops either: the check is then unfinished (`cancelled`) and the task check left out.
struct SetVerification {
  check::CheckResult result;
  std::optional<check::TaskCheck> task;
  bool cancelled = false;
};
SetVerification verify_whole_set(const WrenchTable& table, const check::Claim& claim, const Quality& quality,
                                 const std::atomic<bool>* cancel = nullptr);

nlohmann::json check_json(const check::CheckResult& result);
// The task check's part of the JSON: {"agrees", "lp_task_factor", "lp_task_wrench", ...}.
nlohmann::json task_check_json(const check::TaskCheck& task);

// `check`: the kernel's Q1 of the set (ball only), then the LP check of it, or of `given_q1`, a
// value computed elsewhere (throws std::invalid_argument unless it is a number >= 0). `cancel`,
// when set, stops the LPs: the kernel's Q1 stands, the check is unfinished.
struct SetCheck {
  Quality kernel;
  check::CheckResult result;
  bool given = false;  // the value checked came from elsewhere
  std::optional<check::TaskCheck> task;  // with task wrenches: the kernel's task factor against ray LPs
  // `cancel` stopped the LP check (result.cancelled) or the task check (then left out of `task`).
  bool cancelled = false;
};
SetCheck check_set(const ContactSet& set, std::optional<double> given_q1 = std::nullopt,
                   const std::atomic<bool>* cancel = nullptr);
// What `check --json` prints.
nlohmann::json set_check_json(const ContactSet& set, const SetCheck& checked);

}  // namespace holdfast::api
