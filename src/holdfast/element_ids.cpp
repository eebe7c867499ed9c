#include "holdfast/element_ids.h"

#include "holdfast/errors.h"
#include "holdfast/text_parsing.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace holdfast {
bool typed_as_list(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) || c == ',' || c == ' '; });
}

std::optional<std::vector<int>> element_id_list(const std::string& text) {
  std::vector<int> ids;
  for (const std::string& item : split_list(text)) {
    // Nine digits at most: every id fits an int, and no model has a billion elements.
    const bool digits = !item.empty() && item.size() <= 9 &&
                        std::all_of(item.begin(), item.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!digits) return std::nullopt;
    ids.push_back(std::stoi(item));
  }
  return ids;
}

std::vector<int> initial_set(const Problem& problem, std::vector<int> ids) {
  const auto listed = [&] { return std::to_string(ids.size()) + (ids.size() == 1 ? " element" : " elements"); };
  if (static_cast<int>(ids.size()) != problem.points()) {
    throw std::invalid_argument("--init lists " + listed() + ", but --points is " + std::to_string(problem.points()));
  }
  const int n = problem.model().element_count();
  const auto& candidates = problem.candidates();
  for (int id : ids) {
    if (id >= n) {
      throw std::invalid_argument("--init: element " + std::to_string(id) + " is out of range (the model has " +
                                  std::to_string(n) + " elements, ids 0 to " + std::to_string(n - 1) + ")");
    }
    if (std::find(candidates.begin(), candidates.end(), id) == candidates.end()) {
      throw std::invalid_argument("--init: element " + std::to_string(id) + " is not among the --candidates");
    }
  }
  std::sort(ids.begin(), ids.end());
  const auto repeated = std::adjacent_find(ids.begin(), ids.end());
  if (repeated != ids.end()) {
    throw std::invalid_argument("--init: element " + std::to_string(*repeated) + " is listed twice");
  }
  return ids;
}

// Element ids typed as "3,17,42" (commas or spaces), each checked to be a whole number.
std::vector<int> parse_element_ids(const std::string& text, const std::string& flag) {
  // "0,,1" or "0,1,": a missing id is a typo, not a separator to skip.
  std::string squeezed;
  for (char c : text) {
    if (c != ' ') squeezed += c;
  }
  if (!squeezed.empty() &&
      (squeezed.front() == ',' || squeezed.back() == ',' || squeezed.find(",,") != std::string::npos)) {
    throw std::invalid_argument(flag + ": an element id is missing in '" + text + "'");
  }
  std::vector<int> ids;
  for (const auto& field : split_fields(text, /*commas_separate=*/true)) {
    const bool digits = std::all_of(field.begin(), field.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!digits || field.size() > 9) {
      throw std::invalid_argument(flag + ": '" + field + "' is not an element id (a whole number >= 0)");
    }
    ids.push_back(std::stoi(field));
  }
  if (ids.empty()) throw std::invalid_argument(flag + ": no element ids given");
  return ids;
}

void check_element_ids(const std::vector<int>& ids, const Model& model, int refine, const std::string& flag) {
  std::vector<bool> seen(model.element_count(), false);
  for (int id : ids) {
    if (id < 0 || id >= model.element_count()) {
      throw std::invalid_argument(flag + ": element " + std::to_string(id) + " is out of range: the model" +
                                  (refine > 0 ? " refined " + (refine == 1 ? std::string("1 time") : std::to_string(refine) + " times") : "") + " has " +
                                  std::to_string(model.element_count()) + " elements (ids 0 to " +
                                  std::to_string(model.element_count() - 1) + ")");
    }
    if (seen[id]) throw std::invalid_argument(flag + ": element " + std::to_string(id) + " is repeated");
    seen[id] = true;
  }
}

std::vector<int> read_element_id_text(const std::string& text, const std::string& flag) {
  std::vector<int> ids;
  if (typed_as_list(text)) {
    ids = parse_element_ids(text, flag);
  } else {
    std::error_code ignored;
    if (std::filesystem::is_directory(text, ignored)) throw InputError::cannot_open(text, "is a folder, not a " + flag.substr(2) + " file");
    std::ifstream in(text);
    if (!in) throw InputError::cannot_open(text, "cannot open the " + flag.substr(2) + " file (" + flag + " takes ids like 1,2,3 or a file)");
    LineReader reader(in, text);
    std::string line;
    while (reader.next(line)) {
      for (const auto& field : split_fields(line, /*commas_separate=*/true)) {
        const long long id = parse_integer(field, text, reader.line_number(), "an element id");
        if (id < 0 || id > 1'000'000'000) throw InputError(text, reader.line_number(), "'" + field + "' is not an element id");
        ids.push_back(static_cast<int>(id));
      }
    }
    if (ids.empty()) throw InputError(text, 0, "no element ids found");
  }
  return ids;
}

std::vector<int> read_element_ids(const std::string& text, const Model& model, int refine, const std::string& flag) {
  const std::vector<int> ids = read_element_id_text(text, flag);
  check_element_ids(ids, model, refine, typed_as_list(text) ? flag : flag + " file " + text);
  return ids;
}

}  // namespace holdfast
