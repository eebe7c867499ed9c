#include "sweep_command.h"

#include "interrupt.h"
#include "output.h"
#include "progress.h"
#include "setting_flags.h"

#include <harness/config_file.h>
#include <harness/recommend.h>
#include <harness/regression.h>
#include <harness/run_log.h>
#include <harness/run_plan.h>
#include <harness/sweep.h>
#include <holdfast/errors.h>
#include <holdfast/model_io.h>
#include <holdfast/result_json.h>
#include <holdfast/text_parsing.h>
#include <registry.h>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace holdfast::cli {
namespace {

namespace fs = std::filesystem;
using namespace holdfast::harness;

template <typename T>
CLI::Option* add_optional(CLI::App& command, const std::string& flag, std::optional<T>& target, const std::string& help) {
  return command.add_option_function<T>(flag, [&target](const T& value) { target = value; }, help);
}

// The options of a sweep's content, shared by sweep and recommend. Their help differs where the
// commands do: a sweep's flags replace its config's values, and it runs many models; recommend
// has no config and one model, and its runs take every core by default.
void add_sweep_content(CLI::App& command, SweepFlags& flags, bool several_models) {
  const std::string group = "what to run";
  const bool sweep = several_models;
  if (several_models) {
    command.add_option("--model", flags.models, "a model file or a glob (repeat for more); replaces the config's models")
        ->type_name("FILE")
        ->allow_extra_args(false)
        ->group(group);
  }
  add_optional(command, "--refine", flags.refine, sweep ? "refine every model K times first" : "refine the model K times first")
      ->type_name("K")
      ->group(group);
  command
      .add_option("--solver", flags.solvers,
                  sweep ? "a solver variant: [LABEL=]ID[:key=value,...], e.g. anneal:cooling=geometric (repeat for more; "
                          "* = every solver); replaces the config's solvers"
                        : "a solver variant: [LABEL=]ID[:key=value,...], e.g. anneal:cooling=geometric (repeat for more; "
                          "* = every solver); each m keeps the best Q1 of every variant and seed (default swap)")
      ->type_name("SPEC")
      ->allow_extra_args(false)
      ->group(group);
  command.add_option("--set", flags.common_settings, "a setting for every solver that declares it, e.g. starts=closest")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->group(group);
  if (several_models) {
    command.add_option("--points", flags.points, "m values: a list and ranges, e.g. 4-11 or 3,5,7")
        ->type_name("LIST")
        ->group(group);
    command.add_option("--mu", flags.mu, "friction values: a list and ranges, e.g. 0.1,0.2 or 0.05-0.25:0.05")
        ->type_name("LIST")
        ->group(group);
  }
  command.add_option("--cone-edges", flags.cone_edges,
                     sweep ? "cone edge counts (3D), a list" : "cone edge count (3D); a list runs each, and each m keeps the best")
      ->type_name("LIST")
      ->group(group);
  std::vector<Setting> case_settings = sweep_case_settings();
  for (auto& setting : case_settings) {
    if (sweep && setting.axis) setting.help += " (a comma list runs each)";
  }
  add_setting_flags(command, case_settings, group, flags.case_settings);
  command.add_option("--seeds", flags.seeds,
                     sweep ? "a seed count N (seeds 1..N), or a list of seeds such as 1,7,42 or 5-9"
                           : "a seed count N (seeds 1..N), or a list of seeds such as 1,7,42 or 5-9; each m keeps the best "
                             "run (default 1)")
      ->type_name("N|LIST")
      ->group(group);
  add_optional(command, "--threads", flags.threads,
               sweep ? "threads of each run (default 1; results never depend on it)"
                     : "threads of each run (default 0, one per core: the runs go one at a time; results never depend on "
                       "it)")
      ->type_name("N")
      ->group(group);
  const std::string limits = sweep ? "limits of every run" : "limits of every run (every m, variant and seed)";
  std::vector<Setting> limit_settings;
  for (const auto& setting : Termination::declaration().settings()) {
    // recommend's --target is its goal.
    if (several_models || setting.name != limit_names().to_string(Limit::target)) limit_settings.push_back(setting);
  }
  add_setting_flags(command, limit_settings, limits, flags.limits);
}

std::string read_file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool any_content_flag(const SweepFlags& flags) {
  return !flags.models.empty() || flags.refine || !flags.solvers.empty() || !flags.common_settings.empty() ||
         !flags.points.empty() || !flags.mu.empty() || !flags.cone_edges.empty() || !flags.seeds.empty() ||
         !flags.case_settings.empty() || flags.threads || flags.warm_start || !flags.limits.empty();
}

// The sweep to run: the config with the flags over it, or, for a bare --resume, the sweep the
// folder's header records.
SweepSpec sweep_to_run(const SweepCommandOptions& options, std::string& config_text) {
  if (options.config.empty() && options.resume && !any_content_flag(options.flags)) {
    const std::string header = (fs::path(options.output) / "experiment.json").string();
    if (std::error_code ignored; !fs::exists(header, ignored)) throw InputError(header, 0, "missing: give the config (and flags) of the sweep to resume");
    try {
      const nlohmann::json experiment = nlohmann::json::parse(read_file_text(header));
      config_text = experiment.value("config_text", "");
      return sweep_from_json(experiment.at("sweep"));
    } catch (const nlohmann::json::exception& error) {
      throw InputError(header, 0, std::string("not a sweep's header: ") + error.what());
    }
  }
  SweepSpec spec;
  if (!options.config.empty()) {
    spec = read_sweep_config(options.config, solver_registry());
    config_text = read_file_text(options.config);
  }
  apply_flags(spec, options.flags, ".", solver_registry());
  validate(spec, solver_registry());
  return spec;
}

void print_sweep_summary(std::ostream& out, const SweepOutcome& outcome, const std::string& dir, double seconds) {
  out << fmt::format("sweep: {} runs in this {}: {} recorded before, {} ran now ({:.1f} s), {} failed\n",
                     outcome.planned, "part", outcome.resumed, outcome.ran, seconds, outcome.failed);
  if (outcome.torn > 0) out << fmt::format("sweep: dropped {} cut-off line(s) of an earlier session\n", outcome.torn);
  out << fmt::format("wrote {}/runs.csv, runs.jsonl, traces.jsonl and experiment.json\n", dir);
}

int check_command(const SweepCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.config.empty() || any_content_flag(options.flags) || options.resume || !options.shard.empty() ||
      !options.output.empty() || options.skip_unreadable) {
    throw std::invalid_argument("--check runs the rows of its table: it takes no config, sweep flags, --resume, "
                                "--shard, --skip-unreadable or --output (only --root, --jobs, --check-max-seconds, "
                                "--refresh, --quiet, --progress)");
  }
  CheckOptions check;
  check.table = options.check;
  check.root = options.root;
  check.jobs = options.jobs;
  check.max_row_seconds = options.check_max_seconds;
  check.refresh = options.refresh;
  InterruptGuard interrupt_guard;
  check.cancel = InterruptGuard::flag();
  ProgressLine progress(ProgressLine::mode(options.quiet, options.progress, err), err);
  check.on_progress = [&](const SweepProgress& state) { progress.update("check: " + progress_text(state)); };
  const CheckOutcome outcome = check_regression(check);
  progress.finish();
  for (const auto& row : outcome.moved) out << "moved: " << moved_text(row) << '\n';
  out << fmt::format("checked {} of the {} rows of {}: {} moved{}\n", outcome.checked, outcome.table_rows, check.table,
                     outcome.moved.size(), options.refresh && !outcome.interrupted ? " (table refreshed)" : "");
  if (InterruptGuard::interrupted()) {
    err << "holdfast: check interrupted by " << InterruptGuard::signal_name() << '\n';
    return InterruptGuard::exit_status();
  }
  return outcome.moved.empty() ? 0 : 1;
}

}  // namespace

