// A sweep's limits, read, written and combined through the limit table
// (Termination::declaration()): nothing here names a limit, so a new limit is one declaration.
#pragma once

#include "harness/origin.h"

#include <holdfast/settings.h>
#include <holdfast/termination.h>

#include <string>

namespace holdfast::harness {

// The limits set, by name (the flag without "--"), as typed: limits_from_texts reads them back.
ParamMap limit_texts(const Termination& limits);
// Throws std::invalid_argument naming a bad or unknown limit.
Termination limits_from_texts(const ParamMap& texts);
// Limits given one by one (a config's [limits], the flags) over `base`: a bad one is refused
// through its own origin.
Termination limits_from_given(const GivenSettings& given, const Termination& base = {});

// "max-visited=300 time-limit=5" (the limits set, in the order of Limit), and back.
std::string limits_text(const Termination& limits);
Termination limits_from_text(const std::string& text, const Origin& origin);
// `over`'s limits where set, else `base`'s.
Termination overlay(const Termination& base, const Termination& over);
// `limits` without the limit named `name`.
Termination without_limit(const Termination& limits, const std::string& name);
// Throws through `origin` when a limit is out of range.
void validate_limits(const Termination& limits, const Origin& origin);

}  // namespace holdfast::harness
