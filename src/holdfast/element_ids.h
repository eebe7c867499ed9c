// Element ids as people type them (--elements 3,17,42, --candidates, --init, sets files, run
// logs): one parser and one checker, so every front end refuses the same lists with the same
// words.
#pragma once

#include "holdfast/model.h"
#include "holdfast/problem.h"

#include <optional>
#include <string>
#include <vector>

namespace holdfast {

// The ids of a comma list of element ids ("3, 17,42"); empty when `text` is anything else.
std::optional<std::vector<int>> element_id_list(const std::string& text);

// Ids typed as "3,17,42" (commas or spaces), each a whole number; throws std::invalid_argument
// naming `flag`: "--elements: '3a' is not an element id (a whole number >= 0)".
std::vector<int> parse_element_ids(const std::string& text, const std::string& flag);

// Each id inside `model` (refined `refine` times, which the message mentions) and none repeated;
// throws std::invalid_argument naming `flag`.
void check_element_ids(const std::vector<int>& ids, const Model& model, int refine, const std::string& flag);

// Digits, commas and spaces: ids typed as a list rather than a file's path.
bool typed_as_list(const std::string& text);

// "1,2,3" or the path of a file of ids (separated by commas, spaces or lines; '#' comments), not
// yet checked against a model.
std::vector<int> read_element_id_text(const std::string& text, const std::string& flag);

// "1,2,3" or the path of a file of ids (separated by commas, spaces or lines; '#' comments),
// checked against `model`: what --candidates takes. Files that cannot be read or hold other
// things throw InputError naming the file and line.
std::vector<int> read_element_ids(const std::string& text, const Model& model, int refine, const std::string& flag);

// A warm start (`--init 3,17,42`): `ids` checked against `problem` and sorted, exactly
// points() distinct candidates. Throws std::invalid_argument naming --init and what is wrong.
std::vector<int> initial_set(const Problem& problem, std::vector<int> ids);

}  // namespace holdfast
