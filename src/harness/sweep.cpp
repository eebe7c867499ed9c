#include "harness/sweep.h"

#include "harness/build_info.h"
#include "harness/run_log.h"

#include <holdfast/errors.h>
#include <holdfast/parallel.h>
#include <holdfast/result_json.h>
#include <holdfast/solver.h>
#include <holdfast/text_parsing.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>

namespace holdfast::harness {
namespace {

namespace fs = std::filesystem;

// "4:05" or "1:02:03".
std::string clock_text(double seconds) {
  const long long total = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  const long long hours = total / 3600, minutes = total / 60 % 60, rest = total % 60;
  char text[48];
  if (hours > 0) {
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", hours, minutes, rest);
  } else {
    std::snprintf(text, sizeof text, "%lld:%02lld", minutes, rest);
  }
  return text;
}

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

bool cancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(); }

nlohmann::json session_json(const SweepOptions& options, const std::string& started) {
  const MachineInfo machine = machine_info();
  return {{"started", started}, {"finished", nullptr}, {"status", "running"}, {"host", machine.host},
          {"jobs", thread_count(options.jobs)}, {"ran", 0}, {"invocation", options.invocation}};
}

// The header of a new run log: program, machine, the sweep, its seeds and limits.
nlohmann::json new_experiment(const SweepSpec& spec, const Plan& plan, const SweepOptions& options, std::size_t shard_runs,
                              const std::string& started) {
  nlohmann::json experiment = build_and_machine_json();
  experiment["date"] = started;
  experiment["name"] = spec.name;
  experiment["config_file"] = spec.config_file;
  experiment["config_text"] = options.config_text;
  experiment["fingerprint"] = fingerprint(spec);
  experiment["shard"] = {{"index", options.shard}, {"count", options.shards}};
  experiment["plan_runs"] = plan.runs.size();
  if (!plan.skipped.empty()) experiment["skipped"] = plan.skipped;  // cases a model is too small for
  for (const auto& unread : plan.unreadable) experiment["unreadable_models"].push_back(unread.error);
  experiment["shard_runs"] = shard_runs;
  experiment["seeds"] = spec.seeds;
  experiment["limits"] = limits_json(spec.limits);
  experiment["sweep"] = sweep_json(spec);
  experiment["status"] = "running";
  experiment["sessions"] = nlohmann::json::array();
  return experiment;
}

void check_same_sweep(const nlohmann::json& experiment, const std::string& dir, const SweepSpec& spec,
                      const SweepOptions& options) {
  const std::string file = (fs::path(dir) / "experiment.json").string();
  if (experiment.is_null() || !experiment.contains("fingerprint")) {
    throw InputError(file, 0, "missing or not a sweep's header: the folder cannot be resumed");
  }
  if (experiment["fingerprint"] != fingerprint(spec)) {
    throw InputError(file, 0, "holds another sweep (its models, solvers, settings or limits differ from these): "
                              "resume with the same config and flags, or give another --output");
  }
  const auto& shard = experiment["shard"];
  if (shard["index"] != options.shard || shard["count"] != options.shards) {
    throw InputError(file, 0, "holds shard " + shard["index"].dump() + "/" + shard["count"].dump() + ", not " +
                                  std::to_string(options.shard) + "/" + std::to_string(options.shards));
  }
}

std::vector<RunRow> rows_in_order(const std::map<std::size_t, RunRow>& finished) {
  std::vector<RunRow> rows;
  for (const auto& [index, row] : finished) rows.push_back(row);
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) { return a.run_index < b.run_index; });
  return rows;
}

std::size_t count_failed(const std::vector<RunRow>& rows) {
  return static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const RunRow& row) { return row.failed(); }));
}

void make_folder(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir, error)) throw InputError(dir, 0, "cannot create the output folder: " + error.message());
}

}  // namespace

std::string describe_run(const RunRow& row) {
  std::string text = row.model;
  if (row.refine > 0) text += " refine " + std::to_string(row.refine);
  text += " m " + std::to_string(row.points) + " mu " + format_number(row.mu);
  if (row.dimension == 3) text += " cone edges " + std::to_string(row.cone_edges);
  text += " " + row.label + " seed " + std::to_string(row.seed);
  return text;
}

std::string progress_text(const SweepProgress& progress) {
  const std::size_t left = progress.total - std::min(progress.done, progress.total);
  std::string text = std::to_string(progress.done) + "/" + std::to_string(progress.total) + " runs, " +
                     std::to_string(left) + " left, " + clock_text(progress.elapsed) + " elapsed";
  if (progress.ran > 0 && left > 0) {
    text += ", about " + clock_text(progress.elapsed / static_cast<double>(progress.ran) * static_cast<double>(left)) + " left";
  }
  if (progress.failed > 0) text += ", " + std::to_string(progress.failed) + " failed";
  if (progress.last) {
    const RunRow& row = *progress.last;
    text += "; last: " + describe_run(row) + " " +
            (row.failed() ? "error" : "Q1 " + short_number(row.quality.q1) + " (" + short_number(row.seconds) + " s)");
  }
  return text;
}

