#include "batch_evaluate.h"

#include "interrupt.h"
#include "output.h"

#include <holdfast/contact.h>
#include <holdfast/errors.h>
#include <holdfast/parallel.h>
#include <holdfast/quality.h>
#include <holdfast/result_json.h>
#include <holdfast/text_parsing.h>
#include <holdfast/wrench.h>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <exception>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace holdfast::cli {
namespace {

struct SetLine {
  long line = 0;
  std::vector<int> ids;       // a set of elements, or
  std::string contacts_file;  // a contacts file, as written in the sets file
  std::vector<Contact> contacts;
};

bool is_id_list(const std::string& text) {
  return std::all_of(text.begin(), text.end(),
                     [](unsigned char c) { return std::isdigit(c) || c == ',' || c == ' ' || c == '\t'; });
}

std::vector<SetLine> read_sets(const std::string& path, const Model& model) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw InputError::cannot_open(path, "is a folder, not a sets file");
  std::ifstream in(path);
  if (!in) throw InputError::cannot_open(path, "cannot open the sets file");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  LineReader reader(in, path);
  std::vector<SetLine> sets;
  std::string line;
  while (reader.next(line)) {
    SetLine set;
    set.line = reader.line_number();
    const auto where = [&](const std::string& problem) { return InputError(path, set.line, problem); };
    if (is_id_list(line)) {
      std::string squeezed;
      for (char c : line) {
        if (c != ' ' && c != '\t') squeezed += c;
      }
      if (squeezed.front() == ',' || squeezed.back() == ',' || squeezed.find(",,") != std::string::npos) {
        throw where("an element id is missing in '" + line + "'");
      }
      std::vector<bool> seen(model.element_count(), false);
      for (const auto& field : split_fields(line, /*commas_separate=*/true)) {
        const long long id = parse_integer(field, path, set.line, "an element id");
        if (id < 0 || id >= model.element_count()) {
          throw where(fmt::format("element {} is out of range: the model has {} elements (ids 0 to {})", field,
                                  model.element_count(), model.element_count() - 1));
        }
        if (seen[id]) throw where("element " + field + " is repeated");
        seen[id] = true;
        set.ids.push_back(static_cast<int>(id));
      }
    } else {
      set.contacts_file = line;
      const std::filesystem::path file = std::filesystem::path(line).is_absolute() ? std::filesystem::path(line)
                                                                                   : folder / line;
      if (!std::filesystem::exists(file, ignored)) {
        throw where("'" + line + "' is neither element ids nor an existing contacts file");
      }
      std::vector<long> lines;
      set.contacts = read_contacts(file.string(), model.dimension(), &lines);
      check_contacts_on_surface(model, set.contacts, file.string(), lines);
    }
    sets.push_back(std::move(set));
  }
  if (sets.empty()) throw InputError(path, 0, "no sets in the file");
  return sets;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The rows are written in pieces of about this many bytes.
constexpr std::size_t kRowBatchBytes = 1 << 16;

}  // namespace

