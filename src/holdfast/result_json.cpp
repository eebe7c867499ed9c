#include "holdfast/result_json.h"

#include "holdfast/result_fields.h"
#include "holdfast/text_parsing.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace holdfast {

nlohmann::json quality_json(const Quality& quality) {
  JsonFields out;
  write_quality(out, quality);
  return out.take();
}

nlohmann::json trace_json(const std::vector<TracePoint>& trace) {
  nlohmann::json json = nlohmann::json::array();
  for (const auto& point : trace) {
    json.push_back({{"seconds", point.seconds},
                    {"evaluations", point.evaluations},
                    {"force_closure", point.force_closure},
                    {"value", point.value}});
  }
  return json;
}

nlohmann::json contact_pose_json(const Contact& contact, int dimension) {
  JsonFields out;
  write_contact_pose(out, contact, dimension);
  return out.take();
}

nlohmann::json contacts_json(const std::vector<Contact>& contacts, int dimension) {
  nlohmann::json json = nlohmann::json::array();
  for (const auto& contact : contacts) json.push_back(contact_pose_json(contact, dimension));
  return json;
}

nlohmann::json result_json(const Result& result) {
  nlohmann::json json = quality_json(result.quality);
  // No set (a search cancelled before its first evaluation, a start that never ran): no measure
  // either, rather than a quality of 0 that no set has.
  if (result.contacts.empty()) {
    for (const char* key : {"q1", "q2", "q3", "signed_q1", "force_closure"}) json[key] = nullptr;
  }
  json["elements"] = result.elements;
  json["contacts"] = contacts_json(result.contacts, result.dimension);
  json["status"] = to_string(result.status);
  if (!result.message.empty()) json["message"] = result.message;
  json["evaluations"] = result.evaluations;
  json["pruned"] = result.pruned;
  json["bound_evaluations"] = result.bound_evaluations;
  json["visited"] = result.visits;
  if (result.unevaluable > 0) json["unevaluable_sets"] = result.unevaluable;
  json["seconds"] = result.seconds;
  // A solver without starts (exhaustive) gives null, not an empty name.
  json["start"] = result.start.empty() ? nlohmann::json() : nlohmann::json(result.start);
  json["start_element"] = result.start_element >= 0 ? nlohmann::json(result.start_element) : nlohmann::json();
  json["seed"] = result.seed;
  json["trace"] = trace_json(result.trace);
  return json;
}

std::string json_key(const std::string& setting_name) {
  std::string key = setting_name;
  std::replace(key.begin(), key.end(), '-', '_');
  return key;
}

nlohmann::json setting_data_json(const SettingData& data) {
  return std::visit([](const auto& value) { return nlohmann::json(value); }, data);
}

nlohmann::json settings_json(const SettingValues& settings) {
  nlohmann::json json = nlohmann::json::object();
  for (const auto& setting : settings) json[json_key(setting.name)] = setting_data_json(setting.data);
  return json;
}

nlohmann::json limits_json(const Termination& termination) {
  nlohmann::json json = nlohmann::json::object();
  // A limit not set reads as its default (the word for none): Termination{} sets none.
  const auto& declared = Termination::declaration().settings();
  const SettingValues values = Termination::declaration().values(termination);
  for (std::size_t i = 0; i < declared.size(); ++i) {
    json[json_key(declared[i].name)] =
        values[i].data == declared[i].default_value ? nlohmann::json() : setting_data_json(values[i].data);
  }
  return json;
}

std::string json_setting_text(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_unsigned()) return std::to_string(value.get<std::uint64_t>());
  if (value.is_number_integer()) return std::to_string(value.get<std::int64_t>());
  if (value.is_number()) return format_number(value.get<double>());
  throw std::invalid_argument("expected a string, a number or a boolean, found " + json_text(value));
}

Termination limits_from_json(const nlohmann::json& json) {
  ParamMap texts;
  for (const auto& setting : Termination::declaration().settings()) {
    const nlohmann::json& value = json.at(json_key(setting.name));
    if (!value.is_null()) texts[setting.name] = json_setting_text(value);
  }
  Termination limits = Termination::declaration().parse(texts, "the limits");
  limits.validate();
  return limits;
}

nlohmann::json run_settings_json(const RunSettings& run) {
  return {{"seed", run.seed}, {"threads", run.thread_count()}};
}

nlohmann::json solve_json(const Result& result, const SettingValues& settings, const Termination& termination,
                          const RunSettings& run) {
  nlohmann::json json = result_json(result);
  json["solver"] = result.solver;
  json.update(run_settings_json(run));
  const nlohmann::json solver_settings = settings_json(settings);
  for (const auto& [key, value] : solver_settings.items()) {
    if (!json.contains(key)) json[key] = value;  // the result's own keys win; solver_settings keeps all
  }
  json["solver_settings"] = solver_settings;
  json["limits"] = limits_json(termination);
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& one : result.runs) runs.push_back(result_json(one));
  json["runs"] = runs;
  return json;
}

nlohmann::json setting_json(const Setting& setting) {
  nlohmann::json json = {{"name", setting.name},
                         {"kind", setting_kind_names().to_string(setting.kind)},
                         {"default", setting_data_json(setting.default_value)},
                         {"help", setting.help}};
  if (setting.kind == SettingKind::choice) json["choices"] = setting.choices;
  if (setting.kind == SettingKind::list) {
    json["items"] = setting.choices;
    if (!setting.other_items.empty()) json["other_items"] = setting.other_items;
  }
  if (!setting.absent.empty()) json["absent"] = setting.absent;  // the word for "not set", also the default
  if (!setting.shape_allowed.empty()) json["shape"] = setting.shape_allowed;  // a point, a file: not any list
  if (setting.minimum) json["minimum"] = setting_data_json(*setting.minimum);
  if (setting.maximum) json["maximum"] = setting_data_json(*setting.maximum);
  if (setting.condition) {
    json["only_with"] = {{"setting", setting.condition->setting}, {"values", setting.condition->values}};
  }
  return json;
}

}  // namespace holdfast
