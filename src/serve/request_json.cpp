#include "serve/request_json.h"

#include <holdfast/element_ids.h>
#include <holdfast/text_parsing.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace holdfast::serve {

std::string flag_name(const std::string& key) {
  std::string name = key;
  for (char& c : name) {
    if (c == '_') c = '-';
  }
  return name;
}

std::string setting_text(const nlohmann::json& value, const std::string& key) {
  switch (value.type()) {
    case nlohmann::json::value_t::string:
      return value.get<std::string>();
    case nlohmann::json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return value.dump();  // the shortest text that reads back as the same number
    case nlohmann::json::value_t::array: {
      // A list of rows ("task": [[0, 0, -1], [1, 0, 0]]): the rows' text (join_rows), as from Python.
      const bool rows = !value.empty() && std::all_of(value.begin(), value.end(), [](const auto& row) { return row.is_array(); });
      if (rows) {
        std::vector<std::string> texts;
        for (const auto& row : value) texts.push_back(setting_text(row, key));
        return join_rows(texts);
      }
      std::string text;
      for (const auto& item : value) {
        if (item.is_array() || item.is_object() || item.is_null()) {
          throw std::invalid_argument("--" + flag_name(key) + ": a list holds numbers or texts, not " +
                                      std::string(item.type_name()));
        }
        text += (text.empty() ? "" : ",") + setting_text(item, key);
      }
      return text;
    }
    default:
      throw std::invalid_argument("--" + flag_name(key) + ": expected a number, a text, true/false or a list, not " +
                                  std::string(value.type_name()));
  }
}

api::Request to_request(const nlohmann::json& body, const std::set<std::string>& taken) {
  api::Request request;
  for (const auto& item : body.items()) {
    const std::string name = flag_name(item.key());
    if (taken.count(name) || item.value().is_null()) continue;
    if (name.empty()) throw std::invalid_argument("a setting has an empty name");
    if (request.count(name)) throw std::invalid_argument("--" + name + " is given twice (as '-' and as '_')");
    request[name] = setting_text(item.value(), item.key());
  }
  // No setting reads a file on the server: it would read any file the server may, and quote it
  // in its errors.
  if (const auto setting = setting_reading_a_file(request, api::every_setting())) {
    throw std::invalid_argument("--" + setting->name + ": over HTTP " + setting->inline_form +
                                ", not a file on the server");
  }
  return request;
}

std::vector<int> element_ids(const nlohmann::json& value, const std::string& key) {
  std::vector<int> ids;
  const auto bad = [&key](const std::string& what) {
    return std::invalid_argument("--" + key + ": '" + what + "' is not an element id (a whole number >= 0)");
  };
  // A text as the command line takes it, by the kernel's one parser of ids.
  if (value.is_string()) return parse_element_ids(value.get<std::string>(), "--" + key);
  if (!value.is_array()) throw std::invalid_argument("--" + key + ": expected a list of element ids");
  for (const auto& item : value) {
    if (item.is_number_unsigned() || item.is_number_integer()) {
      const auto id = item.get<long long>();
      if (id < 0 || id > std::numeric_limits<int>::max()) throw bad(item.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
      ids.push_back(static_cast<int>(id));
    } else if (item.is_number_float() && std::floor(item.get<double>()) == item.get<double>() &&
               item.get<double>() >= 0 && item.get<double>() <= std::numeric_limits<int>::max()) {
      ids.push_back(static_cast<int>(item.get<double>()));
    } else {
      throw bad(item.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    }
  }
  return ids;
}

std::string required_text(const nlohmann::json& body, const std::string& key) {
  const auto it = body.find(key);
  if (it == body.end() || it->is_null()) throw std::invalid_argument("the request names no " + key);
  if (!it->is_string()) throw std::invalid_argument("\"" + key + "\" must be a text");
  return it->get<std::string>();
}

std::string plain_message(const nlohmann::json::exception& error) {
  // "[json.exception.out_of_range.406] number overflow parsing '1e400'": the library's tag is
  // for its developers, the rest for the caller.
  const std::string what = error.what();
  const auto tag_end = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && tag_end != std::string::npos ? what.substr(tag_end + 2) : what;
}

nlohmann::json parse_body(const std::string& body) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(body);
  } catch (const nlohmann::json::exception& error) {  // parse_error, or out_of_range for 1e400
    throw std::invalid_argument("the request body is not JSON: " + plain_message(error));
  }
  if (!json.is_object()) throw std::invalid_argument("the request body must be a JSON object");
  return json;
}

}  // namespace holdfast::serve
