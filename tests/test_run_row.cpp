// The columns of a run log (src/harness/run_columns.h): every committed run log reads back and
// writes out byte for byte, a row with every column set goes through CSV and JSON Lines unchanged,
// the comparison names each column but the timings, reports/README.md lists exactly the table's
// columns, and a column added to a copy of the table is written, read and compared by every loop.
#include "test_support.h"

#include <harness/csv.h>
#include <harness/run_columns.h>
#include <harness/run_log.h>
#include <harness/run_row.h>
#include <harness/sweep_spec.h>

#include <holdfast/result_json.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using holdfast::test::read_text;
using holdfast::test::temp_dir;
using holdfast::json_text;
using namespace holdfast::harness;

const std::string kSource = fs::path(HOLDFAST_DATASETS_DIR).parent_path().string();

std::string source_path(const std::string& relative) { return (fs::path(kSource) / relative).string(); }

// Every committed run-log folder under reports/ (a folder with a runs.jsonl).
std::vector<std::string> committed_run_logs() {
  std::vector<std::string> dirs;
  for (const auto& entry : fs::recursive_directory_iterator(source_path("reports"))) {
    if (entry.path().filename() == "runs.jsonl") dirs.push_back(entry.path().parent_path().string());
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

// A finished row with every column set, none to its default, and two starts.
RunRow full_row() {
  RunRow row;
  row.run_id = "0123456789abcdef";
  row.run_index = 7;
  row.model = "datasets/lshape.xy";
  row.refine = 2;
  row.candidates = "0-40:2";
  row.element_count = 96;
  row.dimension = 2;
  row.points = 4;
  row.mu = 0.25;
  row.cone_edges = 6;
  row.cone_norm = holdfast::ConeNorm::unit_edge;
  row.measure = holdfast::Measure::q2;
  row.rank_nonclosure = holdfast::NonClosureRanking::zero;
  row.kernel = holdfast::Kernel::hull;
  row.label = "swap-random";
  row.solver = "swap";
  row.settings = {{"sampling", "random"}, {"starts", "closest,furthest,random"}, {"prune", "true"}};
  row.limits.target_quality = 0.125;
  row.limits.max_visits = 300;
  row.limits.max_stall = 40;
  row.limits.max_evaluations = 5000;
  row.limits.time_limit = 2.5;
  row.seed = 18446744073709551615ull;  // the largest seed: CSV reads it as unsigned
  row.threads = 2;
  row.warm_start = true;
  row.warm_from = "fedcba9876543210";
  row.init = {3, 9, 27, 81};
  row.start = "furthest";
  row.start_element = 12;
  row.status = "stalled";
  row.quality = {0.1234567890123, 0.5, 0.2469135780246, -0.0625, true};
  row.quality.task_factor = 0.3125;  // a run with a task: the column of some logs is there
  row.elements = {4, 18, 33, 90};
  row.evaluations = 321;
  row.pruned = 45;
  row.bound_evaluations = 67;
  row.visits = 89;
  row.seconds = 0.015625;
  row.starts = {{"closest", 1, "exhausted", {0.1, 0.2, 0.5, 0.1, true}, {1, 2, 3, 4}, 10, 11, 0.5},
                {"furthest", 12, "stalled", row.quality, row.elements, 311, 78, 0.25}};
  row.best_known_q1 = 0.25;
  row.best_known_source = "optimum";
  row.best_known_run = "00000000000000ff";
  row.gap = 0.5061728439508;
  return row;
}

// `row` through a line of runs.csv (a header line first) and back.
RunRow through_csv(const RunRow& row) {
  const auto records = parse_csv(csv_line(run_columns(std::vector<RunRow>{row})) + csv_line(csv_fields(row)), "runs.csv");
  return row_from_csv(records.at(0).fields, records.at(1).fields);
}

// `row` through a line of runs.jsonl and back.
RunRow through_json(const RunRow& row) { return row_from_json(nlohmann::ordered_json::parse(json_text(row_json(row)))); }

TEST(RunRowCommittedLogs, EveryCommittedRunLogReadsBackAndWritesOutByteForByte) {
  const auto dirs = committed_run_logs();
  ASSERT_GE(dirs.size(), 5u);  // examples/smoke, optimum-run and the three paper runs
  for (const auto& dir : dirs) {
    SCOPED_TRACE(dir);
    const RunLog log = read_run_log(dir);
    ASSERT_FALSE(log.rows.empty());
    EXPECT_EQ(log.torn_lines, 0u);
    // Rewritten from runs.jsonl: the three files as committed.
    const std::string out = temp_dir() + "/" + fs::path(dir).filename().string();
    fs::create_directories(out);
    write_run_log(out, log.rows, log.traces);
    for (const std::string file : {"/runs.csv", "/runs.jsonl", "/traces.jsonl"}) {
      EXPECT_TRUE(read_text(out + file) == read_text(dir + file)) << file << " written again differs";
    }
    // Read from runs.csv: the same rows (runs.csv has no starts) and the same file.
    const auto csv_rows = read_runs_csv(dir + "/runs.csv");
    ASSERT_EQ(csv_rows.size(), log.rows.size());
    for (std::size_t i = 0; i < csv_rows.size(); ++i) {
      std::string difference;
      EXPECT_TRUE(same_apart_from_timings(log.rows[i], csv_rows[i], &difference) || difference == "starts")
          << "row " << i << " differs in " << difference;
      EXPECT_EQ(log.rows[i].seconds, csv_rows[i].seconds);
    }
    write_runs_csv(out + "/from-csv.csv", csv_rows);
    EXPECT_TRUE(read_text(out + "/from-csv.csv") == read_text(dir + "/runs.csv")) << "runs.csv through its rows differs";
  }
}

TEST(RunRowCommittedLogs, TheRegressionTableReadsBackAndWritesOutByteForByte) {
  const std::string table = source_path("reports/regression/reference.csv");
  const std::string out = temp_dir() + "/reference.csv";
  write_runs_csv(out, read_runs_csv(table));
  EXPECT_TRUE(read_text(out) == read_text(table));
}

TEST(RunRowRoundTrip, ARowWithEveryColumnSetGoesThroughCsvAndJsonUnchanged) {
  const RunRow row = full_row();
  const RunRow csv = through_csv(row), json = through_json(row);
  std::string difference;
  // runs.csv has no starts: the one difference it may show.
  EXPECT_FALSE(same_apart_from_timings(row, csv, &difference));
  EXPECT_EQ(difference, "starts");
  EXPECT_TRUE(csv.starts.empty());
  EXPECT_TRUE(same_apart_from_timings(row, json, &difference)) << difference;
  for (const RunRow* back : {&csv, &json}) {
    EXPECT_EQ(back->seconds, row.seconds);
    EXPECT_EQ(limits_text(back->limits), limits_text(row.limits));
    EXPECT_EQ(csv_fields(*back), csv_fields(row));
  }
  EXPECT_EQ(json_text(row_json(json)), json_text(row_json(row)));
  EXPECT_EQ(json.starts.at(1).seconds, 0.25);
  // What each column looks like in either file.
  const auto fields = csv_fields(row);
  const auto& columns = run_columns();
  ASSERT_EQ(fields.size(), columns.size());
  const auto field = [&](const std::string& name) {
    return fields.at(static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin()));
  };
  EXPECT_EQ(field("settings"), "sampling=random starts=closest,furthest,random prune=true");
  EXPECT_EQ(field("limits"), "target=0.125 max-visited=300 max-stall=40 max-evaluations=5000 time-limit=2.5");
  EXPECT_EQ(field("seed"), "18446744073709551615");
  EXPECT_EQ(field("warm_start"), "true");
  EXPECT_EQ(field("init"), "3 9 27 81");
  EXPECT_EQ(field("elements"), "4 18 33 90");
  EXPECT_EQ(field("signed_q1"), "-0.0625");
  const std::string line = json_text(row_json(row));
  for (const std::string part :
       {R"("settings":{"sampling":"random","starts":"closest,furthest,random","prune":"true"})",
        R"("limits":{"max_evaluations":5000,"max_stall":40,"max_visited":300,"target":0.125,"time_limit":2.5})",
        R"("init":[3,9,27,81])", R"("warm_start":true)", R"("gap":0.5061728439508,"starts":[{"start":"closest")"}) {
    EXPECT_NE(line.find(part), std::string::npos) << part << " not in " << line;
  }
  // Keys in the order of the columns, then starts.
  std::vector<std::string> keys;
  const auto written = row_json(row);  // items() of a temporary would outlive it
  for (const auto& [key, value] : written.items()) keys.push_back(key);
  std::vector<std::string> expected = run_columns();
  expected.push_back("starts");
  EXPECT_EQ(keys, expected);
}

TEST(RunRowRoundTrip, AFailedRowHasItsOutcomeEmptyAndTheRestKept) {
  RunRow row = full_row();
  row.status = "error";
  row.error = "the model, a wall";
  row.starts.clear();
  row.gap.reset();
  row.quality.task_factor.reset();  // a failed run has no outcome, and so no task factor either
  const auto fields = csv_fields(row);
  const auto columns = run_columns(std::vector<RunRow>{row});
  EXPECT_EQ(std::count(columns.begin(), columns.end(), "task_factor"), 0);
  const auto json = row_json(row);
  const std::vector<std::string> outcome = {"start",  "start_element", "q1",          "q2",      "q3",
                                            "signed_q1", "force_closure", "elements", "evaluations", "pruned",
                                            "bound_evaluations", "visits", "seconds"};
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const bool is_outcome = std::find(outcome.begin(), outcome.end(), columns[i]) != outcome.end();
    EXPECT_EQ(fields[i].empty(), is_outcome || columns[i] == "gap") << columns[i];
    EXPECT_EQ(json.at(columns[i]).is_null(), is_outcome || columns[i] == "gap") << columns[i];
  }
  for (const RunRow& back : {through_csv(row), through_json(row)}) {
    EXPECT_TRUE(back.failed());
    EXPECT_EQ(back.error, row.error);
    EXPECT_EQ(back.model, row.model);
    EXPECT_EQ(back.init, row.init);
    EXPECT_EQ(back.best_known_q1, row.best_known_q1);
    EXPECT_FALSE(back.gap);
    // The outcome as a fresh row has it.
    EXPECT_EQ(back.start_element, -1);
    EXPECT_TRUE(back.elements.empty());
    EXPECT_EQ(back.quality.q1, 0.0);
    EXPECT_EQ(back.evaluations, 0);
    EXPECT_EQ(csv_fields(back), fields);
  }
}

