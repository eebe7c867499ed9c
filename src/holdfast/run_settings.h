// Settings of a run rather than of a solver: every solver takes them, every result prints them.
// They reach a solver in one way, through its factory, and the Solver base keeps them.
#pragma once

#include "holdfast/settings.h"

#include <cstdint>

namespace holdfast {

struct RunSettings {
  // Seeds every random choice. A solver that makes none is marked deterministic in the registry:
  // every seed gives it the same result.
  std::uint64_t seed = 1;
  // Threads a solver may use; 0 = one per hardware thread. Results never depend on it.
  int threads = 0;

  // seed, threads.
  static const SettingsDeclaration<RunSettings>& declaration();
  // Throws std::invalid_argument naming a bad value.
  void validate() const { declaration().validate(*this); }
  // `threads`, or the number of hardware threads when it is 0.
  int thread_count() const;
};

}  // namespace holdfast