HarnessCommands::HarnessCommands(CLI::App& app)
    : sweep_options_(std::make_unique<SweepCommandOptions>()), recommend_options_(std::make_unique<RecommendOptions>()) {
  SweepCommandOptions& sweep = *sweep_options_;
  sweep_ = app.add_subcommand("sweep", "run many searches (models x solvers x m x mu x seeds) into a run log");
  sweep_->add_option("CONFIG", sweep.config, "a sweep config (TOML; see bench/configs/README.md)");
  add_sweep_content(*sweep_, sweep.flags, /*several_models=*/true);
  sweep_->add_flag_callback("--warm-start", [&sweep] { sweep.flags.warm_start = true; },
                            "start each (m, mu) run from the best set for m - 1 or a lower mu")
      ->group("what to run");
  sweep_->add_flag_callback("--no-warm-start", [&sweep] { sweep.flags.warm_start = false; }, "every run starts cold")
      ->group("what to run");
  const std::string running = "running";
  sweep_->add_option("-o,--output", sweep.output, "the run-log folder (required, except with --check)")
      ->type_name("DIR")
      ->group(running);
  sweep_->add_option("--jobs", sweep.jobs, "runs at once; 0 = one per core")->type_name("N")->capture_default_str()->group(running);
  sweep_->add_option("--shard", sweep.shard, "run only the I-th of N disjoint parts (I from 1); merge them after")
      ->type_name("I/N")
      ->group(running);
  sweep_->add_flag("--resume", sweep.resume, "continue the sweep in --output: runs recorded there are not run again")
      ->group(running);
  sweep_->add_flag("--quiet", sweep.quiet, "no progress line on standard error")->group(running);
  sweep_->add_flag("--progress", sweep.progress, progress_flag_help())->group(running)->excludes("--quiet");
  sweep_->add_flag("--skip-unreadable", sweep.skip_unreadable,
                   "run without the models whose file cannot be read (a corrupt scan among thousands), naming each "
                   "on standard error and in experiment.json's unreadable_models; without it such a file is refused "
                   "before any run")
      ->group(running);
  const std::string checks = "regression checks";
  sweep_->add_option("--check", sweep.check, "run again the rows of a table of runs (the columns of runs.csv) and name "
                                             "every row whose q1 or q2 moved by more than 1e-9 relative or whose elements changed")
      ->type_name("TABLE")
      ->group(checks);
  add_optional(*sweep_, "--check-max-seconds", sweep.check_max_seconds,
               "check only the rows recorded as taking at most S seconds")
      ->type_name("S")
      ->group(checks);
  sweep_->add_flag("--refresh", sweep.refresh, "with --check: write the recomputed values into the table")->group(checks);
  sweep_->add_option("--root", sweep.root, "with --check: the folder the table's model paths are relative to")
      ->type_name("DIR")
      ->capture_default_str()
      ->group(checks);

  merge_ = sweep_->add_subcommand("merge", "merge the run logs of a sweep's shards into the log of the whole sweep");
  merge_->add_option("DIR", sweep.merge_dirs, "the shards' run-log folders")->required();
  merge_->add_option("-o,--output", sweep.merge_output, "the merged run-log folder")->type_name("DIR")->required();
  merge_->add_flag("--partial", sweep.merge_partial,
                   "merge even when runs of the sweep are in none of the folders (a shard not run or not finished): "
                   "the merged log is marked incomplete; without it nothing is written and the exit status is 1");

  RecommendOptions& recommend = *recommend_options_;
  recommend_ = app.add_subcommand("recommend", "the smallest number of points m whose best set reaches a target Q1");
  recommend_->add_option("MODEL", recommend.model, "model file")->required();
  recommend_->add_option("--target", recommend.target, "the Q1 a force-closure set must reach")->type_name("Q")->required();
  recommend_->add_option("--mu", recommend.flags.mu, "friction coefficient (one value)")->type_name("X")->default_str(format_number(CaseSettings{}.mu));
  recommend_->add_option("--points", recommend.flags.points,
                         "the m values to try, a list and ranges (e.g. 3-12): tried from the smallest up, stopping at "
                         "the first that reaches the target")
      ->type_name("LIST")
      ->default_str("2-20");
  add_sweep_content(*recommend_, recommend.flags, /*several_models=*/false);
  recommend_->add_option("--jobs", recommend.jobs, "runs at once (each m's variants and seeds)")
      ->type_name("N")
      ->capture_default_str();
  recommend_->add_flag("--json", recommend.json, "print one JSON object on standard output");
  recommend_->add_flag("--quiet", recommend.quiet, "no progress line on standard error");
  recommend_->add_flag("--progress", recommend.progress, progress_flag_help())->excludes("--quiet");
}

