// The runs of a sweep, in a fixed order, each with a stable id derived from its case, so that a
// resumed sweep, a shard and a merge all name a run the same way. Every model is read (and every
// m checked against it) before the first run starts.
#pragma once

#include "harness/run_row.h"
#include "harness/sweep_spec.h"

#include <holdfast/case_settings.h>
#include <holdfast/model.h>
#include <holdfast/settings.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace holdfast::harness {

struct RunSpec {
  std::size_t index = 0;  // in the plan of the whole sweep, every shard included
  std::string run_id;
  // The case.
  std::string model;       // name, as written
  std::string model_path;  // on disk
  int refine = 0;
  std::string candidates;  // as given; empty = every element
  CaseSettings case_settings;  // m, mu, the cone edges and the candidates' ids included
  // The run.
  std::string label, solver;
  ParamMap settings;  // as given, the sweep's common settings that the solver declares included
  Termination limits;
  std::uint64_t seed = 1;
  int threads = 1;
  bool warm_start = false;  // its initial set comes from the runs below
  std::optional<std::size_t> warm_from_fewer;     // same chain, the next smaller m, same mu
  std::optional<std::size_t> warm_from_lower_mu;  // same chain, same m, the next lower mu
  std::size_t unit = 0;  // what shards split: one run, or a whole warm-start chain
};

// What a sweep does with a model file it cannot read: refuse the sweep, or run without it.
enum class UnreadableModels { refuse, skip };

struct Plan {
  std::vector<RunSpec> runs;
  // The models read, by (name, refine).
  std::map<std::pair<std::string, int>, std::shared_ptr<const Model>> models;
  std::size_t units = 0;
  // The m of the sweep's list that a model has too few candidates for, which it does not run:
  // "square.xy: m = 5, 6 (4 elements)".
  std::vector<std::string> skipped;
  // Under UnreadableModels::skip, the models whose file cannot be read (missing, or not a model:
  // "parts/005/part.off:1: expected an 'OFF' header"), which the sweep runs without, so that one
  // corrupt scan does not stop a dataset.
  struct Unreadable {
    std::string model;  // as runs name it
    std::string error;  // the file's own message: "parts/005/part.off:1: expected an 'OFF' header"
  };
  std::vector<Unreadable> unreadable;

  std::shared_ptr<const Model> model_of(const RunSpec& run) const { return models.at({run.model, run.refine}); }
};

// Every run of `spec` (which validate() accepted): models in order, then cone edges, m, mu,
// solver variant and seed. A solver marked deterministic runs with the first seed only; a 2D
// model, or mu = 0, with the first cone-edge count only (the others would repeat it). Throws
// InputError naming the model for a file that cannot be read, an m larger than its candidates (an
// m of the sweep's list is skipped for that model and named in `skipped`, unless no model can
// take any) or a candidate beyond its elements. Under UnreadableModels::skip (sweep
// --skip-unreadable) a model file that cannot be read is left out and named in `unreadable`,
// unless no model can be read, which is refused naming the first.
Plan plan_runs(const SweepSpec& spec, const SolverList& solvers,
               UnreadableModels unreadable = UnreadableModels::refuse);

// The canonical text of a run's case and settings (those that differ from the defaults of
// `entry`, its solver), which its id hashes.
std::string run_key(const RunSpec& run, const SolverEntry& entry);

// The indices of the runs of shard `shard` of `shards` (from 1): every shards-th unit, so that
// each shard gets a like mix of cheap and costly runs and a warm-start chain stays whole.
std::vector<std::size_t> shard_runs(const Plan& plan, int shard, int shards);

// "2/3" -> {2, 3}; throws std::invalid_argument unless 1 <= i <= N.
std::pair<int, int> parse_shard(const std::string& text);

// A run built from one row of a run log (a regression table), to be run again.
RunSpec run_from_row(const RunRow& row, const std::string& root);

}  // namespace holdfast::harness