int evaluate_sets_command(const EvaluateOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.elements.empty() || !options.contacts.empty()) {
    throw std::invalid_argument("--sets evaluates the sets of its file: give it without --elements or --contacts");
  }
  if (!options.contacts_out.empty() || options.verify) {
    throw std::invalid_argument("--sets writes one row per set: --contacts-out and --verify take a single set");
  }
  // From here on, so that a signal while the model or the sets are read stops before the first set.
  InterruptGuard guard;
  // One table of the centre contacts of the elements the id sets use serves them all.
  const api::EvaluationCase evaluation = api::evaluation_case(load_refined_model(options.model), options.case_settings);
  const Model& model = *evaluation.source.model;
  const ContactSettings& settings = evaluation.contact;
  const TorqueFrame& frame = evaluation.frame;
  const Kernel kernel = evaluation.settings.kernel;
  const std::vector<SetLine> sets = read_sets(options.sets, model);
  std::vector<std::vector<int>> id_sets;
  for (const SetLine& set : sets) {
    if (set.contacts_file.empty()) id_sets.push_back(set.ids);
  }
  const auto table = evaluation.element_table(id_sets);
  const Evaluator elements(table, kernel);
  const QualityParts parts = evaluation.settings.quality;
  // Q2 and Q3 not computed (--quality q1) are empty fields, never 0.
  auto volume_field = [](const Quality& quality, double value) {
    return quality.volume_computed ? fmt::format("{:.17g}", value) : std::string();
  };
  // The task columns only with a task: without one the table is as before.
  const bool tasked = table->tasks().cols() > 0;
  auto row_text = [&](std::size_t i, const Quality& quality) {
    const SetLine& set = sets[i];
    const std::size_t count = set.contacts_file.empty() ? set.ids.size() : set.contacts.size();
    if (options.model.json) {
      nlohmann::json row = quality_json(quality);
      row["set"] = i + 1;
      row["line"] = set.line;
      row["elements"] = set.contacts_file.empty() ? nlohmann::json(set.ids) : nlohmann::json();
      row["contacts_file"] = set.contacts_file.empty() ? nlohmann::json() : nlohmann::json(set.contacts_file);
      row["contact_count"] = count;
      return json_text(row) + '\n';
    }
    std::string ids;
    for (int id : set.ids) ids += (ids.empty() ? "" : " ") + std::to_string(id);
    std::string row = fmt::format("{},{},{},{},{},{},{},{},{},{}", i + 1, set.line, ids, csv_field(set.contacts_file),
                                  count, fmt::format("{:.17g}", quality.q1), volume_field(quality, quality.q2),
                                  volume_field(quality, quality.q3), fmt::format("{:.17g}", quality.signed_q1),
                                  quality.force_closure ? "true" : "false");
    if (tasked) row += fmt::format(",{:.17g},{}", quality.task_factor.value_or(0.0), quality.task_wrench);
    return row + '\n';
  };

  // Every set on every core (each writes only its own quality). The rows go out together at the
  // end, so that a set the kernel refuses (named by its line) leaves no partial table; a signal
  // stops the evaluation at the sets under way, and the rows of those before the first one missing
  // are written.
  const std::atomic<bool>& interrupted = *InterruptGuard::flag();
  std::vector<Quality> qualities(sets.size());
  std::vector<char> ready(sets.size(), 0);  // each set's own flag; parallel_for's join orders them
  std::exception_ptr evaluation_error;
  try {
    parallel_for(sets.size(), thread_count(0), [&](std::size_t i) {
      if (interrupted.load()) return;
      const SetLine& set = sets[i];
      try {
        if (set.contacts_file.empty()) {
          qualities[i] = elements.evaluate(set.ids, parts);
        } else {
          const Evaluator own(std::make_shared<const WrenchTable>(set.contacts, model.dimension(), settings, frame),
                              kernel);
          std::vector<int> all(set.contacts.size());
          for (std::size_t c = 0; c < all.size(); ++c) all[c] = static_cast<int>(c);
          qualities[i] = own.evaluate(all, parts);
        }
      } catch (const std::invalid_argument& error) {  // input the kernel refuses: which set it was
        throw InputError(options.sets, set.line, error.what());
      }
      ready[i] = 1;
    });
  } catch (...) {
    evaluation_error = std::current_exception();
  }
  const int interrupted_status = InterruptGuard::exit_status();
  if (evaluation_error && interrupted_status == 0) std::rethrow_exception(evaluation_error);
  std::size_t written = 0;
  std::string rows;
  if (!options.model.json) {
    rows = std::string("set,line,elements,contacts_file,contact_count,q1,q2,q3,signed_q1,force_closure") +
           (tasked ? ",task_factor,task_wrench\n" : "\n");
  }
  for (; written < sets.size() && ready[written]; ++written) {
    rows += row_text(written, qualities[written]);
    if (rows.size() >= kRowBatchBytes) {
      out << rows;
      rows.clear();
    }
  }
  out << rows << std::flush;
  if (interrupted_status != 0 && written < sets.size()) {
    err << fmt::format("holdfast: evaluate interrupted by {}: {} of {} sets evaluated, their rows written; the other "
                       "{} were not written\n",
                       InterruptGuard::signal_name(), written, sets.size(), sets.size() - written);
  } else if (interrupted_status != 0) {
    err << fmt::format("holdfast: evaluate interrupted by {}: all {} sets had been evaluated, their rows written\n",
                       InterruptGuard::signal_name(), sets.size());
  }
  return interrupted_status;
}

}  // namespace holdfast::cli