bool HarnessCommands::parsed() const { return sweep_->parsed() || recommend_->parsed(); }

int HarnessCommands::run(const std::vector<std::string>& command_line, std::ostream& out, std::ostream& err) {
  if (merge_->parsed()) return sweep_merge_command(*sweep_options_, out, err);
  if (sweep_->parsed()) return sweep_command(*sweep_options_, command_line, out, err);
  return recommend_command(*recommend_options_, out, err);
}

int sweep_command(const SweepCommandOptions& options, const std::vector<std::string>& command_line, std::ostream& out,
                  std::ostream& err) {
  if (options.jobs < 0 || options.jobs > 1024) throw std::invalid_argument("--jobs must be from 0 to 1024");
  if (!options.check.empty()) return check_command(options, out, err);
  if (options.output.empty()) throw std::invalid_argument("--output DIR is required: the folder of the run log");
  if (options.refresh || options.check_max_seconds) throw std::invalid_argument("--refresh and --check-max-seconds go with --check");
  SweepOptions run;
  run.output = options.output;
  run.jobs = options.jobs;
  run.resume = options.resume;
  if (!options.shard.empty()) std::tie(run.shard, run.shards) = parse_shard(options.shard);
  if (options.skip_unreadable && !options.shard.empty()) {
    throw std::invalid_argument("--skip-unreadable with --shard: each shard's runs would depend on which files its "
                                "node can read; make every model readable, or leave it out of the config");
  }

  // Everything is checked, and every model read, before the first run.
  const SweepSpec spec = sweep_to_run(options, run.config_text);
  const Plan plan =
      plan_runs(spec, solver_registry(), options.skip_unreadable ? UnreadableModels::skip : UnreadableModels::refuse);
  for (const auto& skipped : plan.skipped) err << "holdfast: sweep: skipped, too few elements: " << skipped << '\n';
  for (const auto& unreadable : plan.unreadable) err << "holdfast: sweep: skipped, cannot be read: " << unreadable.error << '\n';
  run.invocation = {{"command_line", command_line}, {"folder", fs::current_path().string()}};

  InterruptGuard interrupt_guard;
  run.cancel = InterruptGuard::flag();
  ProgressLine progress(ProgressLine::mode(options.quiet, options.progress, err), err);
  run.on_progress = [&](const SweepProgress& state) { progress.update("sweep: " + progress_text(state)); };
  const auto started = std::chrono::steady_clock::now();
  const SweepOutcome outcome = run_sweep(spec, plan, run);
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  print_sweep_summary(out, outcome, options.output, seconds);
  if (outcome.interrupted && InterruptGuard::interrupted()) {
    err << fmt::format("holdfast: sweep interrupted by {}: {} of {} runs recorded; 'holdfast sweep --resume --output {}' "
                       "continues it\n",
                       InterruptGuard::signal_name(), outcome.rows.size(), outcome.planned, options.output);
    return InterruptGuard::exit_status();
  }
  return 0;
}

