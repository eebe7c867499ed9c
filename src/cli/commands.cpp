#include "commands.h"

#include "output.h"
#include "progress.h"

#include <holdfast/errors.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/text_parsing.h>
#include <holdfast/wrench.h>
#include <registry.h>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <signal.h>  // sigaction (POSIX)

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <stdexcept>

namespace holdfast::cli {
namespace {

// Element ids typed as "3,17,42" (commas or spaces), each checked to be a whole number.
std::vector<int> parse_ids(const std::string& text, const std::string& flag) {
  std::vector<int> ids;
  for (const auto& field : split_fields(text, /*commas_separate=*/true)) {
    const bool digits = std::all_of(field.begin(), field.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!digits || field.size() > 9) {
      throw std::invalid_argument(flag + ": '" + field + "' is not an element id (a whole number >= 0)");
    }
    ids.push_back(std::stoi(field));
  }
  if (ids.empty()) throw std::invalid_argument(flag + ": no element ids given");
  return ids;
}

void check_ids(const std::vector<int>& ids, const Model& model, int refine, const std::string& flag) {
  std::vector<bool> seen(model.element_count(), false);
  for (int id : ids) {
    if (id >= model.element_count()) {
      throw std::invalid_argument(flag + ": element " + std::to_string(id) + " is out of range: the model" +
                                  (refine > 0 ? " refined " + std::to_string(refine) + " times" : "") + " has " +
                                  std::to_string(model.element_count()) + " elements (ids 0 to " +
                                  std::to_string(model.element_count() - 1) + ")");
    }
    if (seen[id]) throw std::invalid_argument(flag + ": element " + std::to_string(id) + " is repeated");
    seen[id] = true;
  }
}

}  // namespace

std::vector<int> read_candidates(const std::string& text, const Model& model, int refine) {
  const bool is_list =
      std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) || c == ',' || c == ' '; });
  std::vector<int> ids;
  if (is_list) {
    ids = parse_ids(text, "--candidates");
  } else {
    std::error_code ignored;
    if (std::filesystem::is_directory(text, ignored)) throw InputError(text, 0, "is a folder, not a candidates file");
    std::ifstream in(text);
    if (!in) throw InputError(text, 0, "cannot open the candidates file (--candidates takes ids like 1,2,3 or a file)");
    LineReader reader(in, text);
    std::string line;
    while (reader.next(line)) {
      for (const auto& field : split_fields(line, /*commas_separate=*/true)) {
        const long long id = parse_integer(field, text, reader.line_number(), "an element id");
        if (id < 0 || id > 1'000'000'000) throw InputError(text, reader.line_number(), "'" + field + "' is not an element id");
        ids.push_back(static_cast<int>(id));
      }
    }
    if (ids.empty()) throw InputError(text, 0, "no element ids found");
  }
  check_ids(ids, model, refine, is_list ? std::string("--candidates") : "--candidates file " + text);
  return ids;
}

namespace {

// Set from the signal handler: lock-free atomics are the only state it may touch.
std::atomic<bool> interrupted{false};
std::atomic<int> interrupt_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);
extern "C" void on_interrupt(int signal_number) {
  interrupt_signal.store(signal_number);
  interrupted.store(true);
}

// Ctrl-C (SIGINT) and SIGTERM stop a search at the next check; the best set so far is still
// reported, and the exit status (128 + the signal: 130, 143) tells a script that the run was
// cut short. The handler is one-shot: a second signal ends the program the usual way, should
// the search not reach a check (a long model load, say).
class InterruptGuard {
 public:
  InterruptGuard() {
    interrupted.store(false);
    interrupt_signal.store(0);
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // 0 when no signal came, else the exit status that says which one did.
  static int exit_status() {
    const int signal_number = interrupt_signal.load();
    return signal_number == 0 ? 0 : 128 + signal_number;
  }

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

nlohmann::json optional_json(const std::optional<long long>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json();
}
nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json();
}

std::string describe_model(const Model& model, int refine) {
  return fmt::format("{} ({}D, {} {}{})", model.source(), model.dimension(), model.element_count(),
                     model.dimension() == 2 ? "segments" : "triangles",
                     refine > 0 ? fmt::format(", refined {} times", refine) : "");
}

void print_quality(std::ostream& out, const Quality& quality) {
  out << fmt::format("force closure  {}\n", quality.force_closure ? "yes" : "no");
  out << fmt::format("Q1             {}\n", human(quality.q1));
  out << fmt::format("Q2             {}\n", human(quality.q2));
  out << fmt::format("Q3             {}\n", human(quality.q3));
  out << fmt::format("signed Q1      {}\n", human(quality.signed_q1));
}

}  // namespace

