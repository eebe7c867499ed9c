#include "commands.h"

#include "batch_evaluate.h"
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

std::string describe_model(const Model& model, int refine) {
  return fmt::format("{} ({}D, {} {}{})", model.source(), model.dimension(), model.element_count(),
                     model.dimension() == 2 ? "segments" : "triangles",
                     refine > 0 ? ", refined " + count_of(refine, "time") : "");
}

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
    const auto limits = limit_flags(entry.honoured_limits);
    out << indented_paragraph("limits it honours: " + (limits.empty() ? "none" : join_alternatives(limits, "and")), 2);
    if (entry.settings.empty()) out << "  no settings of its own\n";
    for (const auto& setting : entry.settings) print_setting(out, setting);
    out << '\n';
  }
  out << "settings of the run, taken by every solver:\n";
  for (const auto& setting : RunSettings::declaration().settings()) print_setting(out, setting);
}

// The contacts' poses, in six significant digits (what a person reads; JSON and --contacts-out
// carry every digit).
void print_contacts(std::ostream& out, const std::vector<Contact>& contacts, int dimension) {
  if (contacts.empty()) return;
  auto coordinates = [dimension](const Eigen::Vector3d& raw) {
    const Eigen::Vector3d v = raw.array() + 0.0;  // -0 reads as 0
    return dimension == 2 ? fmt::format("({:.6g}, {:.6g})", v.x(), v.y())
                          : fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x(), v.y(), v.z());
  };
  out << fmt::format("contacts       {:>7}  {:<36} {}\n", "element", "point", "inward normal");
  for (const auto& contact : contacts) {
    out << fmt::format("               {:>7}  {:<36} {}\n",
                       contact.element >= 0 ? std::to_string(contact.element) : std::string("-"),
                       coordinates(contact.point), coordinates(contact.normal));
  }
}

void print_quality(std::ostream& out, const Quality& quality, const std::string& hint = "") {
  out << fmt::format("force closure  {}\n", quality.force_closure ? "yes" : "no");
  if (!quality.force_closure && !hint.empty()) out << fmt::format("hint           {}\n", hint);
  out << fmt::format("Q1             {}\n", human(quality.q1));
  out << fmt::format("Q2             {}\n", quality.volume_computed ? human(quality.q2) : "not computed");
  out << fmt::format("Q3             {}\n", quality.volume_computed ? human(quality.q3) : "not computed");
  out << fmt::format("signed Q1      {}\n", human(quality.signed_q1));
  if (quality.task_factor) {
    out << fmt::format("task factor    {} (limited by task wrench {})\n", human(*quality.task_factor), quality.task_wrench);
  }
}

}  // namespace

api::ModelSource load_refined_model(const ModelOptions& options, const std::string& flag) {
  return api::load_model_source(options.path, options.refine, flag);
}

