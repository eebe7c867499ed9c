#include "app.h"

#include "commands.h"

#include <holdfast/errors.h>

#include <CLI/CLI.hpp>

#include <cctype>
#include <new>
#include <ostream>
#include <stdexcept>

namespace holdfast::cli {
namespace {

void add_model_options(CLI::App& command, ModelOptions& options) {
  command.add_option("MODEL", options.path, "model file: .xy/.csv polygon, or .off/.obj/.ply/.stl/.om mesh")
      ->required();
  command.add_option("--refine", options.refine,
                     "refine the model K times first (each level halves segments or splits triangles in 4); "
                     "element ids refer to the refined model")
      ->default_val(0);
  command.add_flag("--json", options.json, "print one JSON object on standard output");
}

void add_contact_options(CLI::App& command, ContactOptions& options) {
  command.add_option("--mu", options.mu, "Coulomb friction coefficient at every contact (0 = frictionless)")
      ->default_val(0.1);
  command.add_option("--cone-edges", options.cone_edges, "edges of the polyhedral friction cone (3D; at least 3)")
      ->default_val(8);
  command.add_option("--cone-norm", options.cone_norm,
                     "unit-normal: normal component 1 (GraspIt!, Dex-Net); unit-edge: unit edges (OpenRAVE, Simox)")
      ->default_val("unit-normal");
  command.add_option("--lambda", options.lambda,
                     "torque scale: auto = 1/rho (rho = largest distance from the torque origin to a vertex), "
                     "or a number > 0")
      ->default_val("auto");
  command.add_option("--torque-origin", options.torque_origin, "where torques are taken: centroid, or x,y[,z]")
      ->default_val("centroid");
}

template <typename T>
CLI::Option* add_optional(CLI::App& command, const std::string& flag, std::optional<T>& target,
                          const std::string& help) {
  return command.add_option_function<T>(flag, [&target](const T& value) { target = value; }, help);
}

// Numbers on the command line are decimal. CLI11 reads integers with base prefixes (0x10 is 16,
// 010 is 8, 0b11 is 3) and floating-point numbers with strtold (0x10 is 16): prefixes are
// refused, and leading zeros read as the decimal number they look like.
CLI::Validator decimal_number() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const std::size_t digits = !value.empty() && (value[0] == '+' || value[0] == '-') ? 1 : 0;
        if (value.size() > digits + 1 && value[digits] == '0' && std::string("xXbBoO").find(value[digits + 1]) !=
                                                                       std::string::npos) {
          return "'" + value + "' is not a decimal number";
        }
        while (value.size() > digits + 1 && value[digits] == '0' && std::isdigit(static_cast<unsigned char>(value[digits + 1]))) {
          value.erase(digits, 1);
        }
        return {};
      },
      "", "decimal number");
}

