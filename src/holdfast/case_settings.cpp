#include "holdfast/case_settings.h"

#include "holdfast/element_ids.h"
#include "holdfast/errors.h"
#include "holdfast/task_factor.h"
#include "holdfast/text_parsing.h"

#include <algorithm>
#include <climits>
#include <limits>
#include <stdexcept>
#include <utility>

namespace holdfast {
namespace {

std::string join_numbers(const std::vector<double>& values) {
  std::string text;
  for (double value : values) text += (text.empty() ? "" : ",") + format_number(value);
  return text;
}

std::string join_element_ids(const std::vector<int>& ids) {
  std::string text;
  for (int id : ids) text += (text.empty() ? "" : ",") + std::to_string(id);
  return text;
}

// "x,y" or "x,y,z": the number of coordinates is checked against the model (contact()).
std::vector<double> parse_point(const Setting& setting, const std::string& text) {
  std::vector<double> point;
  const std::string what = "--" + setting.name + " coordinate";
  for (const auto& field : split_fields(text, /*commas_separate=*/true)) {
    point.push_back(parse_number(field, "", 0, what.c_str()));
  }
  if (point.size() != 2 && point.size() != 3) {
    throw std::invalid_argument("--" + setting.name + ": expected " + setting.allowed() + ", got '" + text + "'");
  }
  return point;
}

// The file's own errors (file:line: problem) under the flag's name, as every setting's are.
TaskFile parse_task(const Setting& setting, const std::string& text) {
  if (text.empty()) throw std::invalid_argument("--" + setting.name + ": no task wrench given");
  if (is_inline_task(text)) {
    try {
      return {text, parse_inline_task(text, "--" + setting.name)};
    } catch (const InputError& error) {
      const std::string place = error.line() > 0 ? ", wrench " + std::to_string(error.line()) : "";
      throw std::invalid_argument("--" + setting.name + " '" + text + "'" + place + ": " + error.problem());
    }
  }
  try {
    return {text, read_task_wrenches(text)};
  } catch (const InputError& error) {
    if (!error.unopened_file().empty()) {
      throw UnreadableSettingFile("--" + setting.name + " " + error.what(), error.unopened_file());
    }
    throw std::invalid_argument("--" + setting.name + " " + error.what());
  }
}

std::vector<double> parse_gravity(const Setting& setting, const std::string& text) {
  std::vector<double> weight = parse_point(setting, text);
  if (std::all_of(weight.begin(), weight.end(), [](double v) { return v == 0.0; })) {
    throw std::invalid_argument("--" + setting.name + ": a zero weight, got '" + text + "'");
  }
  return weight;
}

double parse_scale(const Setting& setting, const std::string& text) {
  const std::string what = "--" + setting.name + " (" + setting.allowed() + ")";
  return parse_number(text, "", 0, what.c_str());  // > 0 is ContactSettings::validate's to say
}

std::vector<int> parse_candidates(const Setting& setting, const std::string& text) {
  return read_element_id_text(text, "--" + setting.name);
}

std::vector<Region> parse_region_list(const Setting& setting, const std::string& text) {
  return parse_regions(text, "--" + setting.name);
}

// A ScopedCaseDeclarations' declarations, while one is alive.
const SettingsDeclaration<CaseSettings>* scoped_contact = nullptr;
const SettingsDeclaration<CaseSettings>* scoped_search = nullptr;

bool in(const SettingsDeclaration<CaseSettings>& declaration, const std::string& name) {
  for (const auto& setting : declaration.settings()) {
    if (setting.name == name) return true;
  }
  return false;
}

}  // namespace

const SettingsDeclaration<CaseSettings>& CaseSettings::production_contact_declaration() {
  static const auto declared =
      SettingsDeclaration<CaseSettings>()
          // At most 1e6 too, which ContactSettings::validate says in its own words.
          .number("mu", &CaseSettings::mu, 0.0, std::numeric_limits<double>::infinity(), "Coulomb friction coefficient at every contact (0 = frictionless)")
          .integer("cone-edges", &CaseSettings::cone_edges, 3, 1024,
                   "edges of the polyhedral friction cone (3D models only; at least 3)")
          .choice("cone-norm", &CaseSettings::cone_norm, cone_norm_names(),
                  "unit-normal: normal component 1 (GraspIt!, Dex-Net); unit-edge: unit edges (OpenRAVE, Simox)")
          .shaped<double>("lambda", &CaseSettings::lambda, "X", "a number > 0", "auto", parse_scale,
                          [](const double& value) { return format_number(value); },
                          "torque scale: auto = 1/rho (rho = largest distance from the torque origin to a vertex), "
                          "or a number > 0")
          .shaped<std::vector<double>>("torque-origin", &CaseSettings::torque_origin, "x,y[,z]", "x,y or x,y,z",
                                       "centroid", parse_point, join_numbers,
                                       "where torques are taken: centroid, or x,y[,z]")
          .choice("kernel", &CaseSettings::kernel, kernel_names(),
                  "how Q1 is computed: fast (an inner polytope grown toward the nearest facet) or hull (the full "
                  "qhull hull, the reference); both agree to 1e-9")
          .choice("force-norm", &CaseSettings::force_norm, force_norm_names(),
                  "how contact forces are bounded: l1 (their total normal force is 1, as in the paper) or linf (each "
                  "contact's normal force at most 1); sets that are not force closure have Q1 0 under both, and "
                  "searches rank them by the l1 signed Q1")
          .axis()
          .choice("quality", &CaseSettings::quality, quality_parts_names(),
                  "what a result reports: all (Q1, Q2 the hull volume, Q3) or q1 (Q1 alone, Q2 and Q3 not "
                  "computed: the volume is most of the cost of an evaluation in 3D; not with --measure q2)")
          .shaped<TaskFile>("task", &CaseSettings::task, "FILE", "a file of task wrenches (or inline ones)", "none", parse_task,
                            [](const TaskFile& file) { return file.path; },
                            "task wrenches, one a line: fx fy tz (2D) or fx fy fz tx ty tz (3D), torques about the "
                            "torque origin (or inline, ';' between wrenches: 0,0,-1;1,0,0, as Python's "
                            "task=[[0, 0, -1], [1, 0, 0]] arrives); every result then reports task_factor, the largest s with s t in the "
                            "wrench set for every task wrench t (0 when one is not resisted)")
          .reads_file([](const std::string& text) { return !is_inline_task(text); },
                      "the task wrenches inline (\"fx,fy,tz;fx,fy,tz\" or a list of rows)")
          .shaped<std::vector<double>>("gravity", &CaseSettings::gravity, "X,Y[,Z]", "x,y or x,y,z", "none",
                                       parse_gravity, join_numbers,
                                       "a task wrench: the force X,Y[,Z] (the weight) through the centroid, after "
                                       "the --task wrenches")
          .flag("allow-open", &CaseSettings::allow_open,
                "take an open surface (a scan): edges of one triangle allowed, none of more than two, consistently "
                "oriented; its normals as its triangles wind (counter-clockwise seen from outside), torques about "
                "its area centroid unless --torque-origin is given")
          .flag("flip-normals", &CaseSettings::flip_normals,
                "turn an open surface's normals (its triangles wind clockwise seen from outside)")
          .only_with("allow-open", {"true"}, "it turns an open surface's normals: give --allow-open");
  return declared;
}

const SettingsDeclaration<CaseSettings>& CaseSettings::production_search_declaration() {
  static const auto declared =
      SettingsDeclaration<CaseSettings>()
          .integer("points", &CaseSettings::points, 1, INT_MAX, "number of fixturing points m")
          .choice("measure", &CaseSettings::measure, measure_names(),
                  "what the search maximises: q1 (largest ball), q2 (hull volume) or task (the task factor, with --task or "
                  "--gravity; swap and anneal do not prune for it: signed Q1 bounds no task factor)")
          .choice("rank-nonclosure", &CaseSettings::rank_nonclosure, nonclosure_ranking_names(),
                  "how sets that are not force closure rank: signed-q1 (by distance to force closure, so the "
                  "search can climb) or zero (all equal, as in the paper)")
          .shaped<std::vector<int>>("candidates", &CaseSettings::candidates, "IDS|FILE", "element ids like 1,2,3 or a file of ids",
                                    "all", parse_candidates, join_element_ids,
                                    "elements that may be chosen: ids like 1,2,3 or a file of ids")
          .reads_file([](const std::string& text) { return !typed_as_list(text); },
                      "element ids (a list, or \"1,2,3\")")
          .shaped<std::vector<Region>>("region", &CaseSettings::regions, "KIND:ARGS",
                                       "normal:x,y,z:degrees, box:x0,y0,z0,x1,y1,z1 or group:NAME", "all",
                                       parse_region_list, regions_text,
                                       "only elements in this region (repeat for their union; with --candidates, "
                                       "those of both): normal:x,y,z:degrees (the element's outward normal, pointing "
                                       "away from the object, within that angle of x,y,z: normal:0,0,-1:30 is the "
                                       "base), box:x0,y0,z0,x1,y1,z1 (its centre inside), group:NAME (OBJ g or "
                                       "usemtl, PLY face property NAME=VALUE); 2D: normal:x,y:degrees, box:x0,y0,x1,y1")
          .repeatable()
          .shaped<std::vector<Region>>("exclude-region", &CaseSettings::excluded_regions, "KIND:ARGS",
                                       "normal:x,y,z:degrees, box:x0,y0,z0,x1,y1,z1 or group:NAME", "none",
                                       parse_region_list, regions_text,
                                       "no element in this region (repeatable; the forms of --region)")
          .repeatable();
  return declared;
}

const SettingsDeclaration<CaseSettings>& CaseSettings::contact_declaration() {
  return scoped_contact ? *scoped_contact : production_contact_declaration();
}

const SettingsDeclaration<CaseSettings>& CaseSettings::search_declaration() {
  return scoped_search ? *scoped_search : production_search_declaration();
}

ScopedCaseDeclarations::ScopedCaseDeclarations(SettingsDeclaration<CaseSettings> contact,
                                               SettingsDeclaration<CaseSettings> search)
    : contact_(std::move(contact)),
      search_(std::move(search)),
      previous_contact_(scoped_contact),
      previous_search_(scoped_search) {
  scoped_contact = &contact_;
  scoped_search = &search_;
}

ScopedCaseDeclarations::~ScopedCaseDeclarations() {
  scoped_contact = previous_contact_;
  scoped_search = previous_search_;
}

std::vector<Setting> CaseSettings::settings() {
  std::vector<Setting> all = contact_declaration().settings();
  for (auto& setting : search_declaration().settings()) all.push_back(setting);
  return all;
}

std::vector<Setting> CaseSettings::surface_settings() {
  std::vector<Setting> chosen;
  for (const auto& setting : settings()) {
    const std::string& name = setting.name;
    if (name == "allow-open" || name == "flip-normals" || name == "region" || name == "exclude-region") {
      chosen.push_back(setting);
    }
  }
  return chosen;
}

CaseSettings CaseSettings::take(ParamMap& given, bool search) {
  ParamMap contact, searched;
  for (auto it = given.begin(); it != given.end();) {
    if (in(contact_declaration(), it->first)) {
      contact.insert(*it);
    } else if (search && in(search_declaration(), it->first)) {
      searched.insert(*it);
    } else {
      ++it;
      continue;
    }
    it = given.erase(it);
  }
  CaseSettings settings = contact_declaration().parse(contact, "the contacts");
  search_declaration().parse_into(settings, searched, "a search");
  settings.cone_edges_given = contact.count("cone-edges") != 0;
  if (settings.candidates && !element_id_list(searched.at("candidates"))) settings.candidates_file = searched.at("candidates");
  return settings;
}

ContactSettings CaseSettings::contact(const Model& model) const {
  const int dimension = model.dimension();
  if (dimension == 2 && cone_edges_given) {
    throw std::invalid_argument("--cone-edges applies to 3D models only: a 2D contact's friction cone has its 2 edges");
  }
  ContactSettings settings;
  settings.mu = mu;
  settings.cone_edges = cone_edges;
  settings.cone_norm = cone_norm;
  settings.lambda = lambda;
  settings.force_norm = force_norm;
  settings.allow_open = allow_open;
  const std::size_t task_width = dimension == 2 ? 3 : 6;
  if (task && task->wrenches.front().size() != task_width) {
    throw std::invalid_argument("--task " + task->path + ": a " + std::to_string(dimension) + "D model takes " +
                                std::to_string(task_width) + " components a line (" +
                                (dimension == 2 ? "fx fy tz" : "fx fy fz tx ty tz") + "), its wrenches have " +
                                std::to_string(task->wrenches.front().size()));
  }
  if (task) settings.task = task->wrenches;
  if (gravity) {
    if (static_cast<int>(gravity->size()) != dimension) {
      throw std::invalid_argument("--gravity: a " + std::to_string(dimension) + "D model takes " +
                                  (dimension == 2 ? "x,y" : "x,y,z") + ", got '" + join_numbers(*gravity) + "'");
    }
    Eigen::Vector3d weight = Eigen::Vector3d::Zero();
    for (int i = 0; i < dimension; ++i) weight[i] = (*gravity)[i];
    settings.gravity = weight;
  }
  if (flip_normals && model.closed()) {
    throw std::invalid_argument("--flip-normals applies to an open surface: " + model.source() +
                                " is closed, its normals point inside it");
  }
  if (torque_origin) {
    if (static_cast<int>(torque_origin->size()) != dimension) {
      throw std::invalid_argument("--torque-origin: a " + std::to_string(dimension) + "D model takes " +
                                  (dimension == 2 ? "x,y" : "x,y,z") + " or centroid, got '" +
                                  join_numbers(*torque_origin) + "'");
    }
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    for (int i = 0; i < dimension; ++i) origin[i] = (*torque_origin)[i];
    settings.torque_origin = origin;
  }
  settings.validate();
  return settings;
}

std::shared_ptr<const Model> CaseSettings::surface(std::shared_ptr<const Model> model) const {
  if (!flip_normals) return model;
  contact(*model);  // a closed model refuses the flip, in the flag's words
  return std::make_shared<const Model>(model->with_normals_flipped());
}

std::vector<int> CaseSettings::selection(const Model& model, int refine) const {
  if (candidates) {
    check_element_ids(*candidates, model, refine,
                      candidates_file.empty() ? "--candidates" : "--candidates file " + candidates_file);
  }
  if (!regions && !excluded_regions) return candidates.value_or(std::vector<int>{});
  for (const auto& region : regions.value_or(std::vector<Region>{})) check_region(region, model, "--region");
  for (const auto& region : excluded_regions.value_or(std::vector<Region>{})) {
    check_region(region, model, "--exclude-region");
  }
  std::vector<int> selected = select_elements(model, candidates, regions.value_or(std::vector<Region>{}),
                                              excluded_regions.value_or(std::vector<Region>{}));
  if (selected.empty()) {
    std::string given = regions ? "--region " + regions_text(*regions) : "";
    if (excluded_regions) given += (given.empty() ? "" : " ") + std::string("--exclude-region ") + regions_text(*excluded_regions);
    throw std::invalid_argument(given + (candidates ? " with --candidates" : "") + ": selects no element of " +
                                model.source());
  }
  return selected;
}

std::unique_ptr<Problem> CaseSettings::problem(std::shared_ptr<const Model> model, int refine) const {
  model = surface(std::move(model));
  const ContactSettings settings = contact(*model);
  std::vector<int> chosen_from = selection(*model, refine);
  if (points < 1) throw std::invalid_argument("--points is required: the number of fixturing points m");
  return std::make_unique<Problem>(std::move(model), settings, points, measure, std::move(chosen_from),
                                   rank_nonclosure, kernel, quality);
}

SettingValues CaseSettings::values(bool search) const {
  SettingValues all = contact_declaration().values(*this);
  if (search) {
    for (auto& value : search_declaration().values(*this)) all.push_back(value);
  }
  return all;
}

std::string CaseSettings::printed(const std::string& name) const {
  for (const auto& value : values(/*search=*/true)) {
    if (value.name == name) return value.text();
  }
  throw std::logic_error("no case setting --" + name);
}

}  // namespace holdfast