TEST(RunRowRoundTrip, EmptyTextsAreNullInJsonAndNoneStaysNone) {
  RunRow row = full_row();
  row.candidates.clear();
  row.warm_from.clear();
  row.best_known_source.clear();
  row.best_known_run.clear();
  row.best_known_q1.reset();
  row.gap.reset();
  row.start.clear();
  row.start_element = -1;
  row.limits = {};
  row.init.clear();
  const auto json = row_json(row);
  for (const std::string key : {"candidates", "warm_from", "error", "best_known_source", "best_known_run",
                                "best_known_q1", "gap", "start_element"}) {
    EXPECT_TRUE(json.at(key).is_null()) << key;
  }
  EXPECT_EQ(json.at("start"), "");  // a text of the outcome: empty, not null
  EXPECT_EQ(json_text(json.at("limits")),
            R"({"max_evaluations":null,"max_stall":null,"max_visited":null,"target":null,"time_limit":null})");
  EXPECT_EQ(json.at("init"), nlohmann::ordered_json::array());
  for (const RunRow& back : {through_csv(row), through_json(row)}) {
    EXPECT_EQ(csv_fields(back), csv_fields(row));
    EXPECT_FALSE(back.best_known_q1);
    EXPECT_EQ(back.start_element, -1);
    EXPECT_TRUE(back.limits.given_limits().empty());
  }
}

