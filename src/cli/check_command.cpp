#include "check_command.h"

#include "commands.h"
#include "interrupt.h"
#include "output.h"

#include <holdfast/quality.h>
#include <holdfast/result_json.h>

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>

namespace holdfast::cli {
namespace {

std::string short_number(double value) { return fmt::format("{:.3g}", value); }

std::string closure_summary(const check::CheckResult& result) {
  switch (result.closure_status) {
    case check::LpStatus::skipped:
      return fmt::format("not needed: {} wrenches in {} dimensions span a flat H", result.wrench_count,
                         result.wrench_dimension);
    case check::LpStatus::infeasible:
      return "infeasible: the origin is not even in the wrenches' affine hull";
    case check::LpStatus::failed:
      return "Ipopt failed, retries included: the rays alone decide";
    case check::LpStatus::cancelled:
      return "interrupted before it finished";
    case check::LpStatus::optimal:
    case check::LpStatus::acceptable:
      break;
  }
  const std::string status = check::to_string(result.closure_status);
  if (result.closure_s < -result.closure_threshold) {
    return fmt::format("s = {} ({}): the origin is outside H", short_number(result.closure_s), status);
  }
  if (result.closure_s <= result.closure_threshold) {
    return fmt::format("s = {} ({}): the origin is on H's boundary (|s| <= {})", short_number(result.closure_s), status,
                       short_number(result.closure_threshold));
  }
  std::string where = ", strictly inside";
  if (result.flat()) {
    where = fmt::format(", which is flat (the wrenches span {} of {} dimensions)", result.span_dimension,
                        result.wrench_dimension);
  } else if (!result.lp_force_closure) {
    where = ", which is flat (no ray gets away from it)";
  }
  return fmt::format("s = {} ({}): the origin is in H{}", short_number(result.closure_s), status, where);
}

std::string rays_summary(const check::CheckResult& result) {
  if (result.rays.empty()) {
    return result.flat() ? "no rays needed: H is flat, so Q1 = 0" : "no rays needed";
  }
  std::string text = fmt::format("{} rays ({} critical, {} axis, {} random, {} descent", result.rays.size(),
                                 result.critical_rays, result.axis_rays, result.random_rays, result.descent_rays);
  if (result.failed_rays > 0) text += fmt::format(", {} failed", result.failed_rays);
  text += ")";
  if (result.best_ray >= 0) {
    const check::Ray& best = result.rays[static_cast<std::size_t>(result.best_ray)];
    text += fmt::format(", smallest r(u) along ray {} ({})", result.best_ray, check::to_string(best.source));
  }
  return text;
}

}  // namespace

void print_check(std::ostream& out, const check::CheckResult& result) {
  if (result.cancelled) {
    out << fmt::format("verdict        INTERRUPTED: {}\n", check::interrupted_progress(result));
    return;
  }
  const check::CheckOptions options;
  const check::Claim& claim = result.claim;
  out << fmt::format("LP check       {} Q1 against Ipopt's LPs; tolerance {} = max({} x Q1, {} x largest wrench {})\n",
                     claim.source == "kernel" ? "the kernel's" : "a given", short_number(result.tolerance),
                     short_number(options.relative_tolerance), short_number(options.absolute_tolerance),
                     human(result.scale));
  out << fmt::format("claimed Q1     {} ({}), force closure {}\n", human(claim.q1), claim.source,
                     claim.force_closure ? "yes" : "no");
  out << fmt::format("LP Q1          {}, {}\n", human(result.lp_q1), rays_summary(result));
  if (std::isfinite(result.critical_distance)) {
    out << fmt::format("r(u*)          {} along the kernel's nearest facet normal\n", human(result.critical_distance));
  }
  out << fmt::format("closure LP     {}\n", closure_summary(result));
  out << fmt::format("disagreement   {} (LP - claimed){}\n", short_number(result.disagreement),
                     claim.q1 > 0.0 ? fmt::format(", relative {}", short_number(result.disagreement / claim.q1)) : "");
  out << fmt::format("LP accuracy    primal-dual gap up to {} x the largest wrench; {} Ipopt solves{}, {} iterations, "
                     "{:.3f} s\n",
                     short_number(result.largest_gap), result.lp_count,
                     result.retries ? fmt::format(" ({} tried again after a failure)", result.retries) : "",
                     result.ipopt_iterations, result.seconds);
  out << fmt::format("verdict        {}: {}\n", result.agrees ? "AGREE" : "DISAGREE", result.verdict);
}

void print_task_check(std::ostream& out, const check::TaskCheck& task, int kernel_wrench) {
  out << fmt::format("task factor    {} (kernel, task wrench {}), {} (ray LPs, task wrench {}): {}\n",
                     human(task.claimed_factor), kernel_wrench, human(task.lp_factor), task.lp_wrench,
                     task.agrees ? "AGREE" : fmt::format("DISAGREE by {} (tolerance {})", human(task.disagreement),
                                                         human(task.tolerance)));
}

namespace {

// What an interrupted check had established: the kernel's Q1, and how far the LPs got.
std::string interrupted_summary(const api::SetCheck& checked) {
  const std::string kernel = fmt::format("the kernel's Q1 of the set is {} ({}force closure)", human(checked.kernel.q1),
                                         checked.kernel.force_closure ? "" : "not ");
  if (checked.result.cancelled) {
    return kernel + "; the LP check had not finished, so it has no verdict (" + check::interrupted_progress(checked.result) + ")";
  }
  if (checked.cancelled) return kernel + "; the LP check of Q1 finished, the task check had not";
  return kernel + "; the LP check had finished, its verdict is printed";
}

}  // namespace

int check_command(const CheckCommandOptions& options, std::ostream& out, std::ostream& err) {
  // From here on, so that a signal during the model's load stops the LPs before they begin.
  InterruptGuard guard;
  const ContactSet set = read_contact_set(options.set);
  const api::SetCheck checked = api::check_set(set, options.q1, InterruptGuard::flag());
  const int interrupted_status = InterruptGuard::exit_status();
  const bool agrees = !checked.cancelled && checked.result.agrees && (!checked.task || checked.task->agrees);
  const int status = interrupted_status != 0 ? interrupted_status : agrees ? 0 : 1;
  if (options.set.model.json) {
    out << json_text(api::set_check_json(set, checked), 2) << '\n';
  } else {
    print_contact_set(out, set);
    if (checked.given || checked.result.cancelled) {
      out << fmt::format("kernel Q1      {}{}\n", human(checked.kernel.q1),
                         checked.given ? " (not the value checked)" : "");
    }
    print_check(out, checked.result);
    if (checked.task) print_task_check(out, *checked.task, checked.kernel.task_wrench);
  }
  if (interrupted_status != 0) {
    out.flush();
    err << "holdfast: check interrupted by " << InterruptGuard::signal_name() << ": " << interrupted_summary(checked)
        << '\n';
  }
  return status;
}

}  // namespace holdfast::cli
