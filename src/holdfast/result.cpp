#include "holdfast/result.h"

#include "holdfast/text_parsing.h"

#include <cstdio>

namespace holdfast {
namespace {

std::string limit_text(Limit limit, const Termination& termination) {
  const std::string flag = "--" + limit_names().to_string(limit);
  switch (limit) {
    case Limit::target: return flag + " " + format_number(termination.target_quality.value_or(0.0));
    case Limit::max_visits: return flag + " " + std::to_string(termination.max_visits.value_or(0));
    case Limit::max_stall: return flag + " " + std::to_string(termination.max_stall.value_or(0));
    case Limit::max_evaluations: return flag + " " + std::to_string(termination.max_evaluations.value_or(0));
    case Limit::time_limit: return flag + " " + format_number(termination.time_limit.value_or(0.0));
  }
  return flag;
}

}  // namespace

std::string status_message(Status status, const Termination& termination) {
  switch (status) {
    case Status::exhausted: return "every candidate was visited";
    case Status::target_reached: return "the target was reached (" + limit_text(Limit::target, termination) + ")";
    case Status::stalled: return "no improvement within " + limit_text(Limit::max_stall, termination);
    case Status::visit_limit: return limit_text(Limit::max_visits, termination) + " reached";
    case Status::time_limit: return limit_text(Limit::time_limit, termination) + " reached";
    case Status::evaluation_limit: return limit_text(Limit::max_evaluations, termination) + " reached";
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