// An old log without the columns added since: each read as it was before the column existed.
TEST(RunRowRoundTrip, AnOldLogMissingLaterColumnsReadsTheirDefaults) {
  const std::vector<std::string> header = {"model", "points", "mu", "cone_edges", "solver", "seed", "status", "q1", "q2", "elements"};
  const RunRow row = row_from_csv(header, {"datasets/square.xy", "3", "0.1", "8", "swap", "4", "exhausted", "0.5", "0.25", "0 1 2"});
  EXPECT_EQ(row.run_id, "");
  EXPECT_EQ(row.run_index, -1);
  EXPECT_EQ(row.cone_norm, holdfast::ConeNorm::unit_normal);
  EXPECT_EQ(row.measure, holdfast::Measure::q1);
  EXPECT_EQ(row.rank_nonclosure, holdfast::NonClosureRanking::signed_q1);
  EXPECT_EQ(row.kernel, holdfast::Kernel::fast);
  EXPECT_EQ(row.label, "swap");  // the solver's id
  EXPECT_EQ(row.threads, 1);
  EXPECT_FALSE(row.warm_start);
  EXPECT_EQ(row.start_element, -1);
  EXPECT_EQ(row.quality.q3, 0.0);
  EXPECT_EQ(row.quality.signed_q1, 0.5);  // Q1, for a log from before signed Q1
  EXPECT_TRUE(row.quality.force_closure);  // Q1 > 0
  EXPECT_EQ(row.seconds, 0.0);
  EXPECT_FALSE(row.best_known_q1);
  // Each required column missing is named.
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::vector<std::string> fewer = header;
    fewer.erase(fewer.begin() + static_cast<long>(i));
    std::vector<std::string> fields = {"datasets/square.xy", "3", "0.1", "8", "swap", "4", "exhausted", "0.5", "0.25", "0 1 2"};
    fields.erase(fields.begin() + static_cast<long>(i));
    try {
      row_from_csv(fewer, fields);
      ADD_FAILURE() << "read without " << header[i];
    } catch (const std::invalid_argument& error) {
      EXPECT_EQ(std::string(error.what()), "no column '" + header[i] + "'");
    }
  }
}

