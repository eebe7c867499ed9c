#include "swap/initial_set.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace holdfast {

std::optional<std::vector<int>> element_id_list(const std::string& text) {
  std::vector<int> ids;
  std::string::size_type from = 0;
  for (;;) {
    const auto comma = text.find(',', from);
    std::string item = text.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    // Nine digits at most: every id fits an int, and no model has a billion elements.
    const bool digits = !item.empty() && item.size() <= 9 &&
                        std::all_of(item.begin(), item.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!digits) return std::nullopt;
    ids.push_back(std::stoi(item));
    if (comma == std::string::npos) return ids;
    from = comma + 1;
  }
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

}  // namespace holdfast