ContactSettings ContactOptions::resolve(int dimension) const {
  ContactSettings settings;
  settings.mu = mu;
  settings.cone_edges = cone_edges;
  settings.cone_norm = cone_norm_from_string(cone_norm);
  if (lambda != "auto") {
    const auto value = parse_number(lambda, "", 0, "--lambda (auto or a number > 0)");
    settings.lambda = value;
  }
  if (torque_origin != "centroid") {
    const auto fields = split_fields(torque_origin, /*commas_separate=*/true);
    if (static_cast<int>(fields.size()) != dimension) {
      throw std::invalid_argument("--torque-origin: a " + std::to_string(dimension) + "D model takes " +
                                  (dimension == 2 ? "x,y" : "x,y,z") + " or centroid, got '" + torque_origin + "'");
    }
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    for (int i = 0; i < dimension; ++i) origin[i] = parse_number(fields[i], "", 0, "--torque-origin coordinate");
    settings.torque_origin = origin;
  }
  settings.validate();
  return settings;
}

Model load_refined_model(const ModelOptions& options, const std::string& flag) {
  if (options.refine < 0 || options.refine > 12) {
    throw std::invalid_argument(flag + " must be from 0 to 12, got " + std::to_string(options.refine));
  }
  const Model model = load_model(options.path);
  // Refinement multiplies elements by 2 (2D) or 4 (3D) per level; refuse what cannot fit. A 3D
  // model with its wrench table takes about 600 bytes per triangle (3.1 million: 1.9 GB).
  const double factor = std::pow(model.dimension() == 2 ? 2.0 : 4.0, options.refine);
  if (model.element_count() * factor > 1e7) {
    throw std::invalid_argument(fmt::format("{}: {} {} would make {:.3g} elements (at most 1e7)", options.path, flag,
                                            options.refine, model.element_count() * factor));
  }
  return refine(model, options.refine);
}

int info_command(const ModelOptions& options, std::ostream& out) {
  const Model model = load_refined_model(options);
  const nlohmann::json json = model_json(model, options.refine);
  if (options.json) {
    out << json.dump(2) << '\n';
    return 0;
  }
  const bool two_d = model.dimension() == 2;
  out << fmt::format("model        {}\n", describe_model(model, options.refine));
  out << fmt::format("vertices     {}\n", model.vertex_count());
  out << fmt::format("closed       yes, {}\n", two_d ? (model.reversed() ? "clockwise" : "counter-clockwise")
                                                     : (model.reversed() ? "facing inward" : "facing outward"));
  out << fmt::format("{}         {}\n", two_d ? "area  " : "volume", human(model.content()));
  out << fmt::format("centroid     {}\n", human_point(model.centroid(), model.dimension()));
  out << fmt::format("rho          {}  (largest distance from the centroid to a vertex)\n",
                     human(model.radius_about(model.centroid())));
  const auto& sizes = json[two_d ? "segment_length" : "triangle_area"];
  out << fmt::format("{}  {} to {}\n", two_d ? "segment len" : "triangle ar", human(sizes["min"].get<double>()),
                     human(sizes["max"].get<double>()));
  return 0;
}

