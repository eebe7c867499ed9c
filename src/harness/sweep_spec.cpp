#include "harness/sweep_spec.h"

#include "harness/number_list.h"

#include <holdfast/contact.h>
#include <holdfast/errors.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/result_json.h>
#include <holdfast/text_parsing.h>

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <set>
#include <stdexcept>

namespace holdfast::harness {
namespace {

namespace fs = std::filesystem;

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

// Setting names as declared use dashes; a config may write them with underscores.
std::string setting_name(std::string name) {
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

bool has_glob_characters(const std::string& pattern) { return pattern.find_first_of("*?[") != std::string::npos; }

bool declares(const SolverEntry& entry, const std::string& name) {
  return std::any_of(entry.settings.begin(), entry.settings.end(),
                     [&](const Setting& setting) { return setting.name == name; });
}

ParamMap params_of(const GivenSettings& settings) {
  ParamMap params;
  for (const auto& [name, given] : settings) params[name] = given.text;
  return params;
}

std::string setting_names(const SolverEntry& entry) {
  std::string names;
  for (const auto& setting : entry.settings) names += (names.empty() ? "" : ", ") + setting.name;
  return entry.id + ": " + (names.empty() ? "none" : names);
}

// The origin of the level that set `limit` for this model and variant: the most specific.
Origin limit_origin(const SweepSpec& spec, const ModelSpec& model, const SolverVariant& variant, Limit limit) {
  const std::string name = "limits." + limit_names().to_string(limit);
  const auto sets = [limit](const Termination& limits) {
    const auto given = limits.given_limits();
    return std::find(given.begin(), given.end(), limit) != given.end();
  };
  if (sets(variant.limits)) return variant.origin_of(name);
  if (sets(model.limits)) return model.origin_of(name);
  return spec.origin_of(name);
}

void validate_numbers(const SweepSpec& spec) {
  for (const double mu : spec.mu) {
    ContactSettings contact;
    contact.mu = mu;
    parsed_at(spec.origin_of("mu"), [&] { contact.validate(); return 0; });
  }
  for (const int edges : spec.cone_edges) {
    ContactSettings contact;
    contact.cone_edges = edges;
    parsed_at(spec.origin_of("cone-edges"), [&] { contact.validate(); return 0; });
  }
  if (spec.mu.empty()) spec.origin_of("mu").refuse("no friction value given");
  if (spec.cone_edges.empty()) spec.origin_of("cone-edges").refuse("no cone edges given");
  if (spec.seeds.empty()) spec.origin_of("seeds").refuse("no seed given");
  if (spec.threads < 0 || spec.threads > 1024) {
    spec.origin_of("threads").refuse("must be from 0 to 1024, got " + std::to_string(spec.threads));
  }
  validate_limits(spec.limits, spec.origin_of("limits"));
}

void validate_models(const SweepSpec& spec) {
  for (const auto& model : spec.models) {
    for (const auto& label : model.solvers) {
      const bool known = std::any_of(spec.solvers.begin(), spec.solvers.end(),
                                     [&](const SolverVariant& variant) { return variant.label == label; });
      if (known) continue;
      std::vector<std::string> labels;
      for (const auto& variant : spec.solvers) labels.push_back("'" + variant.label + "'");
      model.origin_of("solvers").refuse("no solver of this sweep has the label '" + label + "' (expected " +
                                        join_alternatives(labels) + ")");
    }
  }
  if (spec.models.empty()) {
    spec.origin_of("model").refuse("no model given (a [[model]] table with a path, or --model FILE)");
  }
  for (const auto& model : spec.models) {
    const auto& points = model.points ? *model.points : spec.points;
    const Origin where = model.points ? model.origin_of("points") : spec.origin_of("points");
    if (points.empty()) where.refuse("no number of points given for " + model.name + " (points = \"4-11\", or --points)");
    validate_limits(model.limits, model.origin_of("limits"));
  }
}

// Each setting alone first, so that a bad one is named with its own line; then all together
// (with the common settings the solver declares), for settings that rule each other out.
void validate_solver_settings(const SweepSpec& spec, const SolverVariant& variant, const SolverEntry& entry) {
  GivenSettings all = variant.settings;
  for (const auto& [name, given] : spec.common_settings) {
    if (declares(entry, name) && !all.count(name)) all[name] = given;
  }
  for (const auto& setting : all) {  // not a structured binding: clang 14 cannot capture one
    parsed_at(setting.second.origin, [&] { return entry.make({{setting.first, setting.second.text}}, RunSettings{}); });
  }
  parsed_at(variant.origin, [&] { return entry.make(params_of(all), RunSettings{}); });
}

void validate_warm_start(const SweepSpec& spec, const SolverVariant& variant, const SolverEntry& entry) {
  const bool warm = variant.warm_start.value_or(spec.warm_start);
  if (!warm) return;
  if (variant.warm_start && *variant.warm_start && !declares(entry, "init")) {
    variant.origin_of("warm-start").refuse("solver " + entry.id +
                                              " takes no initial set (no 'init' setting), so it cannot be warm-started");
  }
  if (variant.settings.count("init") && declares(entry, "init")) {
    variant.settings.at("init").origin.refuse("a warm-started solver gets its initial set from the sweep; "
                                              "set warm-start = false for this solver to give one");
  }
}

void validate_solvers(const SweepSpec& spec, const SolverList& solvers) {
  std::map<std::string, const SolverVariant*> labels;
  for (const auto& variant : spec.solvers) {
    const auto [seen, first] = labels.emplace(variant.label, &variant);
    if (!first) {
      const Origin& other = seen->second->origin;
      variant.origin_of("label").refuse("label '" + variant.label + "' is also that of " + other.field +
                                           (other.line > 0 ? " (line " + std::to_string(other.line) + ")" : "") +
                                           ": give each variant its own label");
    }
    const SolverEntry& entry = parsed_at(variant.origin_of("id"), [&]() -> const SolverEntry& {
      return find_entry(solvers, variant.id);
    });
    validate_solver_settings(spec, variant, entry);
    validate_warm_start(spec, variant, entry);
    validate_limits(variant.limits, variant.origin_of("limits"));
    const auto honoured = entry.honoured_limits();
    for (const auto& model : spec.models) {
      if (!model.runs(variant.label)) continue;
      const Termination limits = overlay(overlay(spec.limits, model.limits), variant.limits);
      for (const Limit limit : limits.given_limits()) {
        if (std::find(honoured.begin(), honoured.end(), limit) != honoured.end()) continue;
        try {
          entry.require_honoured(limits);  // names the first limit not honoured: this one
        } catch (const std::invalid_argument& error) {
          limit_origin(spec, model, variant, limit)
              .refuse(std::string(error.what()) + ", for " + model.name +
                      "; set it in the limits of the models or solvers it applies to");
        }
      }
    }
  }
  for (const auto& [name, given] : spec.common_settings) {
    const std::string& setting = name;  // clang 14 (the fuzz build) cannot capture a structured binding
    const bool used = std::any_of(spec.solvers.begin(), spec.solvers.end(), [&](const SolverVariant& variant) {
      return declares(find_entry(solvers, variant.id), setting);
    });
    if (used) continue;
    std::string known;
    for (const auto& variant : spec.solvers) known += (known.empty() ? "" : "; ") + setting_names(find_entry(solvers, variant.id));
    given.origin.refuse("no solver of this sweep declares a setting '" + name + "' (" + known + ")");
  }
}

}  // namespace

Origin ModelSpec::origin_of(const std::string& field) const {
  const auto it = origins.find(field);
  return it != origins.end() ? it->second : origin.child(field);
}

bool ModelSpec::runs(const std::string& label) const {
  return solvers.empty() || std::find(solvers.begin(), solvers.end(), label) != solvers.end();
}

Origin SolverVariant::origin_of(const std::string& field) const {
  const auto it = origins.find(field);
  return it != origins.end() ? it->second : origin.child(field);
}

Origin SweepSpec::origin_of(const std::string& field) const {
  const auto it = origins.find(field);
  if (it != origins.end()) return it->second;
  // Not given anywhere: a default, or missing; name the config (or the flag) it belongs in.
  if (config_file.empty()) return {"", 0, "--" + field};
  return {config_file, 0, field};
}

const SolverEntry& find_entry(const SolverList& solvers, const std::string& id) {
  std::vector<std::string> known;
  for (const auto& entry : solvers) {
    if (entry.id == id) return entry;
    known.push_back(entry.id);
  }
  throw std::invalid_argument("unknown solver '" + id + "' (expected " + join_alternatives(known) + ")");
}

std::string default_label(const std::string& id, const GivenSettings& settings) {
  std::string label = id;
  bool first = true;
  for (const auto& [name, given] : settings) {
    label += (first ? ":" : ",") + name + "=" + given.text;
    first = false;
  }
  return label;
}

std::vector<SolverVariant> parse_solver_spec(const std::string& raw, const Origin& origin, const SolverList& solvers) {
  const std::string text = trimmed(raw);
  if (text.empty()) origin.refuse("an empty solver (expected ID or LABEL=ID:key=value,...)");
  const auto colon = text.find(':');
  const auto equals = text.find('=');
  std::string label, rest = text;
  if (equals != std::string::npos && (colon == std::string::npos || equals < colon)) {
    label = trimmed(text.substr(0, equals));
    rest = text.substr(equals + 1);
    if (label.empty()) origin.refuse("'" + text + "': an empty label before '='");
  }
  const auto settings_at = rest.find(':');
  const std::string id = trimmed(rest.substr(0, settings_at));
  if (id == "*") {
    if (!label.empty() || settings_at != std::string::npos) origin.refuse("'*' (every solver) takes no label or settings");
    std::vector<SolverVariant> every;
    for (const auto& entry : solvers) every.push_back({entry.id, entry.id, {}, {}, std::nullopt, origin, {}});
    return {every};
  }
  parsed_at(origin, [&]() -> const SolverEntry& { return find_entry(solvers, id); });
  SolverVariant variant{label, id, {}, {}, std::nullopt, origin, {}};
  if (settings_at != std::string::npos) {
    std::string last;
    std::string body = rest.substr(settings_at + 1);
    std::string::size_type begin = 0;
    for (;;) {
      const auto comma = body.find(',', begin);
      const std::string item = body.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
      const auto eq = item.find('=');
      if (eq == std::string::npos) {
        if (last.empty()) origin.refuse("'" + item + "' is not key=value (in '" + text + "')");
        variant.settings[last].text += "," + item;  // a list value: "starts=closest,furthest"
      } else {
        last = setting_name(trimmed(item.substr(0, eq)));
        if (last.empty()) origin.refuse("'" + item + "': an empty setting name (in '" + text + "')");
        if (variant.settings.count(last)) origin.refuse("setting '" + last + "' is given twice (in '" + text + "')");
        variant.settings[last] = {trimmed(item.substr(eq + 1)), origin};
      }
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
  }
  if (variant.label.empty()) variant.label = default_label(id, variant.settings);
  return {variant};
}

std::string model_identity(const std::string& file, const std::string& root) {
  const fs::path absolute = fs::absolute(file).lexically_normal();
  const fs::path relative = absolute.lexically_relative(fs::absolute(root.empty() ? "." : root).lexically_normal());
  if (relative.empty() || *relative.begin() == "..") return absolute.string();
  return relative.string();
}

std::vector<ModelSpec> expand_models(const std::string& pattern, const std::string& root, const Origin& origin) {
  if (trimmed(pattern).empty()) origin.refuse("an empty model path");
  const bool absolute = fs::path(pattern).is_absolute();
  const std::string prefix = absolute || root.empty() ? std::string() : root + "/";
  std::vector<std::string> files;  // as found, the prefix included
  if (!has_glob_characters(pattern)) {
    if (std::error_code ignored; !fs::is_regular_file(prefix + pattern, ignored)) {
      // Naming the file not opened: Python raises FileNotFoundError (IsADirectoryError for a folder).
      origin.refuse_unreadable("'" + pattern + "': no such file" +
                                   (absolute ? "" : " (relative to " + (root.empty() ? "." : root) + ")"),
                               prefix + pattern);
    }
    files.push_back(prefix + pattern);
  } else {
    glob_t found{};
    const int status = ::glob((prefix + pattern).c_str(), GLOB_NOSORT, nullptr, &found);
    for (std::size_t i = 0; status == 0 && i < found.gl_pathc; ++i) {
      const std::string match = found.gl_pathv[i];
      if (std::error_code ignored; fs::is_regular_file(match, ignored)) files.push_back(match);
    }
    ::globfree(&found);
    if (files.empty()) origin.refuse("'" + pattern + "' matches no file" + (absolute ? "" : " (relative to " + (root.empty() ? "." : root) + ")"));
  }
  std::vector<ModelSpec> models;
  for (const auto& file : files) {
    ModelSpec model;
    model.name = model_identity(file, root);
    model.path = fs::absolute(file).lexically_normal().string();
    // A file that cannot be read has no hash; plan_runs refuses it with the reader's message.
    if (std::ifstream in(file, std::ios::binary); in) {
      std::ostringstream bytes;
      bytes << in.rdbuf();
      model.hash = hash_text(bytes.str());
    }
    model.origin = origin;
    models.push_back(std::move(model));
  }
  std::sort(models.begin(), models.end(), [](const ModelSpec& a, const ModelSpec& b) { return a.name < b.name; });
  return models;
}

void apply_flags(SweepSpec& spec, const SweepFlags& flags, const std::string& root, const SolverList& solvers) {
  const auto flag = [](const std::string& name) { return Origin{"", 0, "--" + name}; };
  if (!flags.models.empty()) {
    spec.models.clear();
    for (const auto& pattern : flags.models) {
      for (auto& model : expand_models(pattern, root, flag("model"))) spec.models.push_back(std::move(model));
    }
  }
  if (flags.refine) {
    for (auto& model : spec.models) model.refine = *flags.refine;
    spec.origins["refine"] = flag("refine");
  }
  if (!flags.solvers.empty()) {
    spec.solvers.clear();
    for (const auto& text : flags.solvers) {
      for (auto& variant : parse_solver_spec(text, flag("solver"), solvers)) spec.solvers.push_back(std::move(variant));
    }
  }
  for (const auto& item : flags.common_settings) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) flag("set").refuse("'" + item + "' is not key=value");
    const std::string name = setting_name(trimmed(item.substr(0, eq)));
    const GivenSettings::mapped_type given{trimmed(item.substr(eq + 1)), flag("set").child(name)};
    spec.common_settings[name] = given;
    for (auto& variant : spec.solvers) {
      if (variant.settings.count(name)) variant.settings[name] = given;
    }
  }
  if (!flags.points.empty()) {
    spec.points = parsed_at(flag("points"), [&] { return parse_int_list(flags.points, 1, 100000, "m"); });
    for (auto& model : spec.models) model.points.reset();
    spec.origins["points"] = flag("points");
  }
  if (!flags.mu.empty()) {
    spec.mu = parsed_at(flag("mu"), [&] { return parse_number_list(flags.mu); });
    spec.origins["mu"] = flag("mu");
  }
  if (!flags.cone_edges.empty()) {
    spec.cone_edges =
        parsed_at(flag("cone-edges"), [&] { return parse_int_list(flags.cone_edges, 3, 1000, "cone edges"); });
    spec.origins["cone-edges"] = flag("cone-edges");
  }
  if (!flags.seeds.empty()) {
    const auto values = parsed_at(flag("seeds"), [&] { return parse_integer_list(flags.seeds); });
    spec.seeds.clear();
    // One number is a count (seeds 1..N); a list or a range names the seeds.
    const bool count = flags.seeds.find_first_of(",-") == std::string::npos;
    if (count && values.front() < 1) flag("seeds").refuse("a seed count must be >= 1 (or list the seeds: 0,1,2)");
    if (count) {
      for (long long seed = 1; seed <= values.front(); ++seed) spec.seeds.push_back(static_cast<std::uint64_t>(seed));
    } else {
      for (const long long seed : values) spec.seeds.push_back(static_cast<std::uint64_t>(seed));
    }
    spec.origins["seeds"] = flag("seeds");
  }
  // A declared setting's messages name its flag themselves.
  const Origin declared_flag{"", 0, ""};
  GivenSettings case_given;
  for (const auto& [name, text] : flags.case_settings) {
    case_given[name] = {text, declared_flag};
    spec.origins[name] = flag(name);
  }
  apply_case_given(case_given, spec.case_settings, spec.case_axes);
  if (flags.threads) {
    spec.threads = *flags.threads;
    spec.origins["threads"] = flag("threads");
  }
  if (flags.warm_start) {
    spec.warm_start = *flags.warm_start;
    for (auto& variant : spec.solvers) variant.warm_start.reset();
    spec.origins["warm-start"] = flag("warm-start");
  }
  // A limit flag sets that limit for every run.
  for (const auto& [name, text] : flags.limits) {
    spec.limits = limits_from_given({{name, {text, declared_flag}}}, spec.limits);
    for (auto& model : spec.models) model.limits = without_limit(model.limits, name);
    for (auto& variant : spec.solvers) variant.limits = without_limit(variant.limits, name);
    spec.origins["limits." + name] = flag(name);
  }
  if (!spec.limits.given_limits().empty() && !spec.origins.count("limits")) spec.origins["limits"] = flag("limits");
  // No solver named: the reference solver, as for `holdfast search`.
  if (spec.solvers.empty()) spec.solvers = parse_solver_spec("swap", spec.origin_of("solver"), solvers);
}

void validate(const SweepSpec& spec, const SolverList& solvers) {
  validate_numbers(spec);
  validate_models(spec);
  validate_solvers(spec, solvers);
}

std::string hash_text(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  static const char digits[] = "0123456789abcdef";
  std::string hex(16, '0');
  for (int i = 15; i >= 0; --i, hash >>= 4) hex[i] = digits[hash & 15];
  return hex;
}

}  // namespace holdfast::harness
