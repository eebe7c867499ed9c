// The case settings of a sweep, through their declaration (CaseSettings): m, mu and the cone
// edges are a sweep's axes (lists), the candidates a model's; every other case setting (the cone
// normalisation, the measure, the kernel and any declared later) takes one value for every run,
// as a flag --NAME, a config key NAME, a key of experiment.json, and in each run's case, unless
// its declaration marks it an axis (Setting::axis: the force norm), when a list of values
// ("l1,linf", ["l1", "linf"]) runs each. Nothing here names one of them, so a new case setting,
// axis or not, is one declaration.
#pragma once

#include "harness/origin.h"

#include <holdfast/case_settings.h>
#include <holdfast/settings.h>

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace holdfast::harness {

// Those case settings, in declaration order (of the declarations in effect: a test's
// ScopedCaseDeclarations adds to them).
std::vector<Setting> sweep_case_settings();
// Their values in `settings`, every one, by name, as typed: case_from_texts reads them back.
ParamMap case_texts(const CaseSettings& settings);
// `texts` (names of sweep_case_settings()) over `base`; throws std::invalid_argument naming a
// bad one.
CaseSettings case_from_texts(const ParamMap& texts, const CaseSettings& base = {});
// The same, each given setting refused through its own origin.
CaseSettings case_from_given(const GivenSettings& given, const CaseSettings& base = {});

// An axis setting given more than one value: the sweep runs each.
struct CaseAxis {
  std::string name;
  std::vector<std::string> values;  // as typed, in the order given, each once
};
using CaseAxes = std::vector<CaseAxis>;  // in declaration order

// `given` over `settings` and `axes`: an axis setting given a comma list of more than one value
// becomes its axis (each value checked, a repeated one refused, through its origin); any other
// given setting takes its one value, and an axis of that name ends.
void apply_case_given(const GivenSettings& given, CaseSettings& settings, CaseAxes& axes);
// Every combination of the axes' values over `base`, the first axis slowest; `base` alone when
// there is no axis.
std::vector<CaseSettings> case_grid(const CaseSettings& base, const CaseAxes& axes);
// In experiment.json, over the case settings' keys: each axis its key, an array of its values.
void add_axes_json(const CaseAxes& axes, nlohmann::json& json);
// A case setting's key of experiment.json as typed: an array (an axis) as a comma list.
std::string case_json_text(const nlohmann::json& value);

// The case settings that have no column of their own in a run log: written with the solver's
// settings (ahead of them) when they differ from their defaults, so that the run log still says
// the whole case. In declaration order, as typed.
std::vector<std::pair<std::string, std::string>> case_settings_without_column(const CaseSettings& settings);
bool is_case_setting(const std::string& name);

}  // namespace holdfast::harness
