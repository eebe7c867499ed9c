// Warm starts: an initial set given as element ids (`--init 3,17,42`), for the solvers that take
// one (swap, anneal). The harness feeds them the best set of a neighbouring case.
#pragma once

#include <holdfast/problem.h>

#include <optional>
#include <string>
#include <vector>

namespace holdfast {

// The ids of a comma list of element ids ("3, 17,42"); empty when `text` is anything else.
std::optional<std::vector<int>> element_id_list(const std::string& text);

// `ids` checked against `problem` and sorted: exactly points() distinct candidates. Throws
// std::invalid_argument naming --init and what is wrong with the list.
std::vector<int> initial_set(const Problem& problem, std::vector<int> ids);

}  // namespace holdfast
