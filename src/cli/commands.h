// The subcommands, apart from argument parsing (app.cpp). Each writes its result to `out` and
// throws InputError / std::invalid_argument for bad input, which run() turns into exit status 2.
#pragma once

#include <holdfast/contact.h>
#include <holdfast/model.h>

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace holdfast::cli {

struct ModelOptions {
  std::string path;
  int refine = 0;
  bool json = false;
};

// Contact settings as typed on the command line, before they are checked.
struct ContactOptions {
  double mu = 0.1;
  int cone_edges = 8;
  std::string cone_norm = "unit-normal";
  std::string lambda = "auto";
  std::string torque_origin = "centroid";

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
};

struct SearchOptions {
  ModelOptions model;
  ContactOptions contact;
  int points = 0;
  std::string solver = "swap";
  std::string measure = "q1";
  std::string rank_nonclosure = "signed-q1";
  std::string candidates;  // "1,2,3" or a file of ids
  // Solver settings given on the command line (flags left out keep the solver's defaults).
  std::optional<std::string> sampling, distance, neighborhood, starts, max_subsets, threads;
  std::string seed = "1";
  std::optional<long long> max_visited, max_stall, max_evaluations;
  std::optional<double> target, time_limit;
  bool quiet = false;
};

int info_command(const ModelOptions& options, std::ostream& out);
int refine_command(const RefineOptions& options, std::ostream& out);
int evaluate_command(const EvaluateOptions& options, std::ostream& out);
int search_command(const SearchOptions& options, std::ostream& out);
int solvers_command(std::ostream& out);

// The model at `options.path`, refined `options.refine` times; messages name the level `flag`.
Model load_refined_model(const ModelOptions& options, const std::string& flag = "--refine");

// "--candidates 1,2,3" or "--candidates FILE" (ids separated by commas, spaces or lines; '#'
// comments), checked against `model` (refined `refine` times, which messages mention).
std::vector<int> read_candidates(const std::string& text, const Model& model, int refine);

}  // namespace holdfast::cli
