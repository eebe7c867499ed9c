#include "holdfast/termination.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace holdfast {

const NameTable<Status>& status_names() {
  static const NameTable<Status> names("status", {{Status::exhausted, "exhausted"},
                                                  {Status::target_reached, "target-reached"},
                                                  {Status::stalled, "stalled"},
                                                  {Status::visit_limit, "visit-limit"},
                                                  {Status::time_limit, "time-limit"},
                                                  {Status::evaluation_limit, "evaluation-limit"},
                                                  {Status::proved_optimal, "proved-optimal"},
                                                  {Status::cancelled, "cancelled"},
                                                  {Status::skipped, "skipped"},
                                                  {Status::not_run, "not-run"}});
  return names;
}

std::string to_string(Status status) { return status_names().to_string(status); }

const NameTable<Limit>& limit_names() {
  static const NameTable<Limit> names("limit", {{Limit::target, "target"},
                                                {Limit::max_visits, "max-visited"},
                                                {Limit::max_stall, "max-stall"},
                                                {Limit::max_evaluations, "max-evaluations"},
                                                {Limit::time_limit, "time-limit"}});
  return names;
}

const SettingsDeclaration<Termination>& Termination::declaration() {
  const auto name = [](Limit limit) { return limit_names().to_string(limit); };
  constexpr double unbounded = std::numeric_limits<double>::infinity();
  static const auto declared =
      SettingsDeclaration<Termination>()
          .optional_integer(name(Limit::max_visits), &Termination::max_visits, 1LL, LLONG_MAX, "all",
                            "stop each walk after N visited elements, the m initial ones included")
          .optional_integer(name(Limit::max_stall), &Termination::max_stall, 1LL, LLONG_MAX, "none",
                            "stop each walk after N visits without improvement")
          .optional_number(name(Limit::target), &Termination::target_quality, -unbounded, unbounded, "none",
                           "stop once a force-closure set reaches quality Q")
          // Any number here: validate() refuses one that is not positive, in its own words.
          .optional_number(name(Limit::time_limit), &Termination::time_limit, -unbounded, unbounded, "none",
                           "stop the whole search after S seconds")
          .optional_integer(name(Limit::max_evaluations), &Termination::max_evaluations, 1LL, LLONG_MAX, "none",
                            "stop the whole search after N evaluations");
  return declared;
}

std::vector<Limit> Termination::given_limits() const {
  std::vector<Limit> given;
  if (target_quality) given.push_back(Limit::target);
  if (max_visits) given.push_back(Limit::max_visits);
  if (max_stall) given.push_back(Limit::max_stall);
  if (max_evaluations) given.push_back(Limit::max_evaluations);
  if (time_limit) given.push_back(Limit::time_limit);
  return given;
}

void require_honoured_limits(const Termination& termination, const std::string& solver,
                             const std::vector<Limit>& honoured) {
  for (const Limit limit : termination.given_limits()) {
    if (std::find(honoured.begin(), honoured.end(), limit) != honoured.end()) continue;
    std::vector<std::string> flags;
    for (const Limit other : honoured) flags.push_back("--" + limit_names().to_string(other));
    const std::string honours = flags.empty() ? "it honours no limit" : "it honours " + join_alternatives(flags, "and");
    throw std::invalid_argument("--" + limit_names().to_string(limit) + " does not apply to --solver " + solver + " (" +
                                honours + ")");
  }
}

// Messages name each limit by its flag (limit_names()), the word the user typed.
void Termination::validate() const {
  const auto flag = [](Limit limit) { return "--" + limit_names().to_string(limit); };
  if (target_quality && !std::isfinite(*target_quality)) {
    throw std::invalid_argument(flag(Limit::target) + ": the target quality must be a finite number");
  }
  if (max_visits && *max_visits < 1) {
    throw std::invalid_argument(flag(Limit::max_visits) + " (visits per walk) must be >= 1, got " +
                                std::to_string(*max_visits));
  }
  if (max_stall && *max_stall < 1) {
    throw std::invalid_argument(flag(Limit::max_stall) + " (visits without improvement) must be >= 1, got " +
                                std::to_string(*max_stall));
  }
  if (max_evaluations && *max_evaluations < 1) {
    throw std::invalid_argument(flag(Limit::max_evaluations) + " must be >= 1, got " +
                                std::to_string(*max_evaluations));
  }
  if (time_limit && !(*time_limit > 0.0 && std::isfinite(*time_limit))) {
    throw std::invalid_argument(flag(Limit::time_limit) + ": the time limit must be a positive number of seconds");
  }
}

std::optional<Status> Termination::budget_exhausted(long long evaluations, double seconds) const {
  if (cancel && cancel->load(std::memory_order_relaxed)) return Status::cancelled;
  if (time_limit && seconds >= *time_limit) return Status::time_limit;
  if (max_evaluations && evaluations >= *max_evaluations) return Status::evaluation_limit;
  return std::nullopt;
}

std::optional<Status> Termination::should_stop(const SearchState& state) const {
  if (target_quality && state.best_force_closure && state.best_measure >= *target_quality) {
    return Status::target_reached;
  }
  if (max_stall && state.stall >= *max_stall) return Status::stalled;
  if (max_visits && state.visits >= *max_visits) return Status::visit_limit;
  return budget_exhausted(state.evaluations, state.seconds);
}

}  // namespace holdfast
