// Checks of the target and cancel limits shared by the solver tests: each takes the run as a
// function of its Termination, so that a test may use one solver object or a fresh one per run.
#pragma once

#include <holdfast/result.h>
#include <holdfast/termination.h>

#include <gtest/gtest.h>

#include <atomic>
#include <functional>

namespace holdfast::test {

using RunWith = std::function<Result(const Termination&)>;

// `limits` with target_quality set stops there: target-reached, at a quality of at least the
// target, after fewer evaluations than `without_target` (the same run without it).
inline void expect_stops_at_target(const RunWith& run, const Termination& limits, const Result& without_target) {
  const Result reached = run(limits);
  EXPECT_EQ(reached.status, Status::target_reached);
  EXPECT_GE(reached.quality.q1, *limits.target_quality);
  EXPECT_LT(reached.evaluations, without_target.evaluations);
}

// A run cancelled before it starts reports cancelled; returned for the caller's own checks.
inline Result expect_cancelled(const RunWith& run) {
  const std::atomic<bool> cancelled{true};
  Termination cancel;
  cancel.cancel = &cancelled;
  const Result stopped = run(cancel);
  EXPECT_EQ(stopped.status, Status::cancelled);
  return stopped;
}

}  // namespace holdfast::test
