#include "harness/run_log.h"

#include "harness/csv.h"

#include <holdfast/errors.h>
#include <holdfast/model_io.h>
#include <holdfast/result_json.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace holdfast::harness {
namespace {

namespace fs = std::filesystem;

const char* const kExperiment = "experiment.json";
const char* const kRunsCsv = "runs.csv";
const char* const kRunsJsonl = "runs.jsonl";
const char* const kTraces = "traces.jsonl";

std::string path_in(const std::string& dir, const char* name) { return (fs::path(dir) / name).string(); }

std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Each complete line of a JSON-lines file, parsed; a last line without its line break is torn.
template <typename Read>
void read_json_lines(const std::string& path, std::size_t& torn, Read read) {
  const std::string text = read_whole(path);
  std::size_t begin = 0;
  long line = 0;
  while (begin < text.size()) {
    ++line;
    const auto end = text.find('\n', begin);
    if (end == std::string::npos) {
      ++torn;  // cut off by a crash mid-write: the run is not recorded, and runs again on resume
      break;
    }
    const std::string content = text.substr(begin, end - begin);
    begin = end + 1;
    if (content.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      read(nlohmann::ordered_json::parse(content));
    } catch (const std::exception& error) {
      throw InputError(path, line, std::string("not a run-log line: ") + error.what());
    }
  }
}

void write_all(int fd, const std::string& text, const char* name) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t count = ::write(fd, text.data() + written, text.size() - written);
    if (count < 0 && errno == EINTR) continue;
    if (count <= 0) throw std::runtime_error(std::string("cannot write ") + name + ": " + std::strerror(errno));
    written += static_cast<std::size_t>(count);
  }
}

int open_for_append(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path, 0, std::string("cannot open for writing: ") + std::strerror(errno));
  return fd;
}

std::string csv_text(const std::vector<RunRow>& rows) {
  const auto header = run_columns(rows);
  std::string text = csv_line(header);
  for (const auto& row : rows) text += csv_line(csv_fields(row, header));
  return text;
}

}  // namespace

bool holds_run_log(const std::string& dir) {
  for (const char* name : {kExperiment, kRunsCsv, kRunsJsonl, kTraces}) {
    if (std::error_code ignored; fs::exists(path_in(dir, name), ignored)) return true;
  }
  return false;
}

RunLog read_run_log(const std::string& dir) {
  RunLog log;
  const std::string experiment = path_in(dir, kExperiment);
  if (std::error_code ignored; fs::exists(experiment, ignored)) {
    try {
      log.experiment = nlohmann::json::parse(read_whole(experiment));
    } catch (const std::exception& error) {
      throw InputError(experiment, 0, std::string("not the JSON of an experiment header: ") + error.what());
    }
  }
  read_json_lines(path_in(dir, kRunsJsonl), log.torn_lines,
                  [&](const nlohmann::ordered_json& json) { log.rows.push_back(row_from_json(json)); });
  read_json_lines(path_in(dir, kTraces), log.torn_lines, [&](const nlohmann::ordered_json& line) {
    const nlohmann::json json = line;
    log.traces[json.at("run_id").get<std::string>()] = trace_from_json(json);
  });
  return log;
}

std::vector<RunRow> read_runs_csv(const std::string& path, std::vector<long>* lines) {
  if (std::error_code ignored; fs::is_directory(path, ignored)) throw InputError(path, 0, "is a folder, not a CSV table of runs");
  std::ifstream probe(path);
  if (!probe) throw InputError(path, 0, "cannot open the table of runs");
  bool torn = false;
  const auto records = parse_csv(read_whole(path), path, &torn);
  if (records.empty()) throw InputError(path, 0, "no header line (expected the columns of runs.csv)");
  const auto& header = records.front().fields;
  std::vector<RunRow> rows;
  for (std::size_t i = 1; i < records.size(); ++i) {
    const auto& record = records[i];
    if (record.fields.size() == 1 && record.fields.front().empty()) continue;  // a blank line
    if (record.fields.size() != header.size()) {
      throw InputError(path, record.line, std::to_string(record.fields.size()) + " fields, but the header has " +
                                              std::to_string(header.size()));
    }
    try {
      rows.push_back(row_from_csv(header, record.fields));
      if (lines) lines->push_back(record.line);
    } catch (const InputError& error) {
      throw InputError(path, record.line, error.problem());
    } catch (const std::invalid_argument& error) {
      throw InputError(path, record.line, error.what());
    }
  }
  return rows;
}

void write_runs_csv(const std::string& path, const std::vector<RunRow>& rows) {
  const std::string text = csv_text(rows);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

void write_run_log(const std::string& dir, const std::vector<RunRow>& rows,
                   const std::map<std::string, std::vector<TracePoint>>& traces) {
  std::string jsonl, trace_lines;
  for (const auto& row : rows) {
    jsonl += json_text(row_json(row)) + '\n';
    const auto trace = traces.find(row.run_id);
    if (trace != traces.end()) trace_lines += json_text(trace_line_json(row.run_id, trace->second)) + '\n';
  }
  write_file_atomically(path_in(dir, kTraces), [&](std::ostream& out) { out << trace_lines; });
  write_file_atomically(path_in(dir, kRunsJsonl), [&](std::ostream& out) { out << jsonl; });
  write_runs_csv(path_in(dir, kRunsCsv), rows);
}

void write_experiment(const std::string& dir, const nlohmann::json& experiment) {
  const std::string text = json_text(experiment, 2) + '\n';
  write_file_atomically(path_in(dir, kExperiment), [&](std::ostream& out) { out << text; });
}

RunLogAppender::RunLogAppender(const std::string& dir) {
  traces_ = open_for_append(path_in(dir, kTraces));
  jsonl_ = open_for_append(path_in(dir, kRunsJsonl));
  csv_ = open_for_append(path_in(dir, kRunsCsv));
  // runs.csv's header: the one there (a resumed sweep), else written with the first row, whose
  // columns it has (a column of some logs, task_factor, is there when the first row holds it;
  // runs.jsonl keeps it in any case, and the log is rewritten from runs.jsonl at the end).
  struct stat status {};
  if (::fstat(csv_, &status) == 0 && status.st_size > 0) {
    std::ifstream in(path_in(dir, kRunsCsv), std::ios::binary);
    std::string line;
    std::getline(in, line);
    const auto records = parse_csv(line + "\n", path_in(dir, kRunsCsv));
    csv_header_ = records.empty() ? run_columns() : records.front().fields;
  }
}

RunLogAppender::~RunLogAppender() {
  for (const int fd : {csv_, jsonl_, traces_}) {
    if (fd >= 0) ::close(fd);
  }
}

void RunLogAppender::append(const RunRow& row, const std::vector<TracePoint>& trace) {
  // Each line is built first and written with one call: a whole line or, at worst after a
  // crash, a torn last line that reading drops. runs.jsonl is the record: a run is done once
  // its line is there.
  const std::string trace_line = json_text(trace_line_json(row.run_id, trace)) + '\n';
  const std::string json_line = json_text(row_json(row)) + '\n';
  std::lock_guard<std::mutex> lock(mutex_);
  std::string csv_text;
  if (csv_header_.empty()) {
    csv_header_ = run_columns(std::vector<RunRow>{row});
    csv_text = csv_line(csv_header_);
  }
  csv_text += csv_line(csv_fields(row, csv_header_));
  write_all(traces_, trace_line, kTraces);
  write_all(jsonl_, json_line, kRunsJsonl);
  write_all(csv_, csv_text, kRunsCsv);
}

}  // namespace holdfast::harness