namespace {

// What info adds when regions are given: how many elements they leave to choose from.
struct InfoSelection {
  std::optional<std::size_t> count;
  std::string given;  // the flags, as the settings print them
};

InfoSelection info_selection(const CaseSettings& settings, const Model& model, int refine) {
  InfoSelection selection;
  if (!settings.regions && !settings.excluded_regions) return selection;
  selection.count = settings.selection(model, refine).size();
  if (settings.regions) selection.given = "--region " + regions_text(*settings.regions);
  if (settings.excluded_regions) {
    selection.given += (selection.given.empty() ? "" : " ") + std::string("--exclude-region ") +
                       regions_text(*settings.excluded_regions);
  }
  return selection;
}

// info on a mesh that is not closed: what is wrong and where, with closed false (exit 0), as the
// SPEC asks. `surface` is the mesh as an open surface when it is one (consistently oriented, no
// edge on more than two triangles): what --allow-open takes, and info says what that uses; the
// other commands refuse it without that option, and every other open mesh.
std::optional<int> report_open_mesh(const InfoOptions& info, std::ostream& out, const Model* surface = nullptr,
                                    const InfoSelection& selection = {}) {
  const std::string extension = file_extension(info.model.path);
  if (extension == "xy" || extension == "csv") return std::nullopt;
  std::error_code ignored;
  if (std::filesystem::is_directory(info.model.path, ignored)) return std::nullopt;  // load_model says so
  const RawMesh mesh = read_mesh_file(info.model.path);
  // Only a mesh that fails for being open is reported; other faults keep the model's own error.
  const int vertex_count = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= vertex_count || t[k] == t[(k + 1) % 3]) return std::nullopt;
    }
  }
  const SurfaceDefects defects = surface_defects(mesh);
  if (defects.closed() || mesh.triangles.empty()) return std::nullopt;
  if (!info.distance_map.empty()) {
    throw InputError(info.model.path, 0, "the mesh is not closed: no distance map (see 'holdfast info " +
                                             info.model.path + "')");
  }
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  }
  const auto [a, b] = defects.first_edge;
  const double scale = (hi - lo).norm();
  if (info.model.json) {
    nlohmann::json json = {
        {"model", info.model.path},
        {"refine", info.model.refine},
        {"dimension", 3},
        {"elements", mesh.triangles.size()},
        {"element_count", mesh.triangles.size()},
        {"element_kind", "triangle"},
        {"vertices", mesh.vertices.size()},
        {"closed", false},
        {"boundary_edges", defects.boundary_edges},
        {"nonmanifold_edges", defects.nonmanifold_edges},
        {"first_open_edge",
         {{"vertices", {a, b}},
          {"points", {point_json(mesh.vertices[a], 3), point_json(mesh.vertices[b], 3)}},
          {"line", defects.first_edge_line == 0 ? nlohmann::json() : nlohmann::json(defects.first_edge_line)}}},
        {"surface_area", area},
        {"bounding_box", {{"min", point_json(lo, 3)}, {"max", point_json(hi, 3)}}},
    };
    if (surface) {
      json["open_surface"] = api::open_surface_json(*surface);
      json["centroid"] = point_json(surface->centroid(), 3);  // the area centroid
      json["rho"] = surface->radius_about(surface->centroid());
    }
    if (selection.count) json["selected"] = *selection.count;
    out << json_text(json, 2) << '\n';
    return 0;
  }
  const auto line = [&out](const std::string& label, const std::string& value) {
    out << fmt::format("{:<16}{}\n", label, value);
  };
  line("model", fmt::format("{} (3D, {})", info.model.path, count_of(static_cast<long long>(mesh.triangles.size()), "triangle")));
  line("vertices", std::to_string(mesh.vertices.size()));
  line("closed", fmt::format("no: {} and {} (each edge of a closed mesh has exactly two triangles)",
                             count_of(defects.boundary_edges, "boundary edge"),
                             count_of(defects.nonmanifold_edges, "non-manifold edge")));
  line("first open edge", fmt::format("vertices {} {}, {} to {}{}", a, b, human_point(mesh.vertices[a], 3, scale),
                                      human_point(mesh.vertices[b], 3, scale),
                                      defects.first_edge_line > 0 ? fmt::format(" (line {})", defects.first_edge_line) : ""));
  line("surface area", human(area));
  line("bounding box", human_point(lo, 3, scale) + " to " + human_point(hi, 3, scale));
  if (!surface) {
    out << labelled_line("note", "search, evaluate and check need a closed mesh, or an open surface (consistently "
                                 "oriented, no edge on more than two triangles) with --allow-open",
                         16);
    return 0;
  }
  const double rho = surface->radius_about(surface->centroid());
  // Long lines wrap under their label, as evaluate's do.
  out << labelled_line("open surface", std::string("search, evaluate and check take it with --allow-open; normals ") +
                                           (surface->reversed() ? "flipped (--flip-normals): clockwise seen from outside"
                                                                : "as its triangles wind: counter-clockwise seen from "
                                                                  "outside (--flip-normals turns them)"),
                       16);
  out << labelled_line("centroid", human_point(surface->centroid(), 3, rho) +
                                       "  (area centroid: the torque origin unless --torque-origin is given)",
                       16);
  line("rho", human(rho) + "  (largest distance from the area centroid to a vertex)");
  if (selection.count) {
    line("selected", fmt::format("{} of {} elements ({})", *selection.count, surface->element_count(), selection.given));
  }
  return 0;
}

}  // namespace