int refine_command(const RefineOptions& options, std::ostream& out) {
  const Model model = load_refined_model({options.path, options.times, false}, "--times");
  save_model(model, options.output);
  if (options.json) {
    out << nlohmann::json{{"model", options.path}, {"times", options.times}, {"output", options.output},
                          {"elements", model.element_count()}, {"vertices", model.vertex_count()}}
               .dump(2)
        << '\n';
  } else {
    out << fmt::format("wrote {}: {} {}, {} vertices ({} refined {} times)\n", options.output, model.element_count(),
                       model.dimension() == 2 ? "segments" : "triangles", model.vertex_count(), options.path,
                       options.times);
  }
  return 0;
}

int evaluate_command(const EvaluateOptions& options, std::ostream& out) {
  if (options.elements.empty() == options.contacts.empty()) {
    throw std::invalid_argument("give exactly one of --elements ID,ID,... and --contacts FILE.csv");
  }
  const Model model = load_refined_model(options.model);
  const ContactSettings settings = options.contact.resolve(model.dimension());
  const TorqueFrame frame = torque_frame(model, settings);

  std::vector<Contact> contacts;
  std::vector<int> ids;
  if (!options.elements.empty()) {
    ids = parse_ids(options.elements, "--elements");
    check_ids(ids, model, options.model.refine, "--elements");
    for (int id : ids) contacts.push_back({model.centre(id), model.inward_normal(id)});
  } else {
    contacts = read_contacts(options.contacts, model.dimension());
  }
  auto table = std::make_shared<const WrenchTable>(contacts, model.dimension(), settings, frame);
  std::vector<int> all(contacts.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const Quality quality = Evaluator(table).evaluate(all);

  if (options.model.json) {
    nlohmann::json json = quality_json(quality);
    json["command"] = "evaluate";
    json["model"] = options.model.path;
    json["refine"] = options.model.refine;
    json["dimension"] = model.dimension();
    json["element_count"] = model.element_count();
    json["elements"] = options.elements.empty() ? nlohmann::json() : nlohmann::json(ids);
    json["contacts"] = options.contacts.empty() ? nlohmann::json() : nlohmann::json(options.contacts);
    json["contact_count"] = contacts.size();
    json["wrenches"] = table->wrenches().cols();
    json.update(contact_json(settings, frame, model.dimension()));
    json["version"] = HOLDFAST_VERSION;
    out << json.dump(2) << '\n';
    return 0;
  }
  out << fmt::format("model          {}\n", describe_model(model, options.model.refine));
  if (!ids.empty()) {
    out << fmt::format("elements       {}\n", join_ids(ids));
  } else {
    out << fmt::format("contacts       {} from {}\n", contacts.size(), options.contacts);
  }
  out << fmt::format("contacts are   {}\n", contact_summary(settings, frame, model.dimension()));
  print_quality(out, quality);
  return 0;
}

int solvers_command(std::ostream& out) {
  for (const auto& entry : solver_registry()) {
    std::string settings;
    for (const auto& name : entry.settings) settings += (settings.empty() ? "" : ", ") + ("--" + name);
    out << fmt::format("{:<11} {}\n            settings: {}\n", entry.id, entry.summary, settings);
  }
  return 0;
}

int search_command(const SearchOptions& options, std::ostream& out) {
  // From the start, so that a signal during the model's load stops the search before it begins.
  InterruptGuard guard;
  auto model = std::make_shared<const Model>(load_refined_model(options.model));
  const ContactSettings settings = options.contact.resolve(model->dimension());
  std::vector<int> candidates;
  if (!options.candidates.empty()) {
    candidates = read_candidates(options.candidates, *model, options.model.refine);
  }
  if (options.points < 1) throw std::invalid_argument("--points must be >= 1, got " + std::to_string(options.points));
  const Problem problem(model, settings, options.points, measure_from_string(options.measure), candidates,
                        nonclosure_ranking_from_string(options.rank_nonclosure));

  ParamMap params{{"seed", options.seed}};
  auto pass = [&](const char* name, const std::optional<std::string>& value) {
    if (value) params[name] = *value;
  };
  pass("sampling", options.sampling);
  pass("distance", options.distance);
  pass("neighborhood", options.neighborhood);
  pass("starts", options.starts);
  pass("max-subsets", options.max_subsets);
  pass("threads", options.threads);
  if (params.count("sampling") && params["sampling"] == "manual" && options.candidates.empty()) {
    throw std::invalid_argument("--sampling manual visits the --candidates list in its order: give --candidates");
  }
  const auto solver = make_solver(options.solver, params);

  Termination termination;
  termination.max_visits = options.max_visited;
  termination.max_stall = options.max_stall;
  termination.max_evaluations = options.max_evaluations;
  termination.target_quality = options.target;
  termination.time_limit = options.time_limit;
  termination.cancel = &interrupted;
  termination.validate();

  ProgressLine progress(!options.quiet && ProgressLine::stderr_is_terminal());
  solver->set_progress([&](double, const std::string& line) { progress.update(line); });
  const Result result = solver->solve(problem, termination);
  progress.finish();

  const TorqueFrame& frame = problem.frame();
  if (options.model.json) {
    nlohmann::json json = result_json(result);
    json["command"] = "search";
    json["solver"] = result.solver;
    json["model"] = options.model.path;
    json["refine"] = options.model.refine;
    json["dimension"] = model->dimension();
    json["element_count"] = model->element_count();
    json["points"] = problem.points();
    json["measure"] = to_string(problem.measure());
    json["rank_nonclosure"] = to_string(problem.ranking());
    json["candidates"] = problem.all_elements_are_candidates() ? nlohmann::json("all") : nlohmann::json(candidates);
    json["candidate_count"] = problem.candidates().size();
    json.update(contact_json(settings, frame, model->dimension()));
    nlohmann::json solver_settings = nlohmann::json::object();
    for (const auto& [name, value] : solver->settings()) {
      std::string key = name;
      std::replace(key.begin(), key.end(), '-', '_');
      if (key != "seed") json[key] = value;
      solver_settings[key] = value;
    }
    json["solver_settings"] = solver_settings;
    json["limits"] = {{"max_visited", optional_json(options.max_visited)},
                      {"max_stall", optional_json(options.max_stall)},
                      {"max_evaluations", optional_json(options.max_evaluations)},
                      {"target", optional_json(options.target)},
                      {"time_limit", optional_json(options.time_limit)}};
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& run : result.runs) runs.push_back(result_json(run));
    json["runs"] = runs;
    json["version"] = HOLDFAST_VERSION;
    out << json.dump(2) << '\n';
    return InterruptGuard::exit_status();
  }

  out << fmt::format("model          {}\n", describe_model(*model, options.model.refine));
  out << fmt::format("search         {} for {} points, measure {}, {} candidates\n", result.solver, problem.points(),
                     to_string(problem.measure()), problem.candidates().size());
  out << fmt::format("contacts are   {}\n", contact_summary(settings, frame, model->dimension()));
  std::string solver_settings;
  for (const auto& [name, value] : solver->settings()) {
    solver_settings += (solver_settings.empty() ? "" : ", ") + name + " " + value;
  }
  out << fmt::format("settings       {}\n", solver_settings);
  out << fmt::format("elements       {}\n", result.elements.empty() ? "(none)" : join_ids(result.elements));
  print_quality(out, result.quality);
  out << fmt::format("status         {} after {} visits, {} evaluations, {:.3f} s\n", to_string(result.status),
                     result.visits, result.evaluations, result.seconds);
  if (!result.start.empty()) {
    out << fmt::format("best start     {} (element {})\n", result.start, result.start_element);
  }
  for (const auto& run : result.runs) {
    out << fmt::format("  start {:<9} element {:<6} Q1 {:<16} {} after {} visits\n", run.start, run.start_element,
                       human(run.quality.q1), to_string(run.status), run.visits);
  }
  return InterruptGuard::exit_status();
}

}  // namespace holdfast::cli
