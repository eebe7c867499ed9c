// Sweep configs: TOML files (read with toml++), one sweep each. The schema is documented in
// bench/configs/README.md; every field is checked, and one that is unknown, of the wrong type or
// out of range is refused with the file, its line and the field's name.
#pragma once

#include "harness/sweep_spec.h"

#include <string>

namespace holdfast::harness {

// Throws InputError(path, line, "field: problem") for a config that is not valid TOML, has a
// field that is unknown, mistyped or out of range, or names a model file that does not exist.
// Settings and limits are checked against the solvers by validate() (sweep_spec.h).
SweepSpec read_sweep_config(const std::string& path, const SolverList& solvers);

}  // namespace holdfast::harness
