#include "api/verification.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace holdfast::api {
namespace {

// JSON has no infinity or NaN: such values are written as null.
nlohmann::json finite_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

// The set's wrenches, as the check takes them (in ascending element order).
Eigen::MatrixXd set_wrenches(const Problem& problem, const Result& result) {
  std::vector<int> sorted = result.elements;
  std::sort(sorted.begin(), sorted.end());
  Eigen::MatrixXd wrenches;
  problem.wrenches().gather(sorted, wrenches);
  return wrenches;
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

check::CheckResult run_check(const Eigen::MatrixXd& wrenches, const check::Claim& claim, const WrenchTable& table,
                             const std::atomic<bool>* cancel) {
  check::CheckOptions options;
  options.ipopt.cancel = cancel;
  if (table.settings().force_norm == ForceNorm::linf) options.linf_edges_per_contact = table.edges_per_contact();
  return check::check_q1(wrenches, claim, options);
}

check::CheckResult verify_result(const Problem& problem, const Result& result) {
  Directions directions;
  problem.evaluate(result.elements, &directions);
  return run_check(set_wrenches(problem, result), claim_of(result.quality, directions), problem.wrenches());
}

namespace {

// The ray LPs of `table`'s task wrenches into the wrench set of `wrenches`, under the table's norm.
check::TaskCheck task_check(const Eigen::MatrixXd& wrenches, const WrenchTable& table, double factor,
                            const std::atomic<bool>* cancel = nullptr) {
  const bool linf = table.settings().force_norm == ForceNorm::linf;
  check::IpoptSettings settings;
  settings.cancel = cancel;
  return check::check_task_factor(wrenches, table.tasks(), factor, linf ? table.edges_per_contact() : 0, settings);
}

}  // namespace

std::optional<check::TaskCheck> verify_task_factor(const Problem& problem, const Result& result) {
  if (!result.quality.task_factor) return std::nullopt;
  return task_check(set_wrenches(problem, result), problem.wrenches(), *result.quality.task_factor);
}

SetVerification verify_whole_set(const WrenchTable& table, const check::Claim& claim, const Quality& quality,
                                 const std::atomic<bool>* cancel) {
  SetVerification verified;
  verified.result = run_check(table.wrenches(), claim, table, cancel);
  verified.cancelled = verified.result.cancelled;
  if (!verified.cancelled && quality.task_factor) {
    verified.task = task_check(table.wrenches(), table, *quality.task_factor, cancel);
    if (verified.task->cancelled) {
      verified.task.reset();
      verified.cancelled = true;
    }
  }
  return verified;
}

nlohmann::json task_check_json(const check::TaskCheck& task) {
  return {{"agrees", task.agrees},          {"lp_task_factor", task.lp_factor},
          {"lp_task_wrench", task.lp_wrench}, {"lp_rays", task.rays},
          {"disagreement", task.disagreement}, {"tolerance", task.tolerance}};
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

SetCheck check_set(const ContactSet& set, std::optional<double> given_q1, const std::atomic<bool>* cancel) {
  if (given_q1 && !(*given_q1 >= 0.0 && std::isfinite(*given_q1))) {
    throw std::invalid_argument(fmt::format("--q1 must be a number >= 0, got {}", *given_q1));
  }
  SetCheck checked;
  Directions directions;
  checked.kernel = Evaluator(set.table, set.settings.kernel).evaluate(set.all(), QualityParts::ball_only, &directions);
  check::Claim claim = claim_of(checked.kernel, directions);
  if (given_q1) {
    // A value from elsewhere; the kernel's critical directions still aim the first rays.
    claim.q1 = *given_q1;
    claim.force_closure = *given_q1 > 0.0;
    claim.source = "given";
    checked.given = true;
  }
  SetVerification verified = verify_whole_set(*set.table, claim, checked.kernel, cancel);
  checked.result = std::move(verified.result);
  checked.task = std::move(verified.task);
  checked.cancelled = verified.cancelled;
  return checked;
}

nlohmann::json set_check_json(const ContactSet& set, const SetCheck& checked) {
  nlohmann::json json = check_json(checked.result);
  json["command"] = "check";
  json["kernel_q1"] = checked.kernel.q1;
  json["kernel_force_closure"] = checked.kernel.force_closure;
  json["cancelled"] = checked.cancelled;
  if (checked.task) {
    const check::TaskCheck& task = *checked.task;
    json["task_factor"] = task.claimed_factor;
    json["task_wrench"] = checked.kernel.task_wrench;
    json["task_check"] = task_check_json(task);
    json["agrees"] = checked.result.agrees && task.agrees;
  }
  if (checked.cancelled) json["agrees"] = false;  // an unfinished check agrees with nothing
  json.update(contact_set_json(set));
  json["version"] = HOLDFAST_VERSION;
  return json;
}

}  // namespace holdfast::api