// Each column alone changed (taken from another row through its CSV field) is the difference the
// comparison names; seconds alone, a timing, is none.
TEST(RunRowCompare, EachColumnButTheTimingsIsNamedByTheComparison) {
  const RunRow a = full_row();
  RunRow other;
  other.run_id = "ffffffffffffffff";
  other.run_index = 8;
  other.model = "datasets/square.xy";
  other.refine = 1;
  other.candidates = "0-3";
  other.element_count = 8;
  other.dimension = 3;
  other.points = 5;
  other.mu = 0.5;
  other.cone_edges = 4;
  other.cone_norm = holdfast::ConeNorm::unit_normal;
  other.measure = holdfast::Measure::q1;
  other.rank_nonclosure = holdfast::NonClosureRanking::signed_q1;
  other.kernel = holdfast::Kernel::fast;
  other.label = "swap2";
  other.solver = "polish";
  other.settings = {{"sampling", "deterministic"}};
  other.limits.max_visits = 10;
  other.seed = 3;
  other.threads = 4;
  other.warm_start = false;
  other.warm_from = "x";
  other.init = {1};
  other.start = "closest";
  other.start_element = 2;
  other.status = "exhausted";
  other.error = "odd";
  other.quality = {0.75, 0.625, 0.375, 0.75, false};
  other.quality.task_factor = 0.5;
  other.elements = {5};
  other.evaluations = 1;
  other.pruned = 2;
  other.bound_evaluations = 3;
  other.visits = 4;
  other.seconds = 9.0;
  other.best_known_q1 = 1.0;
  other.best_known_source = "best-found";
  other.best_known_run = "y";
  other.gap = 0.0;
  const auto& columns = run_columns();
  const auto a_fields = csv_fields(a), other_fields = csv_fields(other);
  RunRow a_again = through_csv(a);
  a_again.starts = a.starts;
  ASSERT_TRUE(same_apart_from_timings(a, a_again));
  for (std::size_t i = 0; i < columns.size(); ++i) {
    ASSERT_NE(a_fields[i], other_fields[i]) << columns[i];
    auto fields = a_fields;
    fields[i] = other_fields[i];
    RunRow changed = row_from_csv(columns, fields);
    changed.starts = a.starts;
    std::string difference;
    if (columns[i] == "seconds") {
      EXPECT_TRUE(same_apart_from_timings(a, changed, &difference)) << difference;
    } else {
      EXPECT_FALSE(same_apart_from_timings(a, changed, &difference)) << columns[i];
      EXPECT_EQ(difference, columns[i]);
    }
  }
  // The starts, apart from their seconds.
  RunRow b = a;
  b.starts[1].seconds = 7.0;
  EXPECT_TRUE(same_apart_from_timings(a, b));
  b.starts[1].visits += 1;
  std::string difference;
  EXPECT_FALSE(same_apart_from_timings(a, b, &difference));
  EXPECT_EQ(difference, "starts[1]");
}

