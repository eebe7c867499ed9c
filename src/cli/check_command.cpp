#include "check_command.h"

#include "commands.h"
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

// JSON has no infinity or NaN: such values are written as null.
nlohmann::json finite_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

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

check::Claim claim_of(const Quality& quality, const Directions& directions) {
  check::Claim claim;
  claim.q1 = quality.q1;
  claim.force_closure = quality.force_closure;
  claim.critical_directions = directions;
  claim.source = "kernel";
  return claim;
}

check::CheckResult run_check(const Eigen::MatrixXd& wrenches, const check::Claim& claim) {
  return check::check_q1(wrenches, claim, check::CheckOptions{});
}

check::CheckResult verify_result(const Problem& problem, const Result& result) {
  Directions directions;
  problem.evaluate(result.elements, &directions);
  std::vector<int> sorted = result.elements;
  std::sort(sorted.begin(), sorted.end());
  Eigen::MatrixXd wrenches;
  problem.wrenches().gather(sorted, wrenches);
  return run_check(wrenches, claim_of(result.quality, directions));
}

nlohmann::json check_json(const check::CheckResult& result) {
  const check::CheckOptions options;
  nlohmann::json best;
  if (result.best_ray >= 0) {
    const check::Ray& ray = result.rays[static_cast<std::size_t>(result.best_ray)];
    best = {{"index", result.best_ray},
            {"source", check::to_string(ray.source)},
            {"start", ray.start},
            {"distance", finite_or_null(ray.distance)},
            {"primal_distance", finite_or_null(ray.primal_distance)},
            {"dual_distance", finite_or_null(ray.dual_distance)},
            {"status", check::to_string(ray.status)},
            {"direction", std::vector<double>(ray.direction.data(), ray.direction.data() + ray.direction.size())}};
  }
  const double claimed = result.claim.q1;
  return {
      {"agrees", result.agrees},
      {"verdict", result.verdict},
      {"claim_source", result.claim.source},
      {"claimed_q1", claimed},
      {"claimed_force_closure", result.claim.force_closure},
      {"lp_q1", result.lp_q1},
      {"lp_force_closure", result.lp_force_closure},
      {"critical_distance", finite_or_null(result.critical_distance)},
      {"disagreement", result.disagreement},
      {"relative_disagreement", claimed > 0.0 ? nlohmann::json(result.disagreement / claimed) : nlohmann::json()},
      {"tolerance", result.tolerance},
      {"relative_tolerance", options.relative_tolerance},
      {"absolute_tolerance", options.absolute_tolerance},
      {"closure_tolerance", options.closure_tolerance},
      {"wrench_scale", result.scale},
      {"span_dimension", result.span_dimension},
      {"closure",
       {{"status", check::to_string(result.closure_status)},
        {"s", finite_or_null(result.closure_s)},
        {"threshold", result.closure_threshold}}},
      {"rays",
       {{"count", result.rays.size()},
        {"critical", result.critical_rays},
        {"axis", result.axis_rays},
        {"random", result.random_rays},
        {"descent", result.descent_rays},
        {"failed", result.failed_rays},
        {"best", best}}},
      {"ipopt",
       {{"solves", result.lp_count},
        {"retries", result.retries},
        {"iterations", result.ipopt_iterations},
        {"largest_gap", result.largest_gap},
        {"tol", options.ipopt.tolerance},
        {"acceptable_tol", options.ipopt.acceptable_tolerance},
        {"max_iter", options.ipopt.max_iterations},
        {"mehrotra_algorithm", options.ipopt.mehrotra}}},
      {"seconds", result.seconds},
  };
}

void print_check(std::ostream& out, const check::CheckResult& result) {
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

int check_command(const CheckCommandOptions& options, std::ostream& out) {
  if (options.q1 && !(*options.q1 >= 0.0 && std::isfinite(*options.q1))) {
    throw std::invalid_argument(fmt::format("--q1 must be a number >= 0, got {}", *options.q1));
  }
  const ContactSet set = read_contact_set(options.set);
  Directions directions;
  const Quality kernel = Evaluator(set.table, kernel_from_string(options.set.contact.kernel))
                             .evaluate(set.all(), QualityParts::ball_only, &directions);
  check::Claim claim = claim_of(kernel, directions);
  if (options.q1) {
    // A value from elsewhere; the kernel's critical directions still aim the first rays.
    claim.q1 = *options.q1;
    claim.force_closure = *options.q1 > 0.0;
    claim.source = "given";
  }
  const check::CheckResult result = run_check(set.table->wrenches(), claim);
  const int status = result.agrees ? 0 : 1;

  if (options.set.model.json) {
    nlohmann::json json = check_json(result);
    json["command"] = "check";
    json["kernel_q1"] = kernel.q1;
    json["kernel_force_closure"] = kernel.force_closure;
    json.update(contact_set_json(set, options.set));
    json["version"] = HOLDFAST_VERSION;
    out << json_text(json, 2) << '\n';
    return status;
  }
  print_contact_set(out, set, options.set);
  if (options.q1) {
    out << fmt::format("kernel Q1      {} (not the value checked)\n", human(kernel.q1));
  }
  print_check(out, result);
  return status;
}

}  // namespace holdfast::cli
