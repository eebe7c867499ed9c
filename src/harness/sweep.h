// Running a sweep into its run-log folder (run_log.h), in parallel, resumable, in shards; and
// merging the shards' folders into the log of the whole sweep.
//
// Every result is independent of the number of jobs: each run is a separate solve with its own
// seed and (by default) one thread, and a warm-started run waits for the runs it starts from,
// which belong to the same shard. Rows are recorded as their runs finish and, at the end,
// rewritten in the plan's order with the derived columns, so the same sweep gives the same
// rows, apart from timings, whatever the jobs, the shards or the interruptions.
#pragma once

#include "harness/run_plan.h"
#include "harness/run_row.h"
#include "harness/runner.h"
#include "harness/sweep_spec.h"

#include <registry.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace holdfast::harness {

struct SweepProgress {
  std::size_t done = 0;   // runs of this shard recorded, those of earlier sessions included
  std::size_t total = 0;  // runs of this shard
  std::size_t ran = 0;    // runs finished in this session (the time estimate rests on them)
  std::size_t failed = 0;
  double elapsed = 0.0;   // seconds since this session began
  const RunRow* last = nullptr;  // the run that just finished
};
// "12/270 runs, 258 left, 0:42 elapsed, about 15:10 left; last: pawn-1248.off m 7 mu 0.1 swap seed 1 Q1 0.0909 (3.2 s)"
std::string progress_text(const SweepProgress& progress);
// "pawn-1248.off m 7 mu 0.1 cone edges 8 swap seed 1": a run named for people.
std::string describe_run(const RunRow& row);

// Runs the runs of `runs` listed in `todo` (positions in `runs`) on `jobs` threads (0 = one per
// core), in order, each once the runs it warm-starts from (positions too) are in `finished`.
// `finished` holds the rows done before (by position) and receives each new one; `on_finished`
// is called with each, one at a time. Once `cancel` is set no run starts, the running ones stop
// and are not recorded.
void execute_runs(const std::vector<RunSpec>& runs, const std::vector<std::size_t>& todo,
                  const std::function<std::shared_ptr<const Model>(const RunSpec&)>& model_of,
                  const SolverList& solvers, int jobs, const std::atomic<bool>* cancel,
                  std::map<std::size_t, RunRow>& finished, const std::function<void(const RunOutput&)>& on_finished);

struct SweepOptions {
  std::string output;      // the run-log folder
  int jobs = 0;            // 0 = one per core
  int shard = 1, shards = 1;
  bool resume = false;
  const std::atomic<bool>* cancel = nullptr;  // set on an interrupt
  std::function<void(const SweepProgress&)> on_progress;
  nlohmann::json invocation;  // how the sweep was started (command line, folder), for the header
  std::string config_text;    // the config file as written, for the header
};

struct SweepOutcome {
  std::size_t planned = 0;  // runs of this shard
  std::size_t resumed = 0;  // found recorded in the folder
  std::size_t ran = 0;      // finished in this session
  std::size_t failed = 0;   // rows with status error
  std::size_t torn = 0;     // torn last lines dropped
  bool interrupted = false;
  std::vector<RunRow> rows;  // every row of the folder at the end, in run order
};

// Runs the shard's runs that the folder does not hold yet. Refuses (InputError) a folder that
// holds a run log unless resuming, and a resume whose sweep or shard differs from the folder's.
SweepOutcome run_sweep(const SweepSpec& spec, const Plan& plan, const SweepOptions& options,
                       const SolverList& solvers = solver_registry());

struct MergeOutcome {
  std::size_t rows = 0;
  std::size_t duplicates = 0;  // rows found in more than one folder (the first kept)
  std::size_t missing = 0;     // runs of the sweep found in no folder
  std::size_t planned = 0;     // runs of the whole sweep
  std::size_t torn = 0;
  bool written = false;        // false: runs were missing and `allow_missing` was not given
};
// Merges the run logs of `dirs` (shards of one sweep, or parts of it) into `output`: the rows of
// every folder once each, in run order, with the derived columns recomputed over all of them.
// Refuses folders of different sweeps and an output that holds a run log. When runs of the sweep
// are in none of the folders, writes nothing unless `allow_missing` (a merge that forgot a shard
// would otherwise pass for the whole sweep).
MergeOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& output, bool allow_missing = true);

}  // namespace holdfast::harness
