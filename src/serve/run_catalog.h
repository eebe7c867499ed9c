// The run logs a server offers: every folder under its --runs folders that holds a sweep's run
// log (runs.jsonl, runs.csv or experiment.json, harness/run_log.h), named by its path relative to
// the --runs folder (the folder's own name when the --runs folder is itself a run log).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace holdfast::serve {

class RunCatalog {
 public:
  explicit RunCatalog(std::vector<std::filesystem::path> folders);

  // [{name, rows, experiment: {name, started, state...} or null}], by name.
  nlohmann::json list() const;

  // {name, experiment, rows: [the lines of runs.jsonl], traces: {run_id: [...]}, torn_lines}.
  // Throws HttpError 404 for a name that is not a run log inside a served folder, InputError
  // (400) for a malformed log.
  nlohmann::json get(const std::string& name) const;

 private:
  std::filesystem::path resolve(const std::string& name) const;
  std::vector<std::filesystem::path> folders_;
};

}  // namespace holdfast::serve
