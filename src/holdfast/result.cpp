#include "holdfast/result.h"

#include "holdfast/text_parsing.h"

#include <cstdio>

namespace holdfast {
namespace {

// The limits stopping with `status` that are set, as "--max-stall 40" (joined by "or"); none
// set: the first in the table, at 0.
std::string limit_text(Status status, const Termination& termination) {
  std::vector<std::string> given;
  const LimitDeclaration* first = nullptr;
  for (const auto& entry : limit_table().entries()) {
    if (entry.stops_with != status) continue;
    if (!first) first = &entry;
    if (entry.value(termination)) given.push_back(entry.text(termination));
  }
  if (given.empty()) return first ? first->text(termination) : to_string(status);
  return join_alternatives(given);
}

}  // namespace

std::string status_message(Status status, const Termination& termination) {
  switch (status) {
    case Status::exhausted: return "every candidate was visited";
    case Status::target_reached: return "the target was reached (" + limit_text(Status::target_reached, termination) + ")";
    case Status::stalled: return "no improvement within " + limit_text(Status::stalled, termination);
    case Status::visit_limit: return limit_text(Status::visit_limit, termination) + " reached";
    case Status::time_limit: return limit_text(Status::time_limit, termination) + " reached";
    case Status::evaluation_limit: return limit_text(Status::evaluation_limit, termination) + " reached";
    case Status::proved_optimal: return "no better set exists";
    case Status::cancelled: return "cancelled: the best set so far";
    case Status::skipped: return "never ran: the budget was spent";
    case Status::not_run: return "not run";
  }
  return "";
}

std::string Result::brief_report() const {
  std::string ids;
  for (int e : elements) ids += (ids.empty() ? "" : " ") + std::to_string(e);
  char cost[160];
  std::snprintf(cost, sizeof cost, "%s after %lld visits, %lld evaluations, %.3g s", to_string(status).c_str(), visits,
                evaluations, seconds);
  return solver + ": Q1 " + significant(quality.q1, 10) + ", " + (quality.force_closure ? "force closure" : "not force closure") +
         ", elements " + (ids.empty() ? "(none)" : ids) + "; " + cost;
}

}  // namespace holdfast
