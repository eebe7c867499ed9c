#include "serve/run_catalog.h"

#include "serve/http_error.h"
#include "serve/safe_path.h"

#include <harness/run_log.h>
#include <harness/run_row.h>

#include <fstream>
#include <map>
#include <system_error>

namespace holdfast::serve {
namespace fs = std::filesystem;

namespace {

std::size_t line_count(const fs::path& path) {
  std::ifstream in(path);
  std::size_t count = 0;
  std::string line;
  while (std::getline(in, line)) count += line.empty() ? 0 : 1;
  return count;
}

// What a listing shows of experiment.json: small fields only (the full header comes with the log).
nlohmann::json experiment_summary(const fs::path& folder) {
  std::ifstream in(folder / "experiment.json");
  if (!in) return nullptr;
  const auto json = nlohmann::json::parse(in, nullptr, false);
  if (json.is_discarded() || !json.is_object()) return nullptr;
  nlohmann::json summary = nlohmann::json::object();
  for (const auto& item : json.items()) {
    if (item.value().is_primitive()) summary[item.key()] = item.value();
  }
  return summary;
}

}  // namespace

RunCatalog::RunCatalog(std::vector<fs::path> folders) : folders_(std::move(folders)) {}

nlohmann::json RunCatalog::list() const {
  std::map<std::string, fs::path> logs;
  for (const auto& folder : folders_) {
    if (harness::holds_run_log(folder.string())) logs.emplace(folder.filename().string(), folder);
    for_each_below(folder, 6, [&](const fs::directory_entry& entry) {
      std::error_code kind_error;
      if (!entry.is_directory(kind_error) || !is_inside(folder, entry.path())) return;
      if (harness::holds_run_log(entry.path().string())) {
        logs.emplace(entry.path().lexically_relative(folder).generic_string(), entry.path());
      }
    });
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [name, path] : logs) {
    list.push_back({{"name", name}, {"rows", line_count(path / "runs.jsonl")}, {"experiment", experiment_summary(path)}});
  }
  return list;
}

fs::path RunCatalog::resolve(const std::string& name) const {
  for (const auto& folder : folders_) {
    // The --runs folder itself, by its own name.
    if (name == folder.filename().string() && harness::holds_run_log(folder.string())) return folder;
    const auto path = resolve_inside(folder, name);
    std::error_code error;
    if (path && fs::is_directory(*path, error) && harness::holds_run_log(path->string())) return *path;
  }
  throw not_found("no run log '" + name + "' (GET /api/runs lists them)");
}

nlohmann::json RunCatalog::get(const std::string& name) const {
  const fs::path folder = resolve(name);
  const auto log = harness::read_run_log(folder.string());
  nlohmann::json rows = nlohmann::json::array();
  // Through text: row_json keeps the column order (ordered_json), which the answer keeps too.
  for (const auto& row : log.rows) rows.push_back(nlohmann::json::parse(harness::row_json(row).dump()));
  nlohmann::json traces = nlohmann::json::object();
  for (const auto& [run_id, trace] : log.traces) traces[run_id] = harness::trace_line_json(run_id, trace)["trace"];
  return {{"name", name},
          {"experiment", log.experiment},
          {"rows", rows},
          {"traces", traces},
          {"torn_lines", log.torn_lines}};
}

}  // namespace holdfast::serve