int sweep_merge_command(const SweepCommandOptions& options, std::ostream& out, std::ostream& err) {
  const MergeOutcome outcome = merge_sweeps(options.merge_dirs, options.merge_output, options.merge_partial);
  // A merge that lacks runs is a failure unless asked for: a forgotten or unfinished shard would
  // otherwise pass for the whole sweep, and its report's findings rest on part of the data.
  if (!outcome.written) {
    err << fmt::format("holdfast: sweep merge: {} of the sweep's {} runs are in none of the {} folders (a shard not "
                       "given, not run or not finished); nothing written to {} (--partial merges them anyway)\n",
                       outcome.missing, outcome.planned, options.merge_dirs.size(), options.merge_output);
    return 1;
  }
  out << fmt::format("merged {} folder{} into {}: {} rows, {} duplicates dropped, {} runs missing{}\n",
                     options.merge_dirs.size(), options.merge_dirs.size() == 1 ? "" : "s", options.merge_output, outcome.rows, outcome.duplicates, outcome.missing,
                     outcome.torn > 0 ? fmt::format(", {} cut-off lines dropped", outcome.torn) : "");
  return 0;
}

namespace {

void print_recommendation(std::ostream& out, const RecommendOutcome& outcome, const SweepSpec& spec, double target) {
  out << fmt::format("model     {}{}\n", spec.models.front().name,
                     spec.models.front().refine > 0 ? fmt::format(" refined {} times", spec.models.front().refine) : "");
  out << fmt::format("target    Q1 >= {} at mu {}\n", human(target), format_number(spec.mu.front()));
  out << fmt::format("{:>5}  {:<16}  {:<20}  {:>9}  {}\n", "m", "Q1", "solver", "seconds", "status");
  for (const auto& row : outcome.best) {
    const bool reached = outcome.points && row.points == *outcome.points;
    out << fmt::format("{:>5}  {:<16}  {:<20}  {:>9.3f}  {}{}\n", row.points, human(row.quality.q1), row.label,
                       row.seconds, row.status, reached ? "  <- reaches the target" : "");
  }
  if (outcome.points) {
    const RunRow& best = outcome.best.back();
    out << fmt::format("recommended m = {} (elements {})\n", *outcome.points, join_ids(best.elements));
  } else {
    out << fmt::format("no m up to {} reaches Q1 {}\n", outcome.best.empty() ? 0 : outcome.best.back().points, human(target));
  }
}

nlohmann::json recommendation_json(const RecommendOutcome& outcome, const SweepSpec& spec, double target) {
  nlohmann::json table = nlohmann::json::array();
  for (const auto& row : outcome.best) {
    table.push_back({{"points", row.points}, {"q1", row.quality.q1}, {"solver", row.solver}, {"label", row.label},
                     {"seconds", row.seconds}, {"status", row.status}, {"elements", row.elements},
                     {"force_closure", row.quality.force_closure},
                     {"reached", row.quality.force_closure && row.quality.q1 >= target}});
  }
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& row : outcome.rows) runs.push_back(nlohmann::json::parse(json_text(row_json(row))));
  return {{"command", "recommend"},
          {"model", spec.models.front().name},
          {"refine", spec.models.front().refine},
          {"mu", spec.mu.front()},
          {"target", target},
          {"points", outcome.points ? nlohmann::json(*outcome.points) : nlohmann::json()},
          {"elements", outcome.points ? nlohmann::json(outcome.best.back().elements) : nlohmann::json()},
          {"table", table},
          {"runs", runs}};
}

}  // namespace