int info_command(const InfoOptions& info, std::ostream& out) {
  const ModelOptions& options = info.model;
  check_distance_map_options(info, nullptr);
  ParamMap given = info.surface;
  const CaseSettings settings = CaseSettings::take(given, /*search=*/true);
  api::ModelSource loaded;
  try {
    loaded = load_refined_model(options);
  } catch (const InputError&) {
    if (const auto status = report_open_mesh(info, out)) return *status;
    throw;
  }
  loaded.model = settings.surface(loaded.model);
  const Model& model = *loaded.model;
  const InfoSelection selection = info_selection(settings, model, options.refine);
  if (!model.closed()) return *report_open_mesh(info, out, &model, selection);
  nlohmann::json json = model_json(model, options.refine);
  if (selection.count) json["selected"] = *selection.count;
  if (!info.distance_map.empty()) json["distance_map"] = write_distance_map(info, model);
  if (options.json) {
    out << json_text(json, 2) << '\n';
    return 0;
  }
  const bool two_d = model.dimension() == 2;
  const double rho = model.radius_about(model.centroid());
  const auto line = [&out](const std::string& label, const std::string& value) {
    out << fmt::format("{:<16}{}\n", label, value);
  };
  const auto& box = json["bounding_box"];
  const auto corner = [&](const nlohmann::json& point) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < point.size(); ++i) p[i] = point[i].get<double>();
    return human_point(p, model.dimension(), rho);
  };
  line("model", describe_model(model, options.refine));
  line("vertices", std::to_string(model.vertex_count()));
  line("closed", std::string("yes, ") + (two_d ? (model.reversed() ? "clockwise" : "counter-clockwise")
                                               : (model.reversed() ? "facing inward" : "facing outward")));
  line(two_d ? "area" : "volume", human(model.content()));
  line(two_d ? "perimeter" : "surface area", human(json[two_d ? "perimeter" : "surface_area"].get<double>()));
  line("bounding box", corner(box["min"]) + " to " + corner(box["max"]));
  line("centroid", human_point(model.centroid(), model.dimension(), rho));
  line("rho", human(rho) + "  (largest distance from the centroid to a vertex)");
  const auto& sizes = json[two_d ? "segment_length" : "triangle_area"];
  line(two_d ? "segment length" : "triangle area",
       human(sizes["min"].get<double>()) + " to " + human(sizes["max"].get<double>()));
  if (selection.count) {
    line("selected", fmt::format("{} of {} elements ({})", *selection.count, model.element_count(), selection.given));
  }
  if (json.contains("distance_map")) {
    const auto& map = json["distance_map"];
    out << fmt::format("distance map {}: from element {}, {} distance, {} neighborhood, largest {}\n",
                       info.distance_map, *info.from, info.distance, info.neighborhood,
                       human(map["largest_distance"].get<double>()));
  }
  return 0;
}

int refine_command(const RefineOptions& options, std::ostream& out) {
  const api::ModelSource source = load_refined_model({options.path, options.times, false}, "--times");
  const Model& model = *source.model;
  save_model(model, options.output);
  if (options.json) {
    const nlohmann::json json{{"model", options.path}, {"times", options.times}, {"output", options.output},
                              {"elements", model.element_count()}, {"vertices", model.vertex_count()}};
    out << json_text(json, 2) << '\n';
  } else {
    out << fmt::format("wrote {}: {}, {} ({} refined {})\n", options.output,
                       count_of(model.element_count(), model.dimension() == 2 ? "segment" : "triangle"),
                       count_of(model.vertex_count(), "vertex", "vertices"), options.path, count_of(options.times, "time"));
  }
  return 0;
}

ContactSet read_contact_set(const EvaluateOptions& options) {
  if (options.elements.empty() == options.contacts.empty()) {
    throw std::invalid_argument("give exactly one of --elements ID,ID,... and --contacts FILE.csv");
  }
  ParamMap given = options.case_settings;
  const CaseSettings settings = CaseSettings::take(given, /*search=*/false);
  const api::ModelSource source = load_refined_model(options.model);
  if (!options.elements.empty()) return api::element_set(source, settings, parse_element_ids(options.elements, "--elements"));
  std::vector<long> lines;
  std::vector<Contact> contacts = read_contacts(options.contacts, source.model->dimension(), &lines);
  return api::pose_set(source, settings, std::move(contacts), options.contacts, std::move(lines));
}

// The task wrenches a result's task factor refers to, numbered as task_wrench counts them.
void print_task(std::ostream& out, const ContactSettings& settings, int dimension) {
  if (settings.task.empty() && !settings.gravity) return;
  std::string text;
  if (!settings.task.empty()) text = count_of(static_cast<long long>(settings.task.size()), "wrench") + " of --task";
  if (settings.gravity) {
    const Eigen::Vector3d& g = *settings.gravity;
    text += (text.empty() ? "" : ", then ") + std::string("the weight ") +
            (dimension == 2 ? fmt::format("({:.6g}, {:.6g})", g.x(), g.y())
                            : fmt::format("({:.6g}, {:.6g}, {:.6g})", g.x(), g.y(), g.z())) +
            " through the centroid";
  }
  out << fmt::format("task           {}\n", text);
}

