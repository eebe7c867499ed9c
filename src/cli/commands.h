// The subcommands, apart from argument parsing (app.cpp). Each writes its result to `out` and
// throws InputError / std::invalid_argument for bad input, which run() turns into exit status 2.
#pragma once

#include <api/contact_set.h>
#include <holdfast/contact.h>
#include <holdfast/element_graph.h>
#include <holdfast/model.h>
#include <holdfast/settings.h>
#include <holdfast/wrench.h>

#include <nlohmann/json_fwd.hpp>

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace holdfast::cli {

struct ModelOptions {
  std::string path;
  int refine = 0;
  bool json = false;
};

// Pictures of the result (picture_output.cpp): an SVG for a 2D model, a PLY for a 3D one.
struct PictureOptions {
  std::string svg;
  std::string ply;
  std::string distance_map;  // a map of distances from `from` (.svg for 2D, .ply for 3D)
  std::optional<int> from;   // default: the search's start element, or the set's first element
};

// info, and optionally a map of every element's distance from one (the paper's figure 5).
struct InfoOptions {
  ModelOptions model;
  std::string distance_map;  // the map's file: .svg for a 2D model, .ply for a 3D one
  std::optional<int> from;   // the element distances are measured from
  std::string neighborhood = to_string(Neighborhood::extended);  // as swap's settings
  std::string distance = to_string(DistanceKind::euclidean);
  ParamMap surface;  // CaseSettings::surface_settings() as typed
};

struct RefineOptions {
  std::string path;
  int times = 1;
  std::string output;
  bool json = false;
};

struct EvaluateOptions {
  ModelOptions model;
  // The case's contact settings as typed (--mu 0.5: "mu" -> "0.5"), parsed by CaseSettings.
  ParamMap case_settings;
  std::string elements;  // "3,17,42"
  std::string contacts;  // a CSV file of contacts
  std::string sets;      // a file of many sets, one per line (batch evaluation)
  std::string contacts_out;  // where to write the contacts' poses (CSV), if anywhere
  PictureOptions pictures;
  bool verify = false;   // also run the LP check on the set
};

// holdfast check: the set as for evaluate, and optionally a Q1 computed elsewhere to check.
struct CheckCommandOptions {
  EvaluateOptions set;
  std::optional<double> q1;
};

struct SearchOptions {
  ModelOptions model;
  // The case as typed (contacts, points, measure, ...), parsed by CaseSettings.
  ParamMap case_settings;
  std::string solver = "swap";
  std::string contacts_out;  // where to write the chosen contacts' poses (CSV), if anywhere
  PictureOptions pictures;
  // Settings given on the command line, by name, as typed: those of the solvers (checked against
  // the chosen one) and those of the run (seed, threads). Flags left out keep the defaults.
  ParamMap solver_settings;
  ParamMap run_settings;
  ParamMap limit_settings;  // parsed by Termination::declaration()
  bool quiet = false;
  bool progress = false;  // --progress: lines of progress also when standard error is no terminal
  bool verify = false;  // also run the LP check on the result's set
  bool polish = false;  // polish the solver's result (solvers/polish), with the polish-* settings
};

struct SolversOptions {
  bool json = false;
};

int info_command(const InfoOptions& options, std::ostream& out);
int refine_command(const RefineOptions& options, std::ostream& out);
// `err` receives the notices: a "wrote FILE" line for each file written, an interruption.
int evaluate_command(const EvaluateOptions& options, std::ostream& out, std::ostream& err);
int search_command(const SearchOptions& options, std::ostream& out, std::ostream& err);
int solvers_command(const SolversOptions& options, std::ostream& out);
int check_command(const CheckCommandOptions& options, std::ostream& out, std::ostream& err);  // check_command.cpp

// The contact set of --elements or --contacts (exactly one), with its model, settings and
// wrenches (one contact per table entry, in the order given).
using api::ContactSet;
ContactSet read_contact_set(const EvaluateOptions& options);
// What evaluate and check print about the set before their results.
void print_contact_set(std::ostream& out, const ContactSet& set);

// The model at `options.path`, refined `options.refine` times; messages name the level `flag`.
api::ModelSource load_refined_model(const ModelOptions& options, const std::string& flag = "--refine");

// "--candidates 1,2,3" or "--candidates FILE" (ids separated by commas, spaces or lines; '#'
// comments), checked against `model` (refined `refine` times, which messages mention).
std::vector<int> read_candidates(const std::string& text, const Model& model, int refine);

}  // namespace holdfast::cli
