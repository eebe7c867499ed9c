// A sweep as `holdfast sweep` makes it from its flags (relative paths from the working folder),
// validated against the solver registry: what the sweep tests build their specs from.
#pragma once

#include <harness/sweep_spec.h>
#include <registry.h>

namespace holdfast::test {

inline harness::SweepSpec sweep_from_flags(const harness::SweepFlags& flags) {
  harness::SweepSpec spec;
  harness::apply_flags(spec, flags, ".", solver_registry());
  harness::validate(spec, solver_registry());
  return spec;
}

}  // namespace holdfast::test