void print_contact_set(std::ostream& out, const ContactSet& set) {
  out << fmt::format("model          {}\n", describe_model(set.model(), set.source.refine));
  if (set.by_elements) {
    out << fmt::format("elements       {}\n", join_ids(set.ids));
  } else {
    out << fmt::format("contacts       {} from {}\n", set.contacts.size(), set.contacts_file);
  }
  out << labelled_line("contacts are", contact_summary(set.contact, set.frame, set.model().dimension()));
  out << fmt::format("kernel         {}\n", to_string(set.settings.kernel));
  out << fmt::format("force norm     {}\n", to_string(set.contact.force_norm));
  print_task(out, set.contact, set.model().dimension());
  print_contacts(out, set.contacts, set.model().dimension());
}

int evaluate_command(const EvaluateOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.sets.empty()) return evaluate_sets_command(options, out);
  const ContactSet set = read_contact_set(options);
  refuse_wrong_dimension(options.pictures, set.model());
  Directions directions;
  const Quality quality = Evaluator(set.table, set.settings.kernel)
                              .evaluate(set.all(), set.settings.quality, options.verify ? &directions : nullptr);
  if (!options.contacts_out.empty()) write_contacts_file(options.contacts_out, set.contacts, set.model().dimension(), err);
  Result evaluated;
  evaluated.contacts = set.contacts;
  evaluated.quality = quality;
  write_pictures(options.pictures, set.model(),
                 result_picture(options.model, evaluated, set.contact.mu, {}, "evaluated as given"), err);
  write_result_distance_map(options.pictures, options.model, set.model(),
                            set.contacts.empty() ? -1 : set.contacts.front().element,
                            to_string(Neighborhood::extended), to_string(DistanceKind::euclidean), err);
  std::optional<check::CheckResult> verification;
  if (options.verify) verification = run_check(set.table->wrenches(), claim_of(quality, directions), *set.table);
  const int status = verification && !verification->agrees ? 1 : 0;

  if (options.model.json) {
    nlohmann::json json = api::evaluation_json(set, quality);
    if (verification) json["verify"] = check_json(*verification);
    out << json_text(json, 2) << '\n';
    return status;
  }
  print_contact_set(out, set);
  print_quality(out, quality, closure_hint(static_cast<int>(set.contacts.size()), set.model().dimension(), set.contact.mu));
  if (verification) print_check(out, *verification);
  return status;
}

namespace {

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

void print_polished(std::ostream& out, const Problem& problem, const Result& start, const Result& polished,
                    const PolishOptions& options) {
  const Score before = problem.score(start.quality), after = problem.score(polished.quality);
  const auto measure = [&problem](const Score& score) {
    if (!score.force_closure) return "signed Q1";
    return problem.measure() == Measure::q1 ? "Q1" : problem.measure() == Measure::q2 ? "Q2" : "task factor";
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
  print_quality(out, result.quality, closure_hint(problem.points(), model.dimension(), problem.contact_settings().mu));
  out << fmt::format("status         {} after {} visits, {} evaluations, {:.3f} s\n", to_string(result.status),
                     result.visits, result.evaluations, result.seconds);
  if (!result.start.empty()) {
    // A start given as a set (--init) or made by another solver has no element of its own.
    out << fmt::format("best start     {}{}\n", result.start,
                       result.start_element >= 0 ? fmt::format(" (element {})", result.start_element) : "");
  }
  // Each start with the measure the search ranked it by, so the best start is visibly the best.
  const bool by_volume = problem.measure() == Measure::q2;
  for (const auto& run : result.runs) {
    out << fmt::format("  start {:<9} element {:<6} {} {:<16} {} after {}\n", run.start,
                       run.start_element >= 0 ? std::to_string(run.start_element) : std::string("-"),
                       by_volume ? "Q2" : "Q1", human(by_volume ? run.quality.q2 : run.quality.q1), to_string(run.status),
                       count_of(run.visits, "visit"));
  }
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

  ProgressLine progress(!options.quiet && ProgressLine::stderr_is_terminal());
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
  const int status = interrupted_status != 0 ? interrupted_status : verification && !verification->agrees ? 1 : 0;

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
  for (const auto& note : run.notes) err << "holdfast: note: " << note << '\n';
  if (options.model.json) {
    out << json_text(run.json(), 2) << '\n';
  } else {
    print_search(out, options, problem, *run.solver, result);
    if (polished) print_polished(out, problem, result, *polished, *request.polish);
    if (verification) print_check(out, *verification);
  }
  // Said on standard error too: a script that reads only the JSON has the status and the exit
  // status, a person at a terminal this line.
  if (interrupted_status != 0) {
    out.flush();
    err << "holdfast: search interrupted by " << InterruptGuard::signal_name()
        << ": the best set so far is printed, with status " << to_string(result.status) << '\n';
  }
  return status;
}

}  // namespace holdfast::cli
