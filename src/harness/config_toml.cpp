// The only translation unit that includes toml++ (a heavy header).
#include "harness/config_file.h"

#include "harness/number_list.h"

#include <holdfast/errors.h>
#include <holdfast/text_parsing.h>

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace holdfast::harness {
namespace {

namespace fs = std::filesystem;

// Keys are written with dashes, as the command line's flags; underscores are accepted.
std::string key_name(std::string_view key) {
  std::string name(key);
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

long line_of(const toml::node& node) { return static_cast<long>(node.source().begin.line); }

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

// A table's fields, each with its origin, refusing names that are not among `known`.
struct Fields {
  std::map<std::string, std::pair<const toml::node*, Origin>> by_name;

  Fields(const toml::table& table, const Origin& origin, const std::vector<std::string>& known) {
    for (auto&& [key, node] : table) {
      const std::string name = key_name(key.str());
      const Origin where = origin.child(name, static_cast<long>(key.source().begin.line));
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        where.refuse("unknown field (expected " + join_alternatives(known) + ")");
      }
      if (by_name.count(name)) where.refuse("given twice (once with '_', once with '-')");
      by_name.emplace(name, std::make_pair(&node, where));
    }
  }
  const toml::node* node(const std::string& name) const {
    const auto it = by_name.find(name);
    return it == by_name.end() ? nullptr : it->second.first;
  }
  const Origin& origin(const std::string& name) const { return by_name.at(name).second; }
};

std::string string_of(const toml::node& node, const Origin& origin) {
  if (!node.is_string()) origin.refuse("expected a string, found " + type_name(node));
  return std::string(*node.value<std::string_view>());
}

long long integer_of(const toml::node& node, const Origin& origin) {
  if (!node.is_integer()) origin.refuse("expected a whole number, found " + type_name(node));
  return *node.value<std::int64_t>();
}

bool boolean_of(const toml::node& node, const Origin& origin) {
  if (!node.is_boolean()) origin.refuse("expected true or false, found " + type_name(node));
  return *node.value<bool>();
}

const toml::table& table_of(const toml::node& node, const Origin& origin) {
  if (!node.is_table()) origin.refuse("expected a table, found " + type_name(node));
  return *node.as_table();
}

std::vector<std::string> string_list(const toml::node& node, const Origin& origin) {
  if (node.is_string()) return {string_of(node, origin)};
  if (!node.is_array()) origin.refuse("expected a string or an array of strings, found " + type_name(node));
  std::vector<std::string> items;
  for (const auto& item : *node.as_array()) items.push_back(string_of(item, origin));
  if (items.empty()) origin.refuse("an empty array");
  return items;
}

// A scalar as text: numbers in the shortest form that reads back exactly.
std::string scalar_text(const toml::node& node, const Origin& origin) {
  if (node.is_string()) return std::string(*node.value<std::string_view>());
  if (node.is_integer()) return std::to_string(*node.value<std::int64_t>());
  if (node.is_floating_point()) return format_number(*node.value<double>());
  if (node.is_boolean()) return *node.value<bool>() ? "true" : "false";
  origin.refuse("expected a string, a number or a boolean, found " + type_name(node));
}

// A number, a string (a list or range as on the command line) or an array of them, as the
// text the list parsers read: "3,5,7-9".
std::string list_text(const toml::node& node, const Origin& origin) {
  if (!node.is_array()) return scalar_text(node, origin);
  const toml::array& array = *node.as_array();
  // An array of rows (task = [[0, 0, -1], [1, 0, 0]]): the rows' text (join_rows).
  if (!array.empty() && std::all_of(array.begin(), array.end(), [](const toml::node& row) { return row.is_array(); })) {
    std::vector<std::string> rows;
    for (const auto& row : array) {
      for (const auto& item : *row.as_array()) {
        if (item.is_array() || item.is_table()) origin.refuse("expected rows of numbers, found deeper arrays");
      }
      rows.push_back(list_text(row, origin));
    }
    return join_rows(rows);
  }
  std::string text;
  for (const auto& item : *node.as_array()) {
    if (item.is_array() || item.is_table()) origin.refuse("expected numbers or ranges in the array, found " + type_name(item));
    text += (text.empty() ? "" : ",") + scalar_text(item, origin);
  }
  if (text.empty()) origin.refuse("an empty array");
  return text;
}

std::vector<int> int_list(const toml::node& node, const Origin& origin, long long minimum, long long maximum) {
  std::vector<long long> values;
  try {
    values = parse_integer_list(list_text(node, origin));
  } catch (const std::invalid_argument& error) {
    origin.refuse(error.what());
  }
  std::vector<int> ints;
  for (const long long value : values) {
    if (value < minimum || value > maximum) {
      origin.refuse("must be from " + std::to_string(minimum) + " to " + std::to_string(maximum) + ", got " +
                    std::to_string(value));
    }
    ints.push_back(static_cast<int>(value));
  }
  return ints;
}

std::vector<double> number_list(const toml::node& node, const Origin& origin) {
  try {
    return parse_number_list(list_text(node, origin));
  } catch (const std::invalid_argument& error) {
    origin.refuse(error.what());
  }
}

int bounded_int(const toml::node& node, const Origin& origin, long long minimum, long long maximum) {
  const long long value = integer_of(node, origin);
  if (value < minimum || value > maximum) {
    origin.refuse("must be from " + std::to_string(minimum) + " to " + std::to_string(maximum) + ", got " +
                  std::to_string(value));
  }
  return static_cast<int>(value);
}

// [limits] or limits = {...}: the Termination limits, by their declared names.
Termination read_limits(const toml::node& node, const Origin& origin, std::map<std::string, Origin>& origins) {
  const Fields fields(table_of(node, origin), origin, limit_names().names());
  GivenSettings given;
  for (const auto& [name, entry] : fields.by_name) {
    const auto& [value, where] = entry;
    origins["limits." + name] = where;
    given[name] = {scalar_text(*value, where), where};
  }
  return limits_from_given(given);
}

// settings = {...}: each value as text (arrays joined by commas, as on the command line).
GivenSettings read_settings(const toml::node& node, const Origin& origin) {
  GivenSettings settings;
  for (auto&& [key, value] : table_of(node, origin)) {
    const std::string name = key_name(key.str());
    const Origin where = origin.child(name, static_cast<long>(key.source().begin.line));
    if (settings.count(name)) where.refuse("given twice (once with '_', once with '-')");
    settings[name] = {list_text(value, where), where};
  }
  return settings;
}

const toml::array& tables_of(const toml::node& node, const Origin& origin, const std::string& header) {
  if (!node.is_array_of_tables()) origin.refuse("expected [[" + header + "]] tables, found " + type_name(node));
  return *node.as_array();
}

std::vector<ModelSpec> read_models(const toml::node& node, const Origin& origin, const std::string& root,
                                   int default_refine) {
  std::vector<ModelSpec> models;
  int index = 0;
  for (const auto& item : tables_of(node, origin, "model")) {
    const Origin entry{origin.file, line_of(item), "model[" + std::to_string(++index) + "]"};
    const Fields fields(*item.as_table(), entry, {"path", "refine", "points", "candidates", "limits", "solvers"});
    if (!fields.node("path")) entry.refuse("no path (the model file, or a glob such as \"datasets/*.off\")");
    ModelSpec shared;
    shared.refine = default_refine;
    if (const auto* value = fields.node("refine")) shared.refine = bounded_int(*value, fields.origin("refine"), 0, 12);
    if (const auto* value = fields.node("points")) shared.points = int_list(*value, fields.origin("points"), 1, 100000);
    if (const auto* value = fields.node("candidates")) {
      shared.candidates = list_text(*value, fields.origin("candidates"));
      shared.candidate_ids = int_list(*value, fields.origin("candidates"), 0, 1'000'000'000);
    }
    if (const auto* value = fields.node("limits")) shared.limits = read_limits(*value, fields.origin("limits"), shared.origins);
    if (const auto* value = fields.node("solvers")) shared.solvers = string_list(*value, fields.origin("solvers"));
    for (const auto& [name, found] : fields.by_name) shared.origins.emplace(name, found.second);
    const std::string pattern = string_of(*fields.node("path"), fields.origin("path"));
    for (const auto& file : expand_models(pattern, root, fields.origin("path"))) {
      ModelSpec model = shared;  // each file of a glob with the entry's fields
      model.name = file.name;
      model.path = file.path;
      model.hash = file.hash;
      model.origin = entry;
      models.push_back(std::move(model));
    }
  }
  return models;
}

std::vector<SolverVariant> read_solvers(const toml::node& node, const Origin& origin, const SolverList& solvers) {
  std::vector<SolverVariant> variants;
  int index = 0;
  for (const auto& item : tables_of(node, origin, "solver")) {
    const Origin entry{origin.file, line_of(item), "solver[" + std::to_string(++index) + "]"};
    const Fields fields(*item.as_table(), entry, {"id", "label", "settings", "limits", "warm-start"});
    if (!fields.node("id")) entry.refuse("no id (a solver of 'holdfast solvers', or \"*\" for every one)");
    const std::string id = string_of(*fields.node("id"), fields.origin("id"));
    if (id == "*") {
      if (fields.by_name.size() > 1) entry.refuse("id \"*\" (every solver) takes no other field");
      for (auto& variant : parse_solver_spec("*", entry, solvers)) variants.push_back(std::move(variant));
      continue;
    }
    SolverVariant variant;
    variant.id = id;
    variant.origin = entry;
    for (const auto& [name, found] : fields.by_name) variant.origins.emplace(name, found.second);
    try {
      find_entry(solvers, id);
    } catch (const std::invalid_argument& error) {
      fields.origin("id").refuse(error.what());
    }
    if (const auto* value = fields.node("settings")) variant.settings = read_settings(*value, fields.origin("settings"));
    if (const auto* value = fields.node("limits")) variant.limits = read_limits(*value, fields.origin("limits"), variant.origins);
    if (const auto* value = fields.node("warm-start")) variant.warm_start = boolean_of(*value, fields.origin("warm-start"));
    if (const auto* value = fields.node("label")) {
      variant.label = string_of(*value, fields.origin("label"));
      if (variant.label.empty()) fields.origin("label").refuse("an empty label");
    } else {
      variant.label = default_label(id, variant.settings);
    }
    variants.push_back(std::move(variant));
  }
  return variants;
}

std::vector<std::uint64_t> read_seeds(const toml::node& node, const Origin& origin) {
  std::vector<std::uint64_t> seeds;
  if (node.is_integer()) {  // a count
    const long long count = integer_of(node, origin);
    if (count < 1 || count > 100000) origin.refuse("a seed count must be from 1 to 100000 (or list the seeds: [0, 1, 2])");
    for (long long seed = 1; seed <= count; ++seed) seeds.push_back(static_cast<std::uint64_t>(seed));
    return seeds;
  }
  if (!node.is_array() && !node.is_string()) origin.refuse("expected a count or a list of seeds, found " + type_name(node));
  try {
    for (const long long seed : parse_integer_list(list_text(node, origin))) seeds.push_back(static_cast<std::uint64_t>(seed));
  } catch (const std::invalid_argument& error) {
    origin.refuse(error.what());
  }
  return seeds;
}

// The sweep's own fields, then its case settings (sweep_case_settings()).
std::vector<std::string> top_level_fields() {
  std::vector<std::string> all = {"name",  "root",       "refine",     "points", "mu",       "cone-edges", "seeds",
                                  "threads", "warm-start", "limits", "settings", "model",      "solver"};
  for (const auto& setting : sweep_case_settings()) all.push_back(setting.name);
  return all;
}

SweepSpec read_table(const toml::table& table, const std::string& path, const SolverList& solvers) {
  SweepSpec spec;
  spec.config_file = path;
  const Origin file{path, 0, ""};
  const Fields fields(table, file, top_level_fields());
  for (const auto& [name, found] : fields.by_name) spec.origins[name] = found.second;
  const auto field = [&](const std::string& name) { return fields.node(name); };
  const auto at = [&](const std::string& name) { return fields.origin(name); };

  std::string root = fs::path(path).parent_path().string();
  if (const auto* value = field("root")) {
    const std::string given = string_of(*value, at("root"));
    root = fs::path(given).is_absolute() ? given : (fs::path(root) / given).lexically_normal().string();
    if (std::error_code ignored; !fs::is_directory(root.empty() ? "." : root, ignored)) at("root").refuse("'" + given + "' is not a folder (relative to the config's)");
  }
  if (root.empty()) root = ".";
  if (const auto* value = field("name")) spec.name = string_of(*value, at("name"));
  int refine = 0;
  if (const auto* value = field("refine")) refine = bounded_int(*value, at("refine"), 0, 12);
  if (const auto* value = field("points")) spec.points = int_list(*value, at("points"), 1, 100000);
  if (const auto* value = field("mu")) spec.mu = number_list(*value, at("mu"));
  if (const auto* value = field("cone-edges")) spec.cone_edges = int_list(*value, at("cone-edges"), 3, 1000);
  GivenSettings case_given;
  for (const auto& setting : sweep_case_settings()) {
    if (const auto* value = field(setting.name)) case_given[setting.name] = {list_text(*value, at(setting.name)), at(setting.name)};
  }
  apply_case_given(case_given, spec.case_settings, spec.case_axes);
  if (const auto* value = field("seeds")) spec.seeds = read_seeds(*value, at("seeds"));
  if (const auto* value = field("threads")) spec.threads = bounded_int(*value, at("threads"), 0, 1024);
  if (const auto* value = field("warm-start")) spec.warm_start = boolean_of(*value, at("warm-start"));
  if (const auto* value = field("limits")) spec.limits = read_limits(*value, at("limits"), spec.origins);
  if (const auto* value = field("settings")) spec.common_settings = read_settings(*value, at("settings"));
  if (const auto* value = field("model")) spec.models = read_models(*value, at("model"), root, refine);
  if (const auto* value = field("solver")) spec.solvers = read_solvers(*value, at("solver"), solvers);
  return spec;
}

}  // namespace

SweepSpec read_sweep_config(const std::string& path, const SolverList& solvers) {
  if (std::error_code ignored; fs::is_directory(path, ignored)) throw InputError::cannot_open(path, "is a folder, not a sweep config");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError::cannot_open(path, "cannot open the sweep config");
  std::ostringstream text;
  text << in.rdbuf();
  toml::table table;
  try {
    table = toml::parse(text.str(), path);
  } catch (const toml::parse_error& error) {
    throw InputError(path, static_cast<long>(error.source().begin.line), std::string(error.description()));
  }
  return read_table(table, path, solvers);
}

}  // namespace holdfast::harness
