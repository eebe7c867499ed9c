// The subcommands, apart from argument parsing (app.cpp). Each writes its result to `out` and
// throws InputError / std::invalid_argument for bad input, which run() turns into exit status 2.
#pragma once

#include <holdfast/contact.h>
#include <holdfast/model.h>
#include <holdfast/settings.h>

#include <iosfwd>
#include <optional>
#include <string>

namespace holdfast::cli {

struct ModelOptions {
  std::string path;
  int refine = 0;
  bool json = false;
};

// Contact settings as typed on the command line, before they are checked; the defaults are
// ContactSettings'.
struct ContactOptions {
  double mu = ContactSettings{}.mu;
  int cone_edges = ContactSettings{}.cone_edges;
  std::string cone_norm = to_string(ContactSettings{}.cone_norm);
  std::string lambda = "auto";
  std::string torque_origin = "centroid";
  std::string kernel = "fast";  // how Q1 is computed: fast or hull

  ContactSettings resolve(int dimension) const;
};

struct RefineOptions {
  std::string path;
  int times = 1;
  std::string output;
  bool json = false;
};

struct EvaluateOptions {
  ModelOptions model;
  ContactOptions contact;
  std::string elements;  // "3,17,42"
  std::string contacts;  // a CSV file of contacts
  std::string contacts_out;  // where to write the contacts' poses (CSV), if anywhere
};

struct SearchOptions {
  ModelOptions model;
  ContactOptions contact;
  int points = 0;
  std::string solver = "swap";
  std::string measure = "q1";
  std::string rank_nonclosure = "signed-q1";
  std::string candidates;  // "1,2,3" or a file of ids
  std::string contacts_out;  // where to write the chosen contacts' poses (CSV), if anywhere
  // Settings given on the command line, by name, as typed: those of the solvers (checked against
  // the chosen one) and those of the run (seed, threads). Flags left out keep the defaults.
  ParamMap solver_settings;
  ParamMap run_settings;
  std::optional<long long> max_visited, max_stall, max_evaluations;
  std::optional<double> target, time_limit;
  bool quiet = false;
  bool no_prune = false;
  bool polish = false;  // polish the solver's result (solvers/polish), with the polish-* settings
};

struct SolversOptions {
  bool json = false;
};

int info_command(const ModelOptions& options, std::ostream& out);
int refine_command(const RefineOptions& options, std::ostream& out);
int evaluate_command(const EvaluateOptions& options, std::ostream& out);
int search_command(const SearchOptions& options, std::ostream& out);
int solvers_command(const SolversOptions& options, std::ostream& out);

// The model at `options.path`, refined `options.refine` times.
Model load_refined_model(const ModelOptions& options);

}  // namespace holdfast::cli
