#include <holdfast/termination.h>

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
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

  // Each of the walk's and the budget's limits, met by the state, stops with its status.
  const std::vector<std::pair<std::function<void(Termination&)>, Status>> met = {
      {[](Termination& t) { t.max_stall = 4; }, Status::stalled},
      {[](Termination& t) { t.max_visits = 10; }, Status::visit_limit},
      {[](Termination& t) { t.max_evaluations = 7; }, Status::evaluation_limit},
      {[](Termination& t) { t.time_limit = 1.5; }, Status::time_limit}};
  for (const auto& [set_limit, status] : met) {
    Termination limit;
    set_limit(limit);
    EXPECT_EQ(limit.should_stop(state), status) << to_string(status);
  }
  Termination visits;
  visits.max_visits = 11;
  EXPECT_FALSE(visits.should_stop(state).has_value());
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

// The table binds each production limit to its member: set through the table, read by the
// member the solvers use, and the other way round.
TEST(LimitTable, EachProductionEntryIsItsMember) {
  const auto& entries = production_limit_table().entries();
  ASSERT_EQ(entries.size(), 5u);
  EXPECT_EQ(limit_names().names(),
            (std::vector<std::string>{"target", "max-visited", "max-stall", "max-evaluations", "time-limit"}));
  Termination limits = Termination::declaration().parse(
      {{"target", "0.25"}, {"max-visited", "40"}, {"max-stall", "7"}, {"max-evaluations", "900"}, {"time-limit", "1.5"}},
      "the limits");
  EXPECT_EQ(limits.target_quality, 0.25);
  EXPECT_EQ(limits.max_visits, 40);
  EXPECT_EQ(limits.max_stall, 7);
  EXPECT_EQ(limits.max_evaluations, 900);
  EXPECT_EQ(limits.time_limit, 1.5);
  EXPECT_TRUE(limits.added.empty());
  EXPECT_EQ(limit_table().entry(Limit::max_visits).text(limits), "--max-visited 40");
  EXPECT_EQ(limit_table().entry(Limit::time_limit).text(limits), "--time-limit 1.5");
  limit_table().entry(Limit::max_stall).set(limits, std::nullopt);
  EXPECT_FALSE(limits.max_stall.has_value());
  EXPECT_EQ(limits.given_limits(),
            (std::vector<Limit>{Limit::target, Limit::max_visits, Limit::max_evaluations, Limit::time_limit}));
}

// Several limits met at once: the target, then stall before visits (the walk's), then the
// cancel flag, time before evaluations (the solve's): the first of each in Status's order.
TEST(LimitTable, SeveralLimitsMetAtOnceStopWithTheFirstInStatusOrder) {
  SearchState state;
  state.best_force_closure = true;
  state.best_measure = 1.0;
  state.visits = state.stall = state.evaluations = 10;
  state.seconds = 10.0;
  Termination all;
  all.target_quality = 0.5;
  all.max_visits = all.max_stall = all.max_evaluations = 10;
  all.time_limit = 5.0;
  EXPECT_EQ(all.should_stop(state), Status::target_reached);
  all.target_quality.reset();
  EXPECT_EQ(all.should_stop(state), Status::stalled);
  all.max_stall.reset();
  EXPECT_EQ(all.should_stop(state), Status::visit_limit);
  all.max_visits.reset();
  std::atomic<bool> cancel{true};
  all.cancel = &cancel;
  EXPECT_EQ(all.should_stop(state), Status::cancelled);
  all.cancel = nullptr;
  EXPECT_EQ(all.should_stop(state), Status::time_limit);
  EXPECT_EQ(all.budget_exhausted(10, 10.0), Status::time_limit);
  all.time_limit.reset();
  EXPECT_EQ(all.budget_exhausted(10, 10.0), Status::evaluation_limit);
  EXPECT_FALSE(all.budget_exhausted(9, 10.0).has_value());
}

TEST(LimitTable, RefusalsNameTheFlagInTheWordsOfItsEntry) {
  const auto refusal = [](const Termination& limits) {
    try {
      limits.validate();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("(taken)");
  };
  Termination t;
  t.target_quality = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(t), "--target: the target quality must be a finite number");
  t = Termination{};
  t.max_visits = 0;
  EXPECT_EQ(refusal(t), "--max-visited (visits per walk) must be >= 1, got 0");
  t = Termination{};
  t.max_stall = -3;
  EXPECT_EQ(refusal(t), "--max-stall (visits without improvement) must be >= 1, got -3");
  t = Termination{};
  t.max_evaluations = 0;
  EXPECT_EQ(refusal(t), "--max-evaluations must be >= 1, got 0");
  t = Termination{};
  t.time_limit = 0.0;
  EXPECT_EQ(refusal(t), "--time-limit: the time limit must be a positive number of seconds");
  t.time_limit = 1e-9;
  EXPECT_EQ(refusal(t), "(taken)");
}

TEST(LimitTable, AMalformedEntryIsRefusedWhenTheTableIsBuilt) {
  std::vector<LimitDeclaration> twice = production_limit_table().entries();
  twice.push_back(twice.front());
  EXPECT_THROW(LimitTable{twice}, std::logic_error);
  LimitDeclaration visits{Limit("max-solve-visits")};
  visits.bounds = Quantity::visits;
  visits.scope = LimitScope::solve;  // budget_exhausted sees evaluations and seconds only
  EXPECT_THROW(LimitTable{{visits}}, std::logic_error);
  LimitDeclaration mismatched{Limit("max-mismatched")};
  mismatched.kind = SettingKind::number;
  mismatched.integer_member = &Termination::max_visits;
  EXPECT_THROW(LimitTable{{mismatched}}, std::logic_error);
}

// Swap honours every limit of a walk and the two budgets it shares; exhaustive only its own list.
TEST(LimitTable, WalkLimitsAreThoseOfEachWalkWithTheBudgetsGiven) {
  EXPECT_EQ(walk_limits_and({}), (std::vector<Limit>{Limit::target, Limit::max_visits, Limit::max_stall}));
  EXPECT_EQ(walk_limits_and({Limit::time_limit}),
            (std::vector<Limit>{Limit::target, Limit::max_visits, Limit::max_stall, Limit::time_limit}));
}