// reports/README.md's table "Columns of runs.csv and runs.jsonl", in its order.
std::vector<std::pair<std::string, std::string>> readme_columns() {
  std::ifstream in(source_path("reports/README.md"));
  std::string line;
  bool in_section = false, in_table = false;
  std::vector<std::pair<std::string, std::string>> columns;
  while (std::getline(in, line)) {
    if (line.rfind("### ", 0) == 0) in_section = line.find("Columns of `runs.csv`") != std::string::npos;
    if (!in_section) continue;
    if (line == "| column | type | meaning |") {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    if (line.rfind("|---", 0) == 0) continue;
    if (line.rfind("| ", 0) != 0) break;  // the end of the table
    // "| `name` | type | meaning |": the first two cells, the name without its backquotes.
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    std::string cell;
    while (std::getline(row, cell, '|')) cells.push_back(cell);
    EXPECT_GE(cells.size(), 3u) << line;
    if (cells.size() < 2) continue;
    const auto trim = [](std::string text) {
      text.erase(0, text.find_first_not_of(' '));
      text.erase(text.find_last_not_of(' ') + 1);
      return text;
    };
    std::string name = trim(cells[0]);
    EXPECT_TRUE(name.size() > 2 && name.front() == '`' && name.back() == '`') << line;
    if (name.size() > 2) name = name.substr(1, name.size() - 2);
    columns.emplace_back(name, trim(cells[1]));
  }
  return columns;
}

TEST(RunRowReadme, TheColumnTableOfReportsReadmeIsRunColumnsInOrder) {
  const auto documented = readme_columns();
  std::vector<std::string> names;
  for (const auto& [name, type] : documented) names.push_back(name);
  EXPECT_EQ(names, run_columns());
  // And each column's type as the table's kind names it.
  std::map<std::string, std::string> type_of(documented.begin(), documented.end());
  for (const auto& column : run_table()) EXPECT_EQ(type_of[column.name], column_type(column.kind)) << column.name;
}

// The roles of the table's columns, as reports/README.md states them.
TEST(RunRowTable, TheRolesOfTheColumns) {
  std::vector<std::string> timings, outcome, derived;
  for (const auto& column : run_table()) {
    if (column.timing) timings.push_back(column.name);
    if (column.outcome) outcome.push_back(column.name);
    if (column.derived) derived.push_back(column.name);
  }
  EXPECT_EQ(timings, std::vector<std::string>{"seconds"});
  // "every outcome column below up to `seconds` is empty", and start, start_element before status.
  EXPECT_EQ(outcome, (std::vector<std::string>{"start", "start_element", "q1", "q2", "q3", "signed_q1", "force_closure",
                                               "task_factor", "elements", "evaluations", "pruned", "bound_evaluations", "visits",
                                               "seconds"}));
  EXPECT_EQ(derived, (std::vector<std::string>{"best_known_q1", "best_known_source", "best_known_run", "gap"}));
  // The derived columns are empty until recompute_derived, which fills every one of them.
  RunRow row = full_row();
  row.best_known_q1.reset();
  row.best_known_source.clear();
  row.best_known_run.clear();
  row.gap.reset();
  std::vector<RunRow> rows = {row};
  recompute_derived(rows);
  const auto before = csv_fields(row), after = csv_fields(rows[0]);
  const auto& table = run_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].derived) {
      EXPECT_TRUE(before[i].empty()) << table[i].name;
      EXPECT_FALSE(after[i].empty()) << table[i].name;
    } else {
      EXPECT_EQ(before[i], after[i]) << table[i].name;
    }
  }
}

// --- A column more ------------------------------------------------------------------------------

// A row of a log with a column more, "note", as a new member of RunRow would be.
struct NotedRow : RunRow {
  std::string note;
};

