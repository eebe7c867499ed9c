#include <holdfast/termination.h>

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <utility>
#include <vector>

using namespace holdfast;

TEST(Termination, NoLimitsNeverStop) {
  SearchState state;
  state.visits = 1'000'000;
  state.seconds = 1e9;
  EXPECT_FALSE(Termination{}.should_stop(state).has_value());
}

TEST(Termination, EachLimitStopsWithItsStatus) {
  SearchState state;
  state.best_force_closure = true;
  state.best_measure = 0.5;
  state.visits = 10;
  state.stall = 4;
  state.evaluations = 7;
  state.seconds = 2.0;

  Termination target;
  target.target_quality = 0.5;
  EXPECT_EQ(target.should_stop(state), Status::target_reached);
  target.target_quality = 0.6;
  EXPECT_FALSE(target.should_stop(state).has_value());
  state.best_force_closure = false;  // a quality that is not force closure never reaches a target
  target.target_quality = 0.1;
  EXPECT_FALSE(target.should_stop(state).has_value());
  state.best_force_closure = true;

  Termination stall;
  stall.max_stall = 4;
  EXPECT_EQ(stall.should_stop(state), Status::stalled);
  Termination visits;
  visits.max_visits = 10;
  EXPECT_EQ(visits.should_stop(state), Status::visit_limit);
  visits.max_visits = 11;
  EXPECT_FALSE(visits.should_stop(state).has_value());
  Termination evaluations;
  evaluations.max_evaluations = 7;
  EXPECT_EQ(evaluations.should_stop(state), Status::evaluation_limit);
  Termination time;
  time.time_limit = 1.5;
  EXPECT_EQ(time.should_stop(state), Status::time_limit);
  std::atomic<bool> cancel{false};
  Termination cancelled;
  cancelled.cancel = &cancel;
  EXPECT_FALSE(cancelled.should_stop(state).has_value());
  cancel = true;
  EXPECT_EQ(cancelled.should_stop(state), Status::cancelled);
}

TEST(Termination, InvalidLimitsAreRefused) {
  Termination t;
  t.max_visits = 0;
  EXPECT_THROW(t.validate(), std::invalid_argument);
  t = Termination{};
  t.time_limit = -1.0;
  EXPECT_THROW(t.validate(), std::invalid_argument);
  t = Termination{};
  t.max_stall = -3;
  EXPECT_THROW(t.validate(), std::invalid_argument);
}

TEST(Termination, StatusNames) {
  EXPECT_EQ(to_string(Status::exhausted), "exhausted");
  EXPECT_EQ(to_string(Status::target_reached), "target-reached");
  EXPECT_EQ(to_string(Status::stalled), "stalled");
  EXPECT_EQ(to_string(Status::visit_limit), "visit-limit");
  EXPECT_EQ(to_string(Status::time_limit), "time-limit");
  EXPECT_EQ(to_string(Status::evaluation_limit), "evaluation-limit");
  EXPECT_EQ(to_string(Status::proved_optimal), "proved-optimal");
  EXPECT_EQ(to_string(Status::cancelled), "cancelled");
}

TEST(Termination, GivenLimitsInTheOrderOfLimit) {
  EXPECT_TRUE(Termination{}.given_limits().empty());
  Termination some;
  some.time_limit = 1.0;
  some.target_quality = 0.1;
  some.max_stall = 3;
  EXPECT_EQ(some.given_limits(), (std::vector<Limit>{Limit::target, Limit::max_stall, Limit::time_limit}));
  std::atomic<bool> cancel{false};
  Termination cancellable;
  cancellable.cancel = &cancel;
  EXPECT_TRUE(cancellable.given_limits().empty());  // every solver honours the cancel flag
}

TEST(Termination, ALimitASolverDoesNotHonourIsRefusedByName) {
  const std::vector<Limit> budget_only = {Limit::time_limit, Limit::max_evaluations};
  Termination budget;
  budget.time_limit = 2.0;
  budget.max_evaluations = 10;
  EXPECT_NO_THROW(require_honoured_limits(budget, "exhaustive", budget_only));
  EXPECT_NO_THROW(require_honoured_limits(Termination{}, "none", {}));
  for (const auto& [limit, flag] : std::vector<std::pair<Limit, std::string>>{
           {Limit::target, "--target"}, {Limit::max_visits, "--max-visited"}, {Limit::max_stall, "--max-stall"}}) {
    Termination walk = budget;
    if (limit == Limit::target) walk.target_quality = 0.5;
    if (limit == Limit::max_visits) walk.max_visits = 5;
    if (limit == Limit::max_stall) walk.max_stall = 5;
    try {
      require_honoured_limits(walk, "exhaustive", budget_only);
      FAIL() << flag << " accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_EQ(std::string(error.what()),
                flag + " does not apply to --solver exhaustive (it honours --time-limit and --max-evaluations)");
    }
  }
  Termination any;
  any.time_limit = 1.0;
  try {
    require_honoured_limits(any, "oracle", {});
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "--time-limit does not apply to --solver oracle (it honours no limit)");
  }
}
