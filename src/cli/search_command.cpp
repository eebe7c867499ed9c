#include "commands.h"
#include "result_text.h"

#include "check_command.h"
#include "help_format.h"
#include "interrupt.h"
#include "output.h"
#include "picture_output.h"
#include "progress.h"

#include <holdfast/contact.h>
#include <holdfast/element_ids.h>
#include <holdfast/errors.h>
#include <holdfast/mesh_io.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/result_json.h>
#include <holdfast/text_parsing.h>
#include <holdfast/wrench.h>
#include <api/search.h>
#include <polish/polish.h>
#include <registry.h>

#include <Eigen/Geometry>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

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

// "sampling deterministic, ..., starts closest,furthest,random; seed 1, threads 2"
std::string settings_line(const SettingValues& settings, const RunSettings& run) {
  std::string line;
  for (const auto& setting : settings) line += (line.empty() ? "" : ", ") + setting.name + " " + setting.text();
  return line + (line.empty() ? "" : "; ") + fmt::format("seed {}, threads {}", run.seed, run.thread_count());
}

void print_setting(std::ostream& out, const Setting& setting) {
  out << fmt::format("  {}  {}\n", setting.usage(), setting.default_text());
  out << indented_paragraph(setting.help_text(), 6);
}

std::vector<std::string> limit_flags(const std::vector<Limit>& limits) {
  std::vector<std::string> flags;
  for (const Limit limit : limits) flags.push_back("--" + limit_names().to_string(limit));
  return flags;
}

void print_solvers(std::ostream& out) {
  for (const auto& entry : solver_registry()) {
    out << fmt::format("{}: {}\n", entry.id, entry.summary);
    if (entry.deterministic) out << "  deterministic: every seed gives the same result\n";
    const auto limits = limit_flags(entry.honoured_limits());
    out << indented_paragraph("limits it honours: " + (limits.empty() ? "none" : join_alternatives(limits, "and")), 2);
    if (entry.settings.empty()) out << "  no settings of its own\n";
    for (const auto& setting : entry.settings) print_setting(out, setting);
    out << '\n';
  }
  out << "settings of the run, taken by every solver:\n";
  for (const auto& setting : RunSettings::declaration().settings()) print_setting(out, setting);
}

// The picture's second line: how the set was found.
std::string search_picture_line(const Result& result, const Problem& problem) {
  std::string line = fmt::format("{} search, {} after {} evaluations", result.solver, to_string(result.status),
                                 result.evaluations);
  // Short enough for the picture's width: the visit count is in the text and JSON output.
  if (!result.visited_elements.empty()) {
    line += fmt::format("; {} of {} candidates visited", result.visited_elements.size(), problem.candidates().size());
  }
  if (result.runs.size() > 1) line += fmt::format(" ({} starts)", result.runs.size());
  return line;
}

// What the search text calls the value a measure ranks by.
const char* measure_label(Measure measure) {
  return measure == Measure::q1 ? "Q1" : measure == Measure::q2 ? "Q2" : "task factor";
}

void print_polished(std::ostream& out, const Problem& problem, const Result& start, const Result& polished,
                    const PolishOptions& options) {
  const Score before = problem.score(start.quality), after = problem.score(polished.quality);
  const auto measure = [&problem](const Score& score) {
    return score.resists ? measure_label(problem.measure()) : "signed Q1";
  };
  const double gain = polish_gain(problem, start, polished);
  out << fmt::format("polished       {} ({}): {} {} -> {} {}, gain {}{}\n", polished.solver,
                     polish_algorithm_names().to_string(options.algorithm), measure(before), human(before.value),
                     measure(after), human(after.value), human(gain),
                     before.value != 0.0 ? fmt::format(" ({:+.3g} %)", 100.0 * gain / std::abs(before.value)) : "");
  out << fmt::format("elements       {}\n", join_ids(polished.elements));
  print_contacts(out, polished.contacts, problem.model().dimension());
  print_quality(out, polished.quality);
  out << fmt::format("status         {} after {} evaluations, {:.3f} s\n", to_string(polished.status),
                     polished.evaluations, polished.seconds);
}

