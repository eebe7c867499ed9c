// A search as every front end runs it: the request parsed by the declarations (case, solver,
// run, limits), the problem built, the solver run through its frame, then optionally polished
// and checked; its JSON is what `search --json` prints.
#pragma once

#include "api/requests.h"

#include <check/lp_check.h>
#include <check/task_check.h>
#include <polish/polish.h>

#include <memory>
#include <optional>
#include <string>

namespace holdfast::api {

struct SearchRequest {
  CaseSettings case_settings;
  std::string solver = "swap";
  ParamMap solver_settings;  // the solver's own, as typed: its declaration parses them
  RunSettings run;
  Termination limits;
  std::optional<PolishOptions> polish;  // polish the result afterwards, with these settings
  bool verify = false;                  // check the result's Q1 with the LP check
};

// `request` split by the declarations; what is left belongs to the solver, whose declaration
// refuses names it does not have. Throws std::invalid_argument naming a bad setting, an unknown
// solver or a limit the solver does not honour; nothing about the model is checked yet.
SearchRequest parse_search_request(Request request);

struct SearchRun {
  ModelSource source;
  SearchRequest request;
  std::unique_ptr<Problem> problem;
  std::unique_ptr<Solver> solver;
  Result result;
  std::optional<Result> polished;
  std::optional<check::CheckResult> verification;  // not when cancelled
  std::optional<check::TaskCheck> task_verification;  // the same, of the task factor, with a task
  bool cancelled = false;                          // the callbacks' cancel flag was set
  std::vector<std::string> notes;                  // what the request asked that means nothing here

  // --verify's verdict: the LP check, and the task check with a task, agree (true unverified).
  bool verified() const {
    return (!verification || verification->agrees) && (!task_verification || task_verification->agrees);
  }
  // What `search --json` prints.
  nlohmann::json json() const;
};

SearchRun run_search(const ModelSource& source, const SearchRequest& request, const RunCallbacks& callbacks = {});

}  // namespace holdfast::api
