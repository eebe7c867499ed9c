#include "harness/run_log.h"

#include "harness/csv.h"

#include <holdfast/errors.h>
#include <holdfast/model_io.h>
#include <holdfast/parallel.h>
#include <holdfast/result_json.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace holdfast::harness {
namespace {

namespace fs = std::filesystem;

const char* const kExperiment = "experiment.json";
const char* const kRunsCsv = "runs.csv";
const char* const kRunsJsonl = "runs.jsonl";
const char* const kTraces = "traces.jsonl";

std::string path_in(const std::string& dir, const char* name) { return (fs::path(dir) / name).string(); }

// With one allocation of the file's size (a string stream would copy the text twice).
std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError::cannot_open(path, "cannot open the file");
  std::string text;
  std::error_code unknown_size;
  if (const auto size = fs::file_size(path, unknown_size); !unknown_size) text.reserve(size);
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) text.append(buffer, static_cast<std::size_t>(in.gcount()));
  return text;
}

// A JSON-lines file is read a block of this many bytes at a time, never whole (a log of 10^5
// rows has a runs.jsonl of 180 MB), into one buffer.
constexpr std::size_t kBlockBytes = std::size_t{1} << 22;

struct NumberedLine {
  std::string_view text;
  long number = 0;  // in the file, from 1
};

// The lines of `text` that are not blank, numbered on from `line` (which ends as the last one's).
std::vector<NumberedLine> lines_of(std::string_view text, long& line) {
  std::vector<NumberedLine> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const auto end = std::min(text.find('\n', begin), text.size());
    const std::string_view content = text.substr(begin, end - begin);
    begin = end + 1;
    ++line;
    if (content.find_first_not_of(" \t\r") != std::string_view::npos) lines.push_back({content, line});
  }
  return lines;
}

// parse(text) of each line, spread over `threads`, appended to `values` in the order of the lines.
// A line that does not parse throws InputError naming it: the first such line (parallel_for
// rethrows the lowest item's error), whichever thread met it first.
template <class Value, class Parse>
void parse_lines(const std::string& path, const std::vector<NumberedLine>& lines, int threads, Parse& parse,
                 std::vector<Value>& values) {
  const std::size_t offset = values.size();
  values.resize(offset + lines.size());
  parallel_for(lines.size(), threads, [&](std::size_t i) {
    try {
      values[offset + i] = parse(lines[i].text);
    } catch (const std::exception& error) {
      throw InputError(path, lines[i].number, std::string("not a run-log line: ") + error.what());
    }
  });
}

// The values a file holds, reckoned from the size of its first lines with an eighth to spare: the
// values are parsed in place, and memory reserved and never reached costs nothing.
std::size_t expected_count(const std::string& path, std::size_t lines, std::size_t bytes) {
  std::error_code unknown_size;
  const auto size = fs::file_size(path, unknown_size);
  if (unknown_size || bytes == 0) return lines;
  return static_cast<std::size_t>(1.125 * static_cast<double>(lines) * static_cast<double>(size) / static_cast<double>(bytes));
}

// parse(text) of each complete line of a JSON-lines file that is not blank, in the file's order; a
// last line without its line break is torn. An empty list when the file is missing.
template <class Value, class Parse>
std::vector<Value> read_json_lines(const std::string& path, int threads, std::size_t& torn, Parse parse) {
  std::ifstream in(path, std::ios::binary);
  std::vector<Value> values;
  std::string block(kBlockBytes, '\0');
  std::size_t filled = 0;  // block[0, filled): the lines read and not yet parsed
  long line = 0;
  while (in) {
    if (filled == block.size()) block.resize(2 * block.size());  // a line longer than the block
    in.read(block.data() + filled, static_cast<std::streamsize>(block.size() - filled));
    filled += static_cast<std::size_t>(in.gcount());
    const std::string_view text(block.data(), filled);
    const std::size_t complete = text.rfind('\n') + 1;  // 0 when no line is complete yet
    const auto lines = lines_of(text.substr(0, complete), line);
    if (values.capacity() == 0) values.reserve(expected_count(path, lines.size(), complete));
    parse_lines(path, lines, threads, parse, values);
    std::copy(block.begin() + static_cast<std::ptrdiff_t>(complete), block.begin() + static_cast<std::ptrdiff_t>(filled),
              block.begin());
    filled -= complete;
  }
  // An error reading (not the end of the file) would drop the rows after it without a word.
  if (in.bad()) {
    throw InputError(path, line, std::string(line > 0 ? "cannot read past this line: " : "cannot read: ") +
                                     std::strerror(errno));
  }
  if (filled > 0) ++torn;  // cut off by a crash mid-write: the run is not recorded, and runs again on resume
  return values;
}

// A line's JSON, parsed in place.
template <class Json>
Json json_of(std::string_view text) {
  return Json::parse(text.data(), text.data() + text.size());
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

RunLog read_run_log(const std::string& dir, int threads) {
  RunLog log;
  const std::string experiment = path_in(dir, kExperiment);
  if (std::error_code ignored; fs::exists(experiment, ignored)) {
    const std::string text = read_whole(experiment);
    try {
      log.experiment = nlohmann::json::parse(text);
    } catch (const std::exception& error) {
      throw InputError(experiment, 0, std::string("not the JSON of an experiment header: ") + error.what());
    }
  }
  threads = thread_count(threads);
  log.rows = read_json_lines<RunRow>(path_in(dir, kRunsJsonl), threads, log.torn_lines, [](std::string_view line) {
    return row_from_json(json_of<nlohmann::ordered_json>(line));
  });
  using RunTrace = std::pair<std::string, std::vector<TracePoint>>;
  auto traces = read_json_lines<RunTrace>(path_in(dir, kTraces), threads, log.torn_lines, [](std::string_view line) {
    const auto json = json_of<nlohmann::json>(line);
    return RunTrace(json.at("run_id").get<std::string>(), trace_from_json(json));
  });
  for (auto& [run_id, trace] : traces) log.traces[run_id] = std::move(trace);  // in file order: a later line wins
  return log;
}

std::vector<RunRow> read_runs_csv(const std::string& path, std::vector<long>* lines) {
  if (std::error_code ignored; fs::is_directory(path, ignored)) throw InputError::cannot_open(path, "is a folder, not a CSV table of runs");
  std::ifstream probe(path);
  if (!probe) throw InputError::cannot_open(path, "cannot open the table of runs");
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