// run_table() with "note" after "seed": the one declaration a new column is.
ColumnTable<NotedRow> noted_table(bool note_is_a_timing = false) {
  ColumnTable<NotedRow> table;
  for (const auto& column : run_table()) {
    table.emplace_back(column);
    if (column.name != "seed") continue;
    BasicColumn<NotedRow> note;
    note.name = "note";
    note.kind = ColumnKind::text;
    note.timing = note_is_a_timing;
    note.to_text = [](const NotedRow& row) { return row.note; };
    note.from_text = [](const CsvFields& csv, NotedRow& row) { row.note = csv.text_or("note", "(older log)"); };
    note.to_json = [](const NotedRow& row) { return nlohmann::ordered_json(row.note); };
    note.from_json = [](const nlohmann::ordered_json& json, NotedRow& row) { row.note = json.get<std::string>(); };
    note.same = [](const NotedRow& a, const NotedRow& b) { return a.note == b.note; };
    table.push_back(note);
  }
  return table;
}

NotedRow noted_row() {
  NotedRow row;
  static_cast<RunRow&>(row) = full_row();
  row.note = "a, \"quoted\" note";
  return row;
}

TEST(RunRowTable, AColumnAddedToTheTableIsWrittenReadAndCompared) {
  const auto table = noted_table();
  const NotedRow row = noted_row();
  // The header and the fields of runs.csv.
  std::vector<std::string> names = run_columns();
  const auto seed = std::find(names.begin(), names.end(), "seed") - names.begin();
  names.insert(names.begin() + seed + 1, "note");
  EXPECT_EQ(column_names(table), names);
  const auto fields = csv_fields(row, table);
  ASSERT_EQ(fields.size(), names.size());
  EXPECT_EQ(fields[static_cast<std::size_t>(seed) + 1], row.note);
  auto without_note = fields;
  without_note.erase(without_note.begin() + seed + 1);
  EXPECT_EQ(without_note, csv_fields(static_cast<const RunRow&>(row)));
  // The keys of runs.jsonl, in order.
  const auto json = row_json(row, table);
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.push_back(key);
  names.push_back("starts");
  EXPECT_EQ(keys, names);
  EXPECT_EQ(json.at("note"), row.note);
  // Both readers, through the text of either file.
  const auto records = parse_csv(csv_line(column_names(table)) + csv_line(fields), "runs.csv");
  const NotedRow from_csv = row_from_csv(records.at(0).fields, records.at(1).fields, table);
  const NotedRow from_json = row_from_json(nlohmann::ordered_json::parse(json_text(json)), table);
  EXPECT_EQ(from_csv.note, row.note);
  EXPECT_EQ(from_json.note, row.note);
  std::string difference;
  EXPECT_TRUE(same_apart_from_timings(row, from_json, table, &difference)) << difference;
  EXPECT_FALSE(same_apart_from_timings(row, from_csv, table, &difference));
  EXPECT_EQ(difference, "starts");  // runs.csv has none
  // A log from before the column: its fallback.
  const NotedRow old = row_from_csv(run_columns(), csv_fields(static_cast<const RunRow&>(row)), table);
  EXPECT_EQ(old.note, "(older log)");
  EXPECT_EQ(old.model, row.model);
  // The comparison: a row differing in the note alone differs in "note" by this table, not by
  // run_table(), which does not know the column; as a timing it is left out.
  NotedRow other = row;
  other.note = "another note";
  EXPECT_FALSE(same_apart_from_timings(row, other, table, &difference));
  EXPECT_EQ(difference, "note");
  EXPECT_TRUE(same_apart_from_timings(static_cast<const RunRow&>(row), static_cast<const RunRow&>(other)));
  EXPECT_TRUE(same_apart_from_timings(row, other, noted_table(/*note_is_a_timing=*/true), &difference)) << difference;
}

TEST(RunRowTable, AnOutcomeColumnAddedIsEmptyInAFailedRow) {
  auto table = noted_table();
  for (auto& column : table) column.outcome = column.outcome || column.name == "note";
  NotedRow row = noted_row();
  row.status = "error";
  row.error = "failed";
  const auto names = column_names(table);
  const auto at = static_cast<std::size_t>(std::find(names.begin(), names.end(), "note") - names.begin());
  EXPECT_EQ(csv_fields(row, table).at(at), "");
  EXPECT_TRUE(row_json(row, table).at("note").is_null());
  // Not read back from a failed row: it keeps a fresh row's value.
  EXPECT_EQ(row_from_json(row_json(row, table), table).note, "");
  EXPECT_EQ(row_from_csv(names, csv_fields(row, table), table).note, "");
}

}  // namespace
