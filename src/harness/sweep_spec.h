// What a sweep runs, read from a config file (config_file.h) and/or the command line: models,
// solver variants, m, mu, cone edges, seeds, limits. Each value keeps where it came from, so
// that a refusal names the file, the line and the field ("sweep.toml:12: model[2].points: ...")
// or the flag ("--points: ...").
#pragma once

#include "harness/limits.h"
#include "harness/origin.h"
#include "harness/sweep_case.h"

#include <holdfast/case_settings.h>
#include <holdfast/settings.h>
#include <holdfast/termination.h>
#include <registry.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace holdfast::harness {

struct ModelSpec {
  // Its identity, the `model` column and part of run ids: the path relative to the sweep's root
  // (model_identity), however the file was given.
  std::string name;
  std::string path;   // where the file is, absolute
  std::string hash;   // of the file's bytes (hash_text): the same model reached from another root
  int refine = 0;
  std::optional<std::vector<int>> points;  // this model's m values, instead of the sweep's
  std::string candidates;                  // element ids that may be chosen ("0-1247:20"); empty = all
  std::vector<int> candidate_ids;          // parsed from `candidates`
  Termination limits;                      // over the sweep's limits
  std::vector<std::string> solvers;        // labels of the variants run on it; empty = every one
  Origin origin;                           // of the entry: "model[2]"
  std::map<std::string, Origin> origins;   // of its fields: "points", "limits.max-visited"

  Origin origin_of(const std::string& field) const;
  bool runs(const std::string& label) const;
};

struct SolverVariant {
  std::string label;  // unique in the sweep: the `label` column
  std::string id;     // registry id
  GivenSettings settings;  // as given; the sweep's common settings that it declares are added in plan_runs
  Termination limits;      // over the sweep's and the model's
  std::optional<bool> warm_start;  // over the sweep's
  Origin origin;                   // of the entry: "solver[1]" or "--solver"
  std::map<std::string, Origin> origins;  // of its fields

  Origin origin_of(const std::string& field) const;
};

struct SweepSpec {
  std::string name;
  std::string config_file;  // empty for a sweep given by flags alone
  std::vector<ModelSpec> models;
  std::vector<SolverVariant> solvers;
  GivenSettings common_settings;  // applied to each solver that declares them
  // The case's axes.
  std::vector<int> points;
  std::vector<double> mu = {CaseSettings{}.mu};
  std::vector<int> cone_edges = {CaseSettings{}.cone_edges};
  // The other case settings (sweep_case.h): one value for every run, but those of case_axes.
  CaseSettings case_settings;
  CaseAxes case_axes;  // an axis setting given several values (the force norm): each is run
  std::vector<std::uint64_t> seeds = {1};
  int threads = 1;  // per run; results never depend on it
  bool warm_start = false;
  Termination limits;
  // Where the sweep-level fields came from ("points", "mu", "limits.max-visited", ...).
  std::map<std::string, Origin> origins;

  Origin origin_of(const std::string& field) const;
};

// The command line's part of a sweep. Every flag given replaces the config's value, at every
// level (--points replaces the sweep's and each model's m values; a limit flag sets that limit
// for every run).
struct SweepFlags {
  std::vector<std::string> models;   // --model, files or globs
  std::optional<int> refine;         // --refine
  std::vector<std::string> solvers;  // --solver [LABEL=]ID[:key=value,...]
  std::vector<std::string> common_settings;  // --set key=value
  std::string points, mu, cone_edges, seeds;  // lists and ranges as typed
  ParamMap case_settings;  // the other case settings (sweep_case_settings()) by name, as typed
  std::optional<int> threads;
  std::optional<bool> warm_start;
  ParamMap limits;         // by name (Termination::declaration()), as typed
};

// The solvers a sweep may name: the registry, or another list (tests add their own).
using SolverList = std::vector<SolverEntry>;
// Throws std::invalid_argument naming the known ids.
const SolverEntry& find_entry(const SolverList& solvers, const std::string& id);

// "[LABEL=]ID[:key=value,key=value...]". A value may hold commas ("starts=closest,furthest"):
// an item without '=' continues the value before it. ID "*" stands for every solver of
// `solvers`, each with its default settings.
std::vector<SolverVariant> parse_solver_spec(const std::string& text, const Origin& origin, const SolverList& solvers);
// The label a variant gets when none is given: its id, or "id:key=value,..." with its settings.
std::string default_label(const std::string& id, const GivenSettings& settings);

// A model's identity: the path of `file` relative to `root`, normalised ("a/./b/../x.off" is
// "a/x.off"), whether the file was given relative or absolute; a file outside the root keeps its
// absolute path.
std::string model_identity(const std::string& file, const std::string& root);

// Files matching `pattern` (a file name or a glob), relative to `root` unless absolute, named by
// model_identity, sorted, each with the hash of its bytes. Refuses a pattern that matches no file.
std::vector<ModelSpec> expand_models(const std::string& pattern, const std::string& root, const Origin& origin);

// The sweep with `flags` applied (see SweepFlags); `root` is where --model paths are relative to.
void apply_flags(SweepSpec& spec, const SweepFlags& flags, const std::string& root, const SolverList& solvers);

// Refuses (with the origin of the value) what cannot run: no model or no m, a solver or setting
// that does not exist, a limit a solver does not honour, m beyond a model's candidates, ... The
// models themselves are read by plan_runs.
void validate(const SweepSpec& spec, const SolverList& solvers);

// The sweep as JSON, for experiment.json; sweep_from_json reads it back (for --resume without a
// config). The fingerprint hashes what decides the runs (not file locations), so that shards on
// different machines and a resumed sweep can be told to be the same sweep.
nlohmann::json sweep_json(const SweepSpec& spec);
SweepSpec sweep_from_json(const nlohmann::json& json);
std::string fingerprint(const SweepSpec& spec);

// FNV-1a, 64 bits, as 16 hexadecimal digits: run ids and fingerprints.
std::string hash_text(const std::string& text);

}  // namespace holdfast::harness