int recommend_command(const RecommendOptions& options, std::ostream& out, std::ostream& err) {
  if (options.jobs < 0 || options.jobs > 1024) throw std::invalid_argument("--jobs must be from 0 to 1024");
  SweepFlags flags = options.flags;
  flags.models = {options.model};
  if (flags.points.empty()) flags.points = "2-20";
  if (flags.mu.empty()) flags.mu = format_number(CaseSettings{}.mu);
  if (!flags.threads) flags.threads = 0;  // one run at a time by default: let it use every core
  SweepSpec spec;
  apply_flags(spec, flags, ".", solver_registry());
  if (spec.mu.size() != 1) throw std::invalid_argument("--mu: recommend takes one friction value");
  if (!spec.case_axes.empty()) throw std::invalid_argument("--" + spec.case_axes.front().name + ": recommend takes one value");
  validate(spec, solver_registry());

  InterruptGuard interrupt_guard;
  ProgressLine progress(ProgressLine::mode(options.quiet, options.progress, err), err);
  const RecommendOutcome outcome = recommend(spec, options.target, options.jobs, InterruptGuard::flag(),
                                             [&](const SweepProgress& state) { progress.update("recommend: " + progress_text(state)); });
  progress.finish();
  if (options.json) {
    out << json_text(recommendation_json(outcome, spec, options.target), 2) << '\n';
  } else {
    print_recommendation(out, outcome, spec, options.target);
  }
  if (InterruptGuard::interrupted()) {
    err << "holdfast: recommend interrupted by " << InterruptGuard::signal_name() << '\n';
    return InterruptGuard::exit_status();
  }
  return outcome.points ? 0 : 1;
}

}  // namespace holdfast::cli