void execute_runs(const std::vector<RunSpec>& runs, const std::vector<std::size_t>& todo,
                  const std::function<std::shared_ptr<const Model>(const RunSpec&)>& model_of,
                  const SolverList& solvers, int jobs, const std::atomic<bool>* cancel,
                  std::map<std::size_t, RunRow>& finished, const std::function<void(const RunOutput&)>& on_finished) {
  const std::set<std::size_t> pending(todo.begin(), todo.end());
  std::map<std::size_t, int> waiting;
  std::map<std::size_t, std::vector<std::size_t>> dependents;
  std::set<std::size_t> ready;
  for (const std::size_t position : todo) {
    int count = 0;
    for (const auto& source : {runs[position].warm_from_fewer, runs[position].warm_from_lower_mu}) {
      if (source && pending.count(*source)) {
        ++count;
        dependents[*source].push_back(position);
      }
    }
    waiting[position] = count;
    if (count == 0) ready.insert(position);
  }

  std::mutex mutex;
  std::condition_variable changed;
  std::size_t running = 0;
  std::exception_ptr failure;  // from on_finished (a log that cannot be written): ends the sweep
  const auto stop = [&] { return cancelled(cancel) || failure; };
  const auto worker = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      // A timed wait: an interrupt sets `cancel` from a signal handler, which cannot notify.
      changed.wait_for(lock, std::chrono::milliseconds(100), [&] { return stop() || !ready.empty() || running == 0; });
      if (stop() || (ready.empty() && running == 0)) break;
      if (ready.empty()) continue;
      const std::size_t position = *ready.begin();
      ready.erase(ready.begin());
      ++running;
      const RunSpec& run = runs[position];
      std::optional<RunRow> fewer, lower_mu;  // copies: `finished` grows while this runs
      if (run.warm_from_fewer && finished.count(*run.warm_from_fewer)) fewer = finished.at(*run.warm_from_fewer);
      if (run.warm_from_lower_mu && finished.count(*run.warm_from_lower_mu)) lower_mu = finished.at(*run.warm_from_lower_mu);
      lock.unlock();
      RunOutput output;
      try {
        output = execute_run(run, model_of(run), find_entry(solvers, run.solver), fewer ? &*fewer : nullptr,
                             lower_mu ? &*lower_mu : nullptr, cancel);
      } catch (...) {
        lock.lock();
        --running;
        if (!failure) failure = std::current_exception();
        changed.notify_all();
        break;
      }
      lock.lock();
      --running;
      if (!output.interrupted) {
        finished[position] = output.row;
        try {
          on_finished(output);
        } catch (...) {
          if (!failure) failure = std::current_exception();
        }
        for (const std::size_t next : dependents[position]) {
          if (--waiting[next] == 0) ready.insert(next);
        }
      }
      changed.notify_all();
    }
  };
  const int threads = std::max(1, std::min<int>(thread_count(jobs), static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

// A model an earlier session read that cannot be read now (--skip-unreadable): the rewrite of
// the run log would drop its recorded rows, so the resume is refused instead.
void refuse_lost_models(const RunLog& previous, const Plan& plan, const std::string& dir) {
  for (const auto& unread : plan.unreadable) {
    const auto rows = std::count_if(previous.rows.begin(), previous.rows.end(),
                                    [&](const RunRow& row) { return row.model == unread.model; });
    if (rows == 0) continue;
    throw InputError(dir, 0, "holds " + std::to_string(rows) + " runs of " + unread.model +
                                 ", which cannot be read now (" + unread.error +
                                 "); resuming would drop them: make the file readable again");
  }
}

SweepOutcome run_sweep(const SweepSpec& spec, const Plan& plan, const SweepOptions& options, const SolverList& solvers) {
  const std::string& dir = options.output;
  RunLog previous;
  if (holds_run_log(dir)) {
    if (!options.resume) {
      throw InputError(dir, 0, "already holds a sweep's run log: --resume continues it, or give another --output");
    }
    previous = read_run_log(dir);
    check_same_sweep(previous.experiment, dir, spec, options);
    refuse_lost_models(previous, plan, dir);
  }
  make_folder(dir);

  SweepOutcome outcome;
  const std::vector<std::size_t> shard = shard_runs(plan, options.shard, options.shards);
  outcome.planned = shard.size();
  std::map<std::string, std::size_t> position_of;
  for (const std::size_t position : shard) position_of[plan.runs[position].run_id] = position;

  // The rows already recorded (once each), and their traces; the files are rewritten from them,
  // which drops torn lines and rows of runs the plan no longer has.
  std::map<std::size_t, RunRow> finished;
  std::map<std::string, std::vector<TracePoint>> traces;
  for (auto& row : previous.rows) {
    const auto it = position_of.find(row.run_id);
    if (it == position_of.end() || finished.count(it->second)) continue;
    if (previous.traces.count(row.run_id)) traces[row.run_id] = previous.traces.at(row.run_id);
    finished[it->second] = std::move(row);
  }
  outcome.resumed = finished.size();
  outcome.torn = previous.torn_lines;
  write_run_log(dir, rows_in_order(finished), traces);

  const std::string started = utc_now();
  nlohmann::json experiment =
      previous.experiment.is_null() ? new_experiment(spec, plan, options, shard.size(), started) : previous.experiment;
  experiment["status"] = "running";
  experiment["sessions"].push_back(session_json(options, started));
  write_experiment(dir, experiment);

  std::vector<std::size_t> todo;
  for (const std::size_t position : shard) {
    if (!finished.count(position)) todo.push_back(position);
  }
  RunLogAppender appender(dir);
  const Stopwatch clock;
  SweepProgress progress;
  progress.total = shard.size();
  progress.done = finished.size();
  for (const auto& [position, row] : finished) progress.failed += row.failed() ? 1 : 0;
  execute_runs(
      plan.runs, todo, [&](const RunSpec& run) { return plan.model_of(run); }, solvers, options.jobs, options.cancel,
      finished, [&](const RunOutput& output) {
        appender.append(output.row, output.trace);
        traces[output.row.run_id] = output.trace;
        ++progress.done;
        ++progress.ran;
        progress.failed += output.row.failed() ? 1 : 0;
        progress.elapsed = clock.seconds();
        progress.last = &output.row;
        if (options.on_progress) options.on_progress(progress);
      });

  outcome.ran = progress.ran;
  outcome.rows = rows_in_order(finished);
  recompute_derived(outcome.rows);
  write_run_log(dir, outcome.rows, traces);
  outcome.failed = count_failed(outcome.rows);
  outcome.interrupted = outcome.rows.size() < shard.size();
  auto& session = experiment["sessions"].back();
  session["finished"] = utc_now();
  session["ran"] = outcome.ran;
  session["status"] = outcome.interrupted ? "interrupted" : "finished";
  experiment["status"] = session["status"];
  experiment["rows"] = outcome.rows.size();
  experiment["failed"] = outcome.failed;
  write_experiment(dir, experiment);
  return outcome;
}

MergeOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& output, bool allow_missing) {
  if (dirs.empty()) throw std::invalid_argument("sweep merge: no folder to merge");
  if (holds_run_log(output)) throw InputError(output, 0, "already holds a run log: merge into a new folder");
  MergeOutcome outcome;
  std::vector<RunRow> rows;
  std::map<std::string, std::vector<TracePoint>> traces;
  std::set<std::string> seen;
  nlohmann::json merged, parts = nlohmann::json::array();
  for (const auto& dir : dirs) {
    const std::string header = (fs::path(dir) / "experiment.json").string();
    if (std::error_code ignored; !fs::exists(header, ignored)) throw InputError(header, 0, "missing: " + dir + " is not the run log of a sweep");
    RunLog log = read_run_log(dir);
    if (!log.experiment.contains("fingerprint")) throw InputError(header, 0, "not a sweep's header (no fingerprint)");
    if (merged.is_null()) {
      merged = log.experiment;
    } else if (log.experiment["fingerprint"] != merged["fingerprint"]) {
      throw InputError(header, 0, "is the header of another sweep than " + dirs.front() +
                                      " (their models, solvers, settings or limits differ): only parts of one sweep merge");
    }
    outcome.torn += log.torn_lines;
    parts.push_back({{"folder", dir}, {"shard", log.experiment["shard"]}, {"sessions", log.experiment["sessions"]},
                     {"rows", log.rows.size()}});
    for (auto& row : log.rows) {
      if (!seen.insert(row.run_id).second) {
        ++outcome.duplicates;
        continue;
      }
      if (log.traces.count(row.run_id)) traces[row.run_id] = log.traces.at(row.run_id);
      rows.push_back(std::move(row));
    }
  }
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) { return a.run_index < b.run_index; });
  outcome.rows = rows.size();
  const std::size_t planned = merged.value("plan_runs", rows.size());
  outcome.planned = planned;
  outcome.missing = planned > rows.size() ? planned - rows.size() : 0;
  if (outcome.missing > 0 && !allow_missing) return outcome;
  recompute_derived(rows);
  make_folder(output);
  write_run_log(output, rows, traces);
  outcome.written = true;
  merged["shard"] = nullptr;
  merged["shard_runs"] = planned;
  merged["merged_from"] = parts;
  merged["merged"] = utc_now();
  merged["rows"] = rows.size();
  merged["failed"] = count_failed(rows);
  merged["status"] = outcome.missing > 0 ? "incomplete" : "finished";
  merged.erase("sessions");
  write_experiment(output, merged);
  return outcome;
}

}  // namespace holdfast::harness
