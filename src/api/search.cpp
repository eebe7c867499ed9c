#include "api/search.h"

#include "api/evaluation_fields.h"
#include "api/output.h"
#include "api/verification.h"

#include <holdfast/result_json.h>
#include <registry.h>

#include <mutex>
#include <stdexcept>

namespace holdfast::api {
namespace {

bool given_flag(ParamMap& request, const std::string& name) {
  const auto it = request.find(name);
  if (it == request.end()) return false;
  const std::string value = it->second;
  request.erase(it);
  if (value == "true") return true;
  if (value == "false") return false;
  throw std::invalid_argument("--" + name + ": '" + value + "' is not valid (expected true or false)");
}

}  // namespace

SearchRequest parse_search_request(Request request) {
  SearchRequest parsed;
  if (const auto it = request.find("solver"); it != request.end()) {
    parsed.solver = it->second;
    request.erase(it);
  }
  const SolverEntry& entry = find_solver(parsed.solver);
  parsed.case_settings = CaseSettings::take(request, /*search=*/true);
  parsed.run = RunSettings::declaration().parse(take_settings(request, RunSettings::declaration().settings()), "a run");
  parsed.limits = Termination::declaration().parse(take_settings(request, Termination::declaration().settings()),
                                                    "the limits");
  parsed.limits.validate();
  entry.require_honoured(parsed.limits);
  parsed.verify = given_flag(request, "verify");
  if (given_flag(request, "polish")) {
    if (parsed.solver == PolishSolver::kId) {
      throw std::invalid_argument("--polish: --solver polish polishes its result already");
    }
    parsed.polish = take_polish_settings(request);
  }
  parsed.solver_settings = request;
  entry.make(parsed.solver_settings, parsed.run);  // refuses a setting the solver does not have
  return parsed;
}

SearchRun run_search(const ModelSource& source, const SearchRequest& request, const RunCallbacks& callbacks) {
  SearchRun run;
  run.source = source;
  run.request = request;
  // The paper states its neighbourhood for the 2D examples too, and a sweep takes it for every
  // model: accepted, and said to change nothing.
  if (source.model->dimension() == 2 && request.solver_settings.count("neighborhood") != 0) {
    run.notes.push_back("--neighborhood changes nothing on a contour: its segments meet only at their ends, so "
                        "both neighbourhoods are the same");
  }
  run.problem = request.case_settings.problem(source.model, source.refine);
  run.solver = find_solver(request.solver).make(request.solver_settings, request.run);
  if (callbacks.progress) {
    // Solvers report from their threads; a front end's callback need not be thread-safe.
    auto mutex = std::make_shared<std::mutex>();
    run.solver->set_progress([mutex, progress = callbacks.progress](const Progress& event) {
      std::lock_guard<std::mutex> lock(*mutex);
      progress(event);
    });
  }
  Termination termination = request.limits;
  termination.cancel = callbacks.cancel;
  run.result = run.solver->solve(*run.problem, termination);
  // The search's limits bound the search; the polishing has its own budget (and stops when cancelled).
  if (request.polish && !run.result.contacts.empty()) {
    Termination polish_limits;
    polish_limits.cancel = callbacks.cancel;
    run.polished = polish_result(*run.problem, run.result, *request.polish, polish_limits);
  }
  run.cancelled = callbacks.cancel != nullptr && callbacks.cancel->load();
  // A cancelled run is reported as it stands, unchecked.
  if (request.verify && !run.cancelled) {
    run.verification = verify_result(*run.problem, run.result);
    run.task_verification = verify_task_factor(*run.problem, run.result);
  }
  return run;
}

nlohmann::json SearchRun::json() const {
  const Model& model = problem->model();
  Termination termination = request.limits;
  nlohmann::json json = solve_json(result, solver->settings(), termination, solver->run_settings());
  json["command"] = "search";
  json["model"] = source.name;
  json["refine"] = source.refine;
  json["dimension"] = model.dimension();
  json["element_count"] = model.element_count();
  json["points"] = problem->points();
  json["measure"] = to_string(problem->measure());
  json["rank_nonclosure"] = to_string(problem->ranking());
  json["kernel"] = to_string(problem->kernel());
  json["candidates"] =
      problem->all_elements_are_candidates() ? nlohmann::json("all") : nlohmann::json(problem->candidates());
  json["candidate_count"] = problem->candidates().size();
  // What the candidates were chosen by, as typed: `candidates` alone lists thousands of ids.
  json["region"] = request.case_settings.printed("region");
  json["exclude_region"] = request.case_settings.printed("exclude-region");
  JsonFields task;
  write_task_settings(task, request.case_settings);
  json.update(task.take());
  json.update(contact_json(problem->contact_settings(), problem->frame(), model.dimension()));
  if (!model.closed()) json["open_surface"] = open_surface_json(model);
  const std::string hint = closure_hint(problem->points(), model.dimension(), problem->contact_settings().mu);
  if (!result.quality.force_closure && !hint.empty()) json["hint"] = hint;
  json["version"] = HOLDFAST_VERSION;
  if (!notes.empty()) json["notes"] = notes;
  if (verification) json["verify"] = check_json(*verification);
  if (verification && task_verification) {
    json["verify"]["task_check"] = task_check_json(*task_verification);
    json["verify"]["agrees"] = verified();  // as `check --json`'s: both checks
  }
  if (request.polish) {
    json["polished"] = polished ? polish_json(*problem, result, *polished, *request.polish) : nlohmann::json();
  }
  return json;
}

}  // namespace holdfast::api
