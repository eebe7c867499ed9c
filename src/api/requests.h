// What every front end (the command line, the Python module, the HTTP server) calls: the
// commands as library functions. A request is a map of settings keyed by the command line's
// flag names without "--" ("mu", "cone-edges", "max-visited", ...), values as typed; the
// declarations of the case (holdfast/case_settings.h), the limits (holdfast/termination.h), the
// run (holdfast/run_settings.h) and each solver parse and check it, so no front end declares a
// setting, a default or a check again. Each command returns the JSON object its `--json` prints.
// Bad input throws std::invalid_argument or InputError with the command line's one-line message.
#pragma once

#include <holdfast/case_settings.h>
#include <holdfast/contact.h>
#include <holdfast/model.h>
#include <holdfast/quality.h>
#include <holdfast/result.h>
#include <holdfast/run_settings.h>
#include <holdfast/settings.h>
#include <holdfast/solver.h>
#include <holdfast/termination.h>
#include <holdfast/wrench.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace holdfast::api {

// A model and the name results give it (the command line prints the path as typed).
struct ModelSource {
  std::shared_ptr<const Model> model;
  std::string name;
  int refine = 0;  // levels of refinement applied to the file's model; ids refer to the refined one
};

// The model at `path`, refined `refine` times, with the command line's checks and messages
// (`flag` names the level in them).
ModelSource load_model_source(const std::string& path, int refine = 0, const std::string& flag = "--refine");

// A model built from arrays (Python, uploads): `name` is what results print as "model".
ModelSource model_source(Model model, std::string name);

using Request = ParamMap;

// What `info --json` prints.
nlohmann::json info(const ModelSource& source);

// The contact settings and the kernel of `request` resolved against the model: what evaluate,
// check and evaluate_many share. Keys other than the case's are refused, naming them.
struct EvaluationCase {
  ModelSource source;
  CaseSettings settings;
  ContactSettings contact;
  TorqueFrame frame;

  // The wrenches of the centre contacts of the elements `sets` use, for evaluating those sets
  // (ids checked already): on a scan of a million triangles a few sets cost what they cost, not
  // every element's wrenches.
  std::shared_ptr<const WrenchTable> element_table(const std::vector<std::vector<int>>& sets) const;
};
EvaluationCase evaluation_case(const ModelSource& source, const Request& request);

// `evaluate --elements IDS --json` (ids checked as the command line checks them).
nlohmann::json evaluate(const ModelSource& source, const std::vector<int>& elements, const Request& request);
// `evaluate --contacts FILE --json`: contacts anywhere on the surface; `contacts_file` is what
// the result names (empty: null).
nlohmann::json evaluate_contacts(const ModelSource& source, const std::vector<Contact>& contacts,
                                 const Request& request, const std::string& contacts_file = "");
// `check --elements IDS --json`, optionally of a Q1 computed elsewhere (`q1` of the request).
nlohmann::json check(const ModelSource& source, const std::vector<int>& elements, const Request& request);

// Many sets of one case at once, on `threads` threads (0 = one per core), in the order given;
// `parts` says whether Q2 and Q3 are computed. Stops early when `cancel` is set (the sets not
// evaluated then are left default: check `cancel` after).
std::vector<Quality> evaluate_many(const EvaluationCase& evaluation, const std::vector<std::vector<int>>& sets,
                                   QualityParts parts, int threads = 0, const std::atomic<bool>* cancel = nullptr);
// The same through `evaluator`, whose table holds every element the sets use (ids not checked).
std::vector<Quality> evaluate_many(const Evaluator& evaluator, const std::vector<std::vector<int>>& sets,
                                   QualityParts parts, int threads = 0, const std::atomic<bool>* cancel = nullptr);

// What a long run tells its front end, and how the front end stops it.
struct RunCallbacks {
  std::function<void(const Progress&)> progress;  // called from the solver's threads, serialised
  const std::atomic<bool>* cancel = nullptr;      // set to stop at the next step; the best so far is kept
};

// `search --json`: the request holds the case ("points" required), "solver" (default swap),
// the solver's own settings, the run's (seed, threads) and the limits.
nlohmann::json search(const ModelSource& source, const Request& request, const RunCallbacks& callbacks = {});

// Every declared setting: the case's, the run's, the limits' and each solver's (a name a few
// solvers share appears once for each).
std::vector<Setting> every_setting();

// `solvers --json`, with the declarations of the case settings and the limits beside the
// solvers', so that a front end builds its form from them.
nlohmann::json solvers();

}  // namespace holdfast::api
