// The JSON form of results and settings, in the library so that the command line and the
// benchmark harness write the same objects. Numbers are numbers; choices and lists are strings.
#pragma once

#include "holdfast/quality.h"
#include "holdfast/result.h"
#include "holdfast/run_settings.h"
#include "holdfast/settings.h"
#include "holdfast/termination.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace holdfast {

// The text of a JSON value (indent -1: one line). Bytes that are not UTF-8, as in a file's name,
// are replaced rather than thrown on: every JSON holdfast writes goes through here.
template <class Json>
std::string json_text(const Json& json, int indent = -1) {
  return json.dump(indent, ' ', false, Json::error_handler_t::replace);
}

// q1, q2, q3, signed_q1, force_closure; q2 and q3 null when not computed (--quality q1).
nlohmann::json quality_json(const Quality& quality);
// [{seconds, evaluations, force_closure, value}, ...]: the quality-versus-time curve.
nlohmann::json trace_json(const std::vector<TracePoint>& trace);
// {element, point, normal}: a chosen contact in model coordinates, the normal inward.
nlohmann::json contact_pose_json(const Contact& contact, int dimension);
nlohmann::json contacts_json(const std::vector<Contact>& contacts, int dimension);
// The qualities and elements, contacts, status, evaluations (exact), pruned, bound_evaluations, visited,
// seconds, start, start_element,
// seed, trace (not the runs: see solve_json). Without contacts (no set) the qualities are null.
nlohmann::json result_json(const Result& result);

// A setting's name as a JSON key: "max-subsets" -> "max_subsets".
std::string json_key(const std::string& setting_name);
nlohmann::json setting_data_json(const SettingData& data);
// {"sampling": "deterministic", "max_subsets": 2000000, ...}
nlohmann::json settings_json(const SettingValues& settings);
// {"target", "max_visited", "max_stall", "max_evaluations", "time_limit"}: null when not set.
nlohmann::json limits_json(const Termination& termination);
// limits_json's object back (every key present); throws std::invalid_argument for a bad limit.
Termination limits_from_json(const nlohmann::json& json);
// The text a setting's JSON value reads as (setting_data_json's inverse): strings as they are,
// numbers as format_number writes them.
std::string json_setting_text(const nlohmann::json& value);
// {"seed", "threads"}: threads as used (one per hardware thread for 0).
nlohmann::json run_settings_json(const RunSettings& run);

// One solve: result_json, plus solver, seed and threads, solver_settings (each also at the top
// level, as SPEC section 5 lists them), limits, and runs (one result_json per start).
nlohmann::json solve_json(const Result& result, const SettingValues& settings, const Termination& termination,
                          const RunSettings& run);

// A declared setting, for listings: name, kind, default, help, and as they apply choices,
// minimum, maximum, items, only_with.
nlohmann::json setting_json(const Setting& setting);

}  // namespace holdfast