void print_search(std::ostream& out, const SearchOptions& options, const Problem& problem, const Solver& solver,
                  const Result& result) {
  const Model& model = problem.model();
  out << fmt::format("model          {}\n", describe_model(model, options.model.refine));
  out << fmt::format("search         {} for {}, measure {}, {}\n", result.solver, count_of(problem.points(), "point"),
                     to_string(problem.measure()), count_of(static_cast<long long>(problem.candidates().size()), "candidate"));
  out << labelled_line("contacts are", contact_summary(problem.contact_settings(), problem.frame(), model.dimension()));
  out << fmt::format("kernel         {}\n", to_string(problem.kernel()));
  out << fmt::format("force norm     {}\n", to_string(problem.force_norm()));
  print_task(out, problem.contact_settings(), model.dimension());
  out << fmt::format("settings       {}\n", settings_line(solver.settings(), solver.run_settings()));
  out << fmt::format("elements       {}\n", result.elements.empty() ? "(none)" : join_ids(result.elements));
  print_contacts(out, result.contacts, model.dimension());
  if (result.contacts.empty()) {
    out << "quality        none: no set was evaluated\n";
  } else {
    print_quality(out, result.quality, closure_hint(problem.points(), model.dimension(), problem.contact_settings().mu));
  }
  out << fmt::format("status         {} after {} visits, {} evaluations, {:.3f} s\n", to_string(result.status),
                     result.visits, result.evaluations, result.seconds);
  if (!result.start.empty()) {
    // A start given as a set (--init) or made by another solver has no element of its own.
    out << fmt::format("best start     {}{}\n", result.start,
                       result.start_element >= 0 ? fmt::format(" (element {})", result.start_element) : "");
  }
  // Each start with the measure the search ranked it by, so the best start is visibly the best.
  const Measure measure = problem.measure();
  for (const auto& run : result.runs) {
    const double value = measure == Measure::q2     ? run.quality.q2
                         : measure == Measure::task ? run.quality.task_factor.value_or(0.0)
                                                    : run.quality.q1;
    out << fmt::format("  start {:<9} element {:<6} {} {:<16} {} after {}\n", run.start,
                       run.start_element >= 0 ? std::to_string(run.start_element) : std::string("-"), measure_label(measure),
                       run.contacts.empty() ? std::string("-") : human(value), to_string(run.status),
                       count_of(run.visits, "visit"));
  }
}

// --contacts-out, --svg, --ply and --distance-map, of a run that has a set.
void write_result_files(const SearchOptions& options, const api::SearchRun& run, std::ostream& err) {
  const Problem& problem = *run.problem;
  const Model& model = problem.model();
  const Result& result = run.result;
  const std::optional<Result>& polished = run.polished;
  const api::SearchRequest& request = run.request;
  const std::vector<Contact>& final_contacts = polished ? polished->contacts : result.contacts;
  if (!options.contacts_out.empty()) write_contacts_file(options.contacts_out, final_contacts, model.dimension(), err);
  // With --polish the picture shows the polished contacts (on their host elements), beside the
  // elements the search visited.
  report::ResultPicture picture =
      result_picture(options.model, polished ? *polished : result, problem.contact_settings().mu,
                     request.case_settings.candidates.value_or(std::vector<int>{}),
                     search_picture_line(result, problem) + (polished ? ", polished" : ""));
  picture.sampled = result.visited_elements;
  write_pictures(options.pictures, model, picture, err);
  auto setting = [&options](const char* name, const std::string& otherwise) {
    const auto it = options.solver_settings.find(name);
    return it != options.solver_settings.end() ? it->second : otherwise;
  };
  write_result_distance_map(options.pictures, options.model, model,
                            result.start_element >= 0 ? result.start_element
                                                      : (result.elements.empty() ? -1 : result.elements.front()),
                            setting("neighborhood", to_string(Neighborhood::extended)),
                            setting("distance", to_string(DistanceKind::euclidean)), err);
}

