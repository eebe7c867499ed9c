// Request bodies are JSON objects keyed by the command line's flag names ("max-visited", or
// "max_visited" as Python spells it); the library takes a map of texts as typed on the command
// line (api::Request). This is the one place that converts: numbers as JSON prints them,
// booleans "true"/"false", arrays of ids "1,2,3"; null means "not given".
#pragma once

#include <api/requests.h>

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

namespace holdfast::serve {

// "max_visited" -> "max-visited".
std::string flag_name(const std::string& key);

// The settings of `body`, without the keys in `taken` (the model, the set: what the route reads
// itself). Throws std::invalid_argument for a value that is not a number, a text, a boolean or
// an array of those, or for a setting given twice ("max-visited" and "max_visited").
api::Request to_request(const nlohmann::json& body, const std::set<std::string>& taken);

// Element ids: an array of whole numbers, or a text "3,17,42" (commas or spaces). Throws
// std::invalid_argument naming `key` otherwise.
std::vector<int> element_ids(const nlohmann::json& value, const std::string& key);

// The text of a JSON value as the command line would take it.
std::string setting_text(const nlohmann::json& value, const std::string& key);

// A required text member ("model"). Throws std::invalid_argument when missing or not a text.
std::string required_text(const nlohmann::json& body, const std::string& key);

// A JSON library error's message without the library's tag ("[json.exception.parse_error.101] ").
std::string plain_message(const nlohmann::json::exception& error);

// The body as a JSON object. Throws std::invalid_argument when it is not one.
nlohmann::json parse_body(const std::string& body);

}  // namespace holdfast::serve
