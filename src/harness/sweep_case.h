// The case settings of a sweep, through their declaration (CaseSettings): m, mu and the cone
// edges are a sweep's axes (lists), the candidates a model's; every other case setting (the cone
// normalisation, the measure, the kernel and any declared later) takes one value for every run,
// as a flag --NAME, a config key NAME, a key of experiment.json, and in each run's case. Nothing
// here names one of them, so a new case setting is one declaration.
#pragma once

#include "harness/origin.h"

#include <holdfast/case_settings.h>
#include <holdfast/settings.h>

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

// The case settings that have no column of their own in a run log: written with the solver's
// settings (ahead of them) when they differ from their defaults, so that the run log still says
// the whole case. In declaration order, as typed.
std::vector<std::pair<std::string, std::string>> case_settings_without_column(const CaseSettings& settings);
bool is_case_setting(const std::string& name);

}  // namespace holdfast::harness