// The files asked for that a run without a set leaves unwritten, named in one line.
void say_files_not_written(const SearchOptions& options, std::ostream& err) {
  std::vector<std::string> files;
  for (const std::string* file : {&options.contacts_out, &options.pictures.svg, &options.pictures.ply,
                                  &options.pictures.distance_map}) {
    if (!file->empty()) files.push_back(*file);
  }
  if (files.empty()) return;
  err << fmt::format("holdfast: no set was evaluated, so {} {} not written\n", join_alternatives(files, "and"),
                     files.size() == 1 ? "was" : "were");
}

}  // namespace

int solvers_command(const SolversOptions& options, std::ostream& out) {
  if (options.json) {
    out << json_text(api::solvers(), 2) << '\n';
  } else {
    print_solvers(out);
  }
  return 0;
}

namespace {

// The request a search's flags make: the settings of every declaration, as typed.
api::Request search_request(const SearchOptions& options) {
  api::Request request = options.case_settings;
  for (const ParamMap* part : {&options.solver_settings, &options.run_settings, &options.limit_settings}) {
    request.insert(part->begin(), part->end());
  }
  request["solver"] = options.solver;
  if (options.polish) request["polish"] = "true";
  if (options.verify) request["verify"] = "true";
  return request;
}

}  // namespace

int search_command(const SearchOptions& options, std::ostream& out, std::ostream& err) {
  // Settings first: a wrong flag is refused before a large model is read.
  const api::SearchRequest request = api::parse_search_request(search_request(options));

  // From here on, so that a signal during the model's load stops the search before it begins.
  InterruptGuard guard;
  const api::ModelSource source = load_refined_model(options.model);
  const Model& model = *source.model;
  refuse_wrong_dimension(options.pictures, model);

  ProgressLine progress(ProgressLine::mode(options.quiet, options.progress, err), err);
  api::RunCallbacks callbacks;
  callbacks.progress = [&progress](const Progress& event) { progress.update(progress_line(event)); };
  callbacks.cancel = InterruptGuard::flag();
  const api::SearchRun run = api::run_search(source, request, callbacks);
  progress.finish();
  const Problem& problem = *run.problem;
  const Result& result = run.result;
  const std::optional<Result>& polished = run.polished;
  // An interrupted run is reported as it stands, unchecked, with the status that says so.
  const int interrupted_status = InterruptGuard::exit_status();
  const auto& verification = run.verification;
  const int status = interrupted_status != 0 ? interrupted_status : run.verified() ? 0 : 1;

  // Cancelled before it evaluated a set: nothing to draw or write but the result saying so.
  if (result.contacts.empty()) {
    say_files_not_written(options, err);
  } else {
    write_result_files(options, run, err);
  }
  for (const auto& note : run.notes) err << "holdfast: note: " << note << '\n';
  if (options.model.json) {
    out << json_text(run.json(), 2) << '\n';
  } else {
    print_search(out, options, problem, *run.solver, result);
    if (polished) print_polished(out, problem, result, *polished, *request.polish);
    if (verification) print_check(out, *verification);
    if (run.task_verification) print_task_check(out, *run.task_verification, result.quality.task_wrench);
  }
  // Said on standard error too: a script that reads only the JSON has the status and the exit
  // status, a person at a terminal this line.
  if (interrupted_status != 0) {
    out.flush();
    err << "holdfast: search interrupted by " << InterruptGuard::signal_name()
        << (result.contacts.empty() ? " before it evaluated a set: no set is printed, status "
                                    : ": the best set so far is printed, with status ")
        << to_string(result.status) << '\n';
  }
  return status;
}

}  // namespace holdfast::cli
