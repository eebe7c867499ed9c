#include "app.h"

#include "commands.h"
#include "help_format.h"
#include "parse_errors.h"
#include "progress.h"
#include "setting_flags.h"
#include "report_command.h"
#include "serve_command.h"
#include "sweep_command.h"

#include <holdfast/case_settings.h>
#include <holdfast/element_graph.h>
#include <holdfast/termination.h>
#include <holdfast/errors.h>
#include <holdfast/run_settings.h>
#include <registry.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <memory>
#include <new>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace holdfast::cli {
namespace {

void add_model_options(CLI::App& command, ModelOptions& options) {
  command.add_option("MODEL", options.path, "model file: .xy/.csv polygon, or .off/.obj/.ply/.stl/.om mesh")
      ->required();
  command.add_option("--refine", options.refine,
                     "refine the model K times first (each level halves segments or splits triangles in 4); "
                     "element ids refer to the refined model")
      ->type_name("K")
      ->capture_default_str();
  command.add_flag("--json", options.json, "print one JSON object on standard output");
}

void add_contacts_out_option(CLI::App& command, std::string& path) {
  command.add_option("--contacts-out", path,
                     "write the contacts' poses to FILE as CSV in the --contacts format (point, inward normal; "
                     "the host element as a comment)")
      ->type_name("FILE");
}

// --elements or --contacts: the set that evaluate and check take.
void add_contact_set_options(CLI::App& command, EvaluateOptions& options) {
  command.add_option("--elements", options.elements,
                     "element ids, e.g. 3,17,42 (contact at each centre); this or --contacts is required")
      ->type_name("IDS");
  command.add_option("--contacts", options.contacts,
                     "CSV file of contacts: x,y,nx,ny (2D) or x,y,z,nx,ny,nz (3D), inward normals; "
                     "a first line naming these columns is skipped; this or --elements is required")
      ->type_name("FILE");
}

void add_verify_flag(CLI::App& command, bool& verify) {
  command.add_flag("--verify", verify,
                   "also check the result's Q1 with the LP check of 'holdfast check' (exit 1 when they disagree)");
}

// The case's contact settings, as CaseSettings declares them (flag, placeholder, help, default).
void add_contact_options(CLI::App& command, ParamMap& given) {
  add_setting_flags(command, CaseSettings::contact_declaration().settings(), "Options", given);
}

template <typename T>
CLI::Option* add_optional(CLI::App& command, const std::string& flag, std::optional<T>& target,
                          const std::string& help) {
  return command.add_option_function<T>(flag, [&target](const T& value) { target = value; }, help);
}

// --svg for 2D models, --ply for 3D ones; the other is refused once the model is read.
void add_picture_options(CLI::App& command, PictureOptions& pictures) {
  command.add_option("--svg", pictures.svg,
                     "2D models: draw the result to FILE (SVG): the contour, the candidates, the chosen contacts "
                     "numbered, with their friction cones")
      ->type_name("FILE");
  command.add_option("--ply", pictures.ply,
                     "3D models: write the mesh to FILE (PLY, for MeshLab or ParaView) with the chosen triangles, "
                     "the visited ones and the rest in three colours, and an arrow along each contact's inward normal")
      ->type_name("FILE");
  auto* map = command.add_option(
      "--distance-map", pictures.distance_map,
      "colour every element by its distance from --from (as the sampling walk measures it, with the search's "
      "--neighborhood and --distance): FILE is an SVG (2D model) or a PLY (3D model)")->type_name("FILE");
  add_optional(command, "--from", pictures.from,
               "the element --distance-map measures from (default: the search's start element; evaluate: the first "
               "element of the set)")
      ->type_name("ELEMENT")
      ->needs(map);
}


// The ids of the solvers that honour `limit`, for its help.
std::string honoured_by(Limit limit) {
  std::vector<std::string> ids;
  for (const auto& entry : solver_registry()) {
    const auto honoured = entry.honoured_limits();
    if (std::find(honoured.begin(), honoured.end(), limit) != honoured.end()) ids.push_back(entry.id);
  }
  return " (honoured by " + join_alternatives(ids, "and") + ")";
}

std::string solver_ids() {
  std::string ids;
  for (const auto& entry : solver_registry()) ids += (ids.empty() ? "" : "|") + entry.id;
  return ids;
}

// Each limit as Termination declares it; its help also says which solvers honour it.
void add_limit_options(CLI::App& command, ParamMap& given) {
  std::vector<Setting> limits = Termination::declaration().settings();
  for (auto& setting : limits) setting.help += honoured_by(*limit_names().find(setting.name));
  add_setting_flags(command, limits, "limits", given);
}

// search --help in groups: model and contacts, search, limits, one per solver, output.
void add_search_options(CLI::App& command, SearchOptions& search) {
  add_model_options(command, search.model);
  add_contact_options(command, search.case_settings);
  for (CLI::Option* option : command.get_options()) {
    if (option != command.get_help_ptr()) option->group("model and contacts");
  }

  const std::string group = "search";
  add_setting_flags(command, CaseSettings::search_declaration().settings(), group, search.case_settings);
  command.get_option("--points")->type_name("M")->required();
  command.add_option("--solver", search.solver, "the search method; 'holdfast solvers' describes each")
      ->type_name(solver_ids())
      ->capture_default_str()
      ->group(group);
  command.add_flag("--polish", search.polish,
                   "then polish the result: each contact moves over the surface to raise the quality (NLopt), "
                   "with the --polish-* settings; both results are printed")
      ->group(group);
  add_setting_flags(command, RunSettings::declaration().settings(), group, search.run_settings);

  add_limit_options(command, search.limit_settings);
  add_solver_flags(command, search.solver_settings);

  // CLI11 lists groups in the order of their first option: add_model_options' --json moves last.
  const std::string json_help = command.get_option("--json")->get_description();
  command.remove_option(command.get_option("--json"));
  command.add_flag("--json", search.model.json, json_help)->group("output");
  command.add_flag("--quiet", search.quiet, "no progress line on standard error")->group("output");
  command.add_flag("--progress", search.progress, progress_flag_help())->group("output")->excludes("--quiet");
  add_verify_flag(command, search.verify);
  command.get_option("--verify")->group("output");
  add_contacts_out_option(command, search.contacts_out);
  command.get_option("--contacts-out")->group("output");
  add_picture_options(command, search.pictures);
  command.get_option("--svg")->group("output");
  command.get_option("--ply")->group("output");
  command.get_option("--distance-map")->group("output");
  command.get_option("--from")->group("output");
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

// Applies decimal_number() to every option that CLI11 converts to a number itself: those shown
// with a number's placeholder (the solver settings are strings, parsed by their declarations).
void check_numbers_are_decimal(CLI::App& app) {
  static const std::vector<std::string> number_placeholders{"INT", "UINT", "FLOAT", "K", "M", "N", "Q", "S", "X"};
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
    for (CLI::Option* option : command->get_options()) {
      const std::string type = option->get_type_name();
      if (std::find(number_placeholders.begin(), number_placeholders.end(), type) != number_placeholders.end()) {
        option->check(decimal_number());
      }
    }
  }
}

CLI::App* add_info_command(CLI::App& app, InfoOptions& info) {
  auto* info_cmd = app.add_subcommand("info", "describe a model: elements, centroid, rho, orientation; "
                                              "optionally draw a map of distances from one element");
  add_model_options(*info_cmd, info.model);
  auto* distance_map = info_cmd->add_option(
      "--distance-map", info.distance_map,
      "colour every element by its distance from --from, as a sampling walk measures it: FILE is an SVG (2D model) "
      "or a PLY (3D model)")->type_name("FILE");
  auto* from = add_optional(*info_cmd, "--from", info.from, "the element the distance map measures from")
                   ->type_name("ELEMENT");
  distance_map->needs(from);
  from->needs(distance_map);
  info_cmd->add_option("--neighborhood", info.neighborhood,
                       "for the distance map: 3D neighbours share an edge (standard) or a vertex (extended)")
      ->type_name(neighborhood_names().choices())
      ->capture_default_str();
  info_cmd->add_option("--distance", info.distance,
                       "for the distance map: each step costs the distance between centres (euclidean) or 1 (discrete)")
      ->type_name(distance_kind_names().choices())
      ->capture_default_str();
  add_setting_flags(*info_cmd, CaseSettings::surface_settings(), "surface and regions (as search takes them)",
                    info.surface);
  return info_cmd;
}

CLI::App* add_refine_command(CLI::App& app, RefineOptions& refine) {
  auto* refine_cmd = app.add_subcommand("refine", "write a refined copy of a model");
  refine_cmd->add_option("MODEL", refine.path, "model file")->required();
  refine_cmd->add_option("--times", refine.times, "levels of refinement")->type_name("K")->required();
  refine_cmd->add_option("-o,--output", refine.output, "output file; its extension picks the format "
                                                       "(.xy/.csv, .off/.obj/.ply/.stl)")
      ->type_name("OUT")
      ->required();
  refine_cmd->add_flag("--json", refine.json, "print one JSON object on standard output");
  return refine_cmd;
}

CLI::App* add_evaluate_command(CLI::App& app, EvaluateOptions& evaluate) {
  auto* evaluate_cmd = app.add_subcommand("evaluate", "quality (Q1, Q2, Q3, signed Q1) of a given set of contacts");
  add_model_options(*evaluate_cmd, evaluate.model);
  add_contact_set_options(*evaluate_cmd, evaluate);
  evaluate_cmd
      ->add_option("--sets", evaluate.sets,
                   "evaluate many sets: one per line, element ids (3,17,42) or a contacts file (relative to FILE's "
                   "folder); one CSV row per set, or JSON Lines with --json; instead of --elements and --contacts")
      ->type_name("FILE");
  add_contact_options(*evaluate_cmd, evaluate.case_settings);
  add_contacts_out_option(*evaluate_cmd, evaluate.contacts_out);
  add_picture_options(*evaluate_cmd, evaluate.pictures);
  add_verify_flag(*evaluate_cmd, evaluate.verify);
  return evaluate_cmd;
}

CLI::App* add_check_command(CLI::App& app, CheckCommandOptions& check) {
  auto* check_cmd = app.add_subcommand(
      "check", "check Q1 of a set of contacts with linear programs solved by Ipopt, independently of the kernel "
               "(exit 1 when they disagree)");
  add_model_options(*check_cmd, check.set.model);
  add_contact_set_options(*check_cmd, check.set);
  add_contact_options(*check_cmd, check.set.case_settings);
  add_optional(*check_cmd, "--q1", check.q1, "check this Q1, computed elsewhere, instead of the kernel's")
      ->type_name("X");
  return check_cmd;
}

// An unknown flag of the deepest command named (holdfast sweep merge ...: its flags are the ones
// that apply), as the message to print; named before CLI11 would complain of a missing required
// option.
std::optional<std::string> unknown_flag_message(const CLI::App& app, int argc, const char* const* argv) {
  if (argc <= 1) return std::nullopt;
  const CLI::App* command = &app;
  int first = 1;
  for (bool descended = true; descended && first < argc;) {
    descended = false;
    for (const CLI::App* sub : command->get_subcommands({})) {
      if (sub->get_name() == argv[first]) {
        command = sub;
        ++first;
        descended = true;
        break;
      }
    }
  }
  if (command == &app) return std::nullopt;
  const auto unknown = unknown_flag(*command, argc, argv, first);
  if (!unknown) return std::nullopt;
  return *unknown + " (see '" + command_path(*command) + " --help')";
}

// The one line for a command line CLI11 refused.
void report_parse_error(const CLI::App& app, const CLI::ParseError& error, int argc, const char* const* argv,
                        std::ostream& err) {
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
    return;
  }
  const std::string where = subs.empty() ? "holdfast" : "holdfast " + subs.front()->get_name();
  err << "holdfast: " << reworded(error, subs.empty() ? nullptr : subs.front()) << " (see '" << where
      << " --help')\n";
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"holdfast: finds and evaluates fixturing (grasping) points on 2D and 3D objects.\n"
               "Run 'holdfast COMMAND --help' for a command's options.",
               "holdfast"};
  app.formatter(std::make_shared<HelpFormatter>());  // before the subcommands, which inherit it
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("holdfast ") + HOLDFAST_VERSION);

  InfoOptions info;
  auto* info_cmd = add_info_command(app, info);
  RefineOptions refine;
  auto* refine_cmd = add_refine_command(app, refine);
  EvaluateOptions evaluate;
  auto* evaluate_cmd = add_evaluate_command(app, evaluate);
  SearchOptions search;
  auto* search_cmd = app.add_subcommand("search", "choose the best set of contact points");
  add_search_options(*search_cmd, search);
  CheckCommandOptions check;
  auto* check_cmd = add_check_command(app, check);
  SolversOptions solvers;
  auto* solvers_cmd = app.add_subcommand("solvers", "list the solvers, their settings and the limits they honour");
  solvers_cmd->add_flag("--json", solvers.json, "print one JSON object on standard output");
  HarnessCommands harness(app);  // sweep, sweep merge, recommend
  ReportCommandOptions report;
  auto* report_cmd = add_report_command(app, report);
  ServeCommandOptions serve;
  auto* serve_cmd = add_serve_command(app, serve);
  check_numbers_are_decimal(app);

  if (const auto unknown = unknown_flag_message(app, argc, argv)) {
    err << "holdfast: " << *unknown << '\n';
    return 2;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();  // the chosen command's help, its usage line beginning "holdfast COMMAND"
    return 0;
  } catch (const CLI::CallForVersion&) {
    out << std::string("holdfast ") + HOLDFAST_VERSION << '\n';
    return 0;
  } catch (const CLI::ParseError& error) {
    report_parse_error(app, error, argc, argv, err);
    return 2;
  }

  try {
    if (info_cmd->parsed()) return info_command(info, out);
    if (refine_cmd->parsed()) return refine_command(refine, out);
    if (evaluate_cmd->parsed()) return evaluate_command(evaluate, out, err);
    if (search_cmd->parsed()) return search_command(search, out, err);
    if (check_cmd->parsed()) return check_command(check, out, err);
    if (harness.parsed()) return harness.run(std::vector<std::string>(argv, argv + argc), out, err);
    if (report_cmd->parsed()) return report_command(report, std::vector<std::string>(argv, argv + argc), out, err);
    if (serve_cmd->parsed()) return serve_command(serve, out, err);
    return solvers_command(solvers, out);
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