// Applies decimal_number() to every option that CLI11 converts to a number itself.
void check_numbers_are_decimal(CLI::App& app) {
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
    for (CLI::Option* option : command->get_options()) {
      const std::string type = option->get_type_name();
      if (type == "INT" || type == "UINT" || type == "FLOAT") option->check(decimal_number());
    }
  }
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"holdfast: finds and evaluates fixturing (grasping) points on 2D and 3D objects.\n"
               "Run 'holdfast COMMAND --help' for a command's options.",
               "holdfast"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("holdfast ") + HOLDFAST_VERSION);

  ModelOptions info;
  auto* info_cmd = app.add_subcommand("info", "describe a model: elements, centroid, rho, orientation");
  add_model_options(*info_cmd, info);

  RefineOptions refine;
  auto* refine_cmd = app.add_subcommand("refine", "write a refined copy of a model");
  refine_cmd->add_option("MODEL", refine.path, "model file")->required();
  refine_cmd->add_option("--times", refine.times, "levels of refinement")->required();
  refine_cmd->add_option("-o,--output", refine.output, "output file; its extension picks the format "
                                                       "(.xy/.csv, .off/.obj/.ply/.stl)")
      ->required();
  refine_cmd->add_flag("--json", refine.json, "print one JSON object on standard output");

  EvaluateOptions evaluate;
  auto* evaluate_cmd = app.add_subcommand("evaluate", "quality (Q1, Q2, Q3, signed Q1) of a given set of contacts");
  add_model_options(*evaluate_cmd, evaluate.model);
  evaluate_cmd->add_option("--elements", evaluate.elements, "element ids, e.g. 3,17,42 (contact at each centre)");
  evaluate_cmd->add_option("--contacts", evaluate.contacts,
                           "CSV file of contacts: x,y,nx,ny (2D) or x,y,z,nx,ny,nz (3D), inward normals; "
                           "a first line naming these columns is skipped");
  add_contact_options(*evaluate_cmd, evaluate.contact);

  SearchOptions search;
  auto* search_cmd = app.add_subcommand("search", "choose the best set of contact points");
  add_model_options(*search_cmd, search.model);
  search_cmd->add_option("--points", search.points, "number of fixturing points m")->required();
  add_contact_options(*search_cmd, search.contact);
  search_cmd->add_option("--solver", search.solver, "swap (the paper's heuristic) or exhaustive (every m-subset); "
                                                    "'holdfast solvers' lists them")
      ->default_val("swap");
  search_cmd->add_option("--measure", search.measure, "q1 (largest ball) or q2 (hull volume)")->default_val("q1");
  search_cmd->add_option("--rank-nonclosure", search.rank_nonclosure,
                         "how sets that are not force closure rank: signed-q1 (by distance to force closure, so "
                         "the search can climb) or zero (all equal, as in the paper)")
      ->default_val("signed-q1");
  search_cmd->add_option("--candidates", search.candidates,
                         "elements that may be chosen: ids like 1,2,3 or a file of ids (default: all)");
  add_optional(*search_cmd, "--sampling", search.sampling,
               "swap: deterministic (farthest point), random (seeded) or manual (the --candidates order) "
               "[default: deterministic]");
  add_optional(*search_cmd, "--distance", search.distance,
               "swap: euclidean (between centres) or discrete (1 per step) [default: euclidean]");
  add_optional(*search_cmd, "--neighborhood", search.neighborhood,
               "swap, 3D: standard (triangles sharing an edge) or extended (sharing a vertex) [default: extended]");
  add_optional(*search_cmd, "--starts", search.starts,
               "swap: comma-separated starts, each closest, furthest, random or an element id; the best result "
               "is kept [default: closest,furthest,random]");
  add_optional(*search_cmd, "--max-visited", search.max_visited,
               "stop each start after N visited elements, the m initial ones included [default: all]");
  add_optional(*search_cmd, "--max-stall", search.max_stall, "stop each start after N visits without improvement");
  add_optional(*search_cmd, "--target", search.target, "stop once a force-closure set reaches this quality");
  add_optional(*search_cmd, "--time-limit", search.time_limit, "stop the whole search after S seconds");
  add_optional(*search_cmd, "--max-evaluations", search.max_evaluations, "stop the whole search after N evaluations");
  add_optional(*search_cmd, "--max-subsets", search.max_subsets,
               "exhaustive: refuse problems with more subsets than N [default: 2000000]")
      ->type_name("N");
  add_optional(*search_cmd, "--threads", search.threads, "exhaustive: threads to use [default: all cores]")
      ->type_name("N");
  search_cmd->add_option("--seed", search.seed, "seed of every random choice (printed with the result)")
      ->default_val("1")
      ->type_name("N");
  search_cmd->add_flag("--quiet", search.quiet, "no progress line on standard error");

  app.add_subcommand("solvers", "list the solvers and their settings");
  check_numbers_are_decimal(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    const CLI::App* target = &app;
    for (auto* sub : app.get_subcommands()) target = sub;
    out << target->help();
    return 0;
  } catch (const CLI::CallForVersion&) {
    out << std::string("holdfast ") + HOLDFAST_VERSION << '\n';
    return 0;
  } catch (const CLI::ParseError& error) {
    // CLI11 reports a mistyped command as a missing one; name the word the user typed instead.
    const auto subs = app.get_subcommands();
    if (subs.empty() && argc > 1) {
      std::string names;
      for (const CLI::App* command : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + command->get_name();
      if (argv[1][0] == '-') {
        err << "holdfast: unknown option '" << argv[1] << "' (a command comes first: one of " << names
            << "; see 'holdfast --help')\n";
      } else {
        err << "holdfast: unknown command '" << argv[1] << "' (expected one of " << names << "; see 'holdfast --help')\n";
      }
      return 2;
    }
    const std::string where = subs.empty() ? "holdfast" : "holdfast " + subs.front()->get_name();
    err << "holdfast: " << error.what() << " (see '" << where << " --help')\n";
    return 2;
  }

  try {
    if (info_cmd->parsed()) return info_command(info, out);
    if (refine_cmd->parsed()) return refine_command(refine, out);
    if (evaluate_cmd->parsed()) return evaluate_command(evaluate, out);
    if (search_cmd->parsed()) return search_command(search, out);
    return solvers_command(out);
  } catch (const InputError& error) {
    err << "holdfast: " << error.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& error) {
    err << "holdfast: " << error.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    err << "holdfast: out of memory\n";
    return 1;
  } catch (const std::exception& error) {
    err << "holdfast: internal error: " << error.what() << '\n';
    return 1;
  }
}

}  // namespace holdfast::cli
