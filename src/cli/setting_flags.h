// Command-line flags generated from settings declarations (holdfast/settings.h): the flag, its
// placeholder, help and default all come from the declaration, never retyped here.
#pragma once

#include <holdfast/settings.h>

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace holdfast::cli {

// Adds --NAME for each of `settings` to `command`, in help group `group`; a value given lands in
// `given` under NAME as typed (the declaration parses it).
void add_setting_flags(CLI::App& command, const std::vector<Setting>& settings, const std::string& group,
                       ParamMap& given);

// One flag per distinct setting name of every registered solver, in a group "ID settings" for
// the first solver that declares it. Throws std::logic_error when two solvers declare one name
// with different kinds, or a name that is already a flag of `command`.
void add_solver_flags(CLI::App& command, ParamMap& given);

}  // namespace holdfast::cli
