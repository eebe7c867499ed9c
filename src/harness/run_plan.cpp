#include "harness/run_plan.h"

#include "harness/number_list.h"
#include "harness/run_row.h"

#include <holdfast/errors.h>
#include <holdfast/model_io.h>
#include <holdfast/result_json.h>
#include <holdfast/run_settings.h>
#include <holdfast/text_parsing.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

namespace holdfast::harness {
namespace {

namespace fs = std::filesystem;

bool declares(const SolverEntry& entry, const std::string& name) {
  return std::any_of(entry.settings.begin(), entry.settings.end(),
                     [&](const Setting& setting) { return setting.name == name; });
}

// The variant's settings with the common settings its solver declares (its own win).
ParamMap given_settings(const SweepSpec& spec, const SolverVariant& variant, const SolverEntry& entry) {
  ParamMap params;
  for (const auto& [name, given] : spec.common_settings) {
    if (declares(entry, name)) params[name] = given.text;
  }
  for (const auto& [name, given] : variant.settings) params[name] = given.text;
  return params;
}

// The settings that differ from their defaults, as the solver prints them: what distinguishes
// one run from another (a setting given at its default value, or one added to a solver later
// at its default, changes no run id).
ParamMap canonical_settings(const SolverEntry& entry, const ParamMap& given) {
  const SettingValues values = entry.make(given, RunSettings{})->settings();
  ParamMap canonical;
  for (const auto& value : values) {
    const auto declared = std::find_if(entry.settings.begin(), entry.settings.end(),
                                       [&](const Setting& setting) { return setting.name == value.name; });
    if (declared == entry.settings.end() || declared->default_value != value.data) canonical[value.name] = value.text();
  }
  return canonical;
}

// A path to read a model from that reads well in messages: relative to the current folder when
// that is shorter.
std::string readable_path(const std::string& path) {
  std::error_code error;
  const fs::path relative = fs::proximate(path, error);
  const std::string text = relative.string();
  // Never a path that climbs out of the current folder: it reads worse than the one given.
  if (error || text.empty() || text.rfind("..", 0) == 0 || text.size() >= path.size()) return path;
  return text;
}

// Refuses, through the config's "path", what stopped the file of `spec` from being read (naming
// the file when it cannot be opened: Python raises OSError then).
[[noreturn]] void refuse_model_file(const ModelSpec& spec, const InputError& error) {
  if (!error.unopened_file().empty()) spec.origin_of("path").refuse_unreadable(error.what(), error.unopened_file());
  spec.origin_of("path").refuse(error.what());
}

// `model` refined as `spec` says, refused past 1e7 elements.
std::shared_ptr<const Model> refined(const ModelSpec& spec, const Model& model) {
  const double factor = std::pow(model.dimension() == 2 ? 2.0 : 4.0, spec.refine);
  if (model.element_count() * factor > 1e7) {
    spec.origin_of("refine").refuse("refine " + std::to_string(spec.refine) + " would make " +
                                    format_number(model.element_count() * factor) + " elements of " + spec.name +
                                    " (at most 1e7)");
  }
  return std::make_shared<const Model>(refine(model, spec.refine));
}

void check_candidates(const ModelSpec& spec, const Model& model) {
  std::set<int> seen;
  for (const int id : spec.candidate_ids) {
    if (id >= model.element_count()) {
      spec.origin_of("candidates").refuse("element " + std::to_string(id) + " is beyond the " +
                                          std::to_string(model.element_count()) + " elements of " + spec.name);
    }
    if (!seen.insert(id).second) spec.origin_of("candidates").refuse("element " + std::to_string(id) + " is listed twice");
  }
}

std::size_t candidate_count(const ModelSpec& model_spec, const Model& model) {
  return model_spec.candidate_ids.empty() ? static_cast<std::size_t>(model.element_count())
                                          : model_spec.candidate_ids.size();
}

// An m of the sweep's own list that a model cannot take (more than its candidates) is skipped for
// that model and named in `skipped` (when given), so that a sweep over many models runs what it
// can; an m of the model's own list is refused, as is every m when no model can take any.
void check_points(const SweepSpec& spec, const ModelSpec& model_spec, const Model& model, const std::vector<int>& points,
                  std::vector<std::string>* skipped) {
  const std::size_t candidates = candidate_count(model_spec, model);
  std::string too_many;
  for (const int m : points) {
    if (static_cast<std::size_t>(m) <= candidates) continue;
    if (skipped && !model_spec.points) {
      too_many += (too_many.empty() ? "" : ", ") + std::to_string(m);
      continue;
    }
    const Origin where = model_spec.points ? model_spec.origin_of("points") : spec.origin_of("points");
    where.refuse("m = " + std::to_string(m) + " exceeds the " + std::to_string(candidates) +
                 (model_spec.candidate_ids.empty() ? " elements" : " candidates") + " of " + model_spec.name);
  }
  if (!too_many.empty()) {
    skipped->push_back(model_spec.name + ": m = " + too_many + " (" + std::to_string(candidates) +
                       (model_spec.candidate_ids.empty() ? " elements)" : " candidates)"));
  }
}

struct ChainKey {
  std::size_t model, variant;
  int cone_edges;
  std::uint64_t seed;
  std::size_t kase;  // the point of the case axes' grid: a chain keeps one force norm
  bool operator<(const ChainKey& other) const {
    return std::tie(model, variant, cone_edges, seed, kase) <
           std::tie(other.model, other.variant, other.cone_edges, other.seed, other.kase);
  }
};

// Links each warm-started run to the runs of its chain it may start from.
void link_warm_starts(Plan& plan, const std::map<std::size_t, ChainKey>& chain_of) {
  std::map<ChainKey, std::map<std::pair<int, double>, std::size_t>> chains;
  for (const auto& [index, key] : chain_of) {
    const RunSpec& run = plan.runs[index];
    chains[key][{run.case_settings.points, run.case_settings.mu}] = index;
  }
  for (const auto& [index, key] : chain_of) {
    RunSpec& run = plan.runs[index];
    const auto& chain = chains.at(key);
    for (const auto& [case_values, other] : chain) {
      const auto& [m, mu] = case_values;
      const CaseSettings& kase = run.case_settings;
      if (mu == kase.mu && m < kase.points) run.warm_from_fewer = other;  // the largest smaller m (ascending map)
      if (m == kase.points && mu < kase.mu) run.warm_from_lower_mu = other;
    }
  }
}

// The case of one run: the sweep's case settings (a point of the case axes' grid) with this
// model's candidates and these axes.
CaseSettings case_of(const CaseSettings& base, const ModelSpec& model_spec, int m, double mu, int cone_edges) {
  CaseSettings settings = base;
  if (!model_spec.candidate_ids.empty()) settings.candidates = model_spec.candidate_ids;
  settings.points = m;
  settings.mu = mu;
  settings.cone_edges = cone_edges;
  return settings;
}

}  // namespace

Plan plan_runs(const SweepSpec& spec, const SolverList& solvers, UnreadableModels unreadable) {
  Plan plan;
  const std::vector<CaseSettings> grid = case_grid(spec.case_settings, spec.case_axes);
  std::vector<std::pair<double, std::size_t>> mu_and_case;  // each mu, then each point of the grid
  for (const double mu : spec.mu) {
    for (std::size_t c_index = 0; c_index < grid.size(); ++c_index) mu_and_case.emplace_back(mu, c_index);
  }
  std::set<std::pair<std::string, int>> unread;
  std::exception_ptr first_unread;  // refused after all when no model can be read
  for (const auto& model_spec : spec.models) {
    const std::pair<std::string, int> key{model_spec.name, model_spec.refine};
    if (unread.count(key)) continue;
    auto& model = plan.models[key];
    if (!model) {
      std::optional<Model> read;
      try {
        read = load_model(readable_path(model_spec.path));
      } catch (const InputError& error) {
        try {
          refuse_model_file(model_spec, error);
        } catch (const InputError&) {
          if (unreadable == UnreadableModels::refuse) throw;
          if (!first_unread) first_unread = std::current_exception();
        }
        plan.models.erase(key);
        unread.insert(key);
        plan.unreadable.push_back({model_spec.name, error.what()});
        continue;
      }
      model = refined(model_spec, *read);
    }
    check_candidates(model_spec, *model);
    check_points(spec, model_spec, *model, model_spec.points ? *model_spec.points : spec.points, &plan.skipped);
    // The case settings that depend on the model (a torque origin's coordinates).
    for (const auto& kase : grid) parsed_at(model_spec.origin, [&] { return kase.contact(*model); });
  }
  std::map<std::size_t, ChainKey> chain_of;  // run index -> its warm-start chain
  std::map<ChainKey, std::size_t> chain_unit;
  for (std::size_t m_index = 0; m_index < spec.models.size(); ++m_index) {
    const ModelSpec& model_spec = spec.models[m_index];
    if (unread.count({model_spec.name, model_spec.refine})) continue;  // in plan.unreadable
    const Model& model = *plan.models.at({model_spec.name, model_spec.refine});
    const auto& points = model_spec.points ? *model_spec.points : spec.points;
    for (std::size_t e_index = 0; e_index < spec.cone_edges.size(); ++e_index) {
      for (const int m : points) {
        if (static_cast<std::size_t>(m) > candidate_count(model_spec, model)) continue;  // in plan.skipped
        for (const auto& [mu, c_index] : mu_and_case) {
          // 2D cones have two edges, and mu = 0 one: other counts would repeat the same runs.
          if (e_index > 0 && (model.dimension() == 2 || mu == 0.0)) continue;
          for (std::size_t v_index = 0; v_index < spec.solvers.size(); ++v_index) {
            const SolverVariant& variant = spec.solvers[v_index];
            if (!model_spec.runs(variant.label)) continue;
            const SolverEntry& entry = find_entry(solvers, variant.id);
            const std::size_t seed_count = entry.deterministic ? 1 : spec.seeds.size();
            for (std::size_t s_index = 0; s_index < seed_count; ++s_index) {
              RunSpec run;
              run.index = plan.runs.size();
              run.model = model_spec.name;
              run.model_path = model_spec.path;
              run.refine = model_spec.refine;
              run.candidates = model_spec.candidates;
              run.case_settings = case_of(grid[c_index], model_spec, m, mu, spec.cone_edges[e_index]);
              run.label = variant.label;
              run.solver = variant.id;
              run.settings = given_settings(spec, variant, entry);
              run.limits = overlay(overlay(spec.limits, model_spec.limits), variant.limits);
              run.seed = spec.seeds[s_index];
              run.threads = spec.threads;
              run.warm_start = variant.warm_start.value_or(spec.warm_start) && declares(entry, "init");
              run.run_id = hash_text(run_key(run, entry));
              if (run.warm_start) {
                const ChainKey key{m_index, v_index, run.case_settings.cone_edges, run.seed, c_index};
                chain_of[run.index] = key;
                const auto [unit, first] = chain_unit.emplace(key, plan.units);
                if (first) ++plan.units;
                run.unit = unit->second;
              } else {
                run.unit = plan.units++;
              }
              plan.runs.push_back(std::move(run));
            }
          }
        }
      }
    }
  }
  if (plan.runs.empty()) {  // no model read, or every m skipped: refused, naming the first
    if (first_unread) std::rethrow_exception(first_unread);
    for (const auto& model_spec : spec.models) {
      check_points(spec, model_spec, *plan.models.at({model_spec.name, model_spec.refine}),
                   model_spec.points ? *model_spec.points : spec.points, nullptr);
    }
  }
  link_warm_starts(plan, chain_of);
  return plan;
}

std::string run_key(const RunSpec& run, const SolverEntry& entry) {
  nlohmann::json settings = nlohmann::json::object();
  for (const auto& [name, value] : canonical_settings(entry, run.settings)) settings[name] = value;
  const CaseSettings& kase = run.case_settings;
  nlohmann::json key = nlohmann::json::array(
      {run.model, run.refine, run.candidates, kase.points, kase.mu, kase.cone_edges, to_string(kase.cone_norm),
       to_string(kase.measure), to_string(kase.rank_nonclosure), to_string(kase.kernel), run.label, run.solver,
       settings, limits_text(run.limits), run.seed, run.warm_start});
  // The case settings without a column of their own, when set: at their defaults they change no
  // run id (a setting declared later included).
  nlohmann::json others = nlohmann::json::object();
  for (const auto& [name, value] : case_settings_without_column(kase)) others[name] = value;
  if (!others.empty()) key.push_back(others);
  return json_text(key);
}

std::vector<std::size_t> shard_runs(const Plan& plan, int shard, int shards) {
  std::vector<std::size_t> runs;
  for (const auto& run : plan.runs) {
    if (static_cast<int>(run.unit % static_cast<std::size_t>(shards)) == shard - 1) runs.push_back(run.index);
  }
  return runs;
}

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  int shard = 0, shards = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    shard = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("");
    shards = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: '" + text + "' is not I/N (the I-th of N parts, I from 1 to N)");
  }
  if (shards < 1 || shard < 1 || shard > shards) {
    throw std::invalid_argument("--shard: '" + text + "': I must be from 1 to N (shards count from 1)");
  }
  return {shard, shards};
}

RunSpec run_from_row(const RunRow& row, const std::string& root) {
  RunSpec run;
  run.index = row.run_index >= 0 ? static_cast<std::size_t>(row.run_index) : 0;
  run.model = row.model;
  run.model_path = fs::path(row.model).is_absolute() ? row.model : (fs::path(root) / row.model).lexically_normal().string();
  run.refine = row.refine;
  run.candidates = row.candidates;
  run.case_settings = row.case_settings();
  run.label = row.label;
  run.solver = row.solver;
  for (const auto& [name, value] : row.settings) run.settings[name] = value;
  run.limits = row.limits;
  run.seed = row.seed;
  run.threads = row.threads;
  run.run_id = row.run_id;
  return run;
}

}  // namespace holdfast::harness
