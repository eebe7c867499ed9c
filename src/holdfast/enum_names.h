// The functions every named enum has (its table, to_string and, where its header declares it,
// <prefix>_from_string), declared and defined by macros so that a file states only the table.
#pragma once

#include "holdfast/name_table.h"

#include <string>

// Declares, in a header, what the two below define: `prefix_names()`, `to_string(Enum)` and
// `prefix_from_string(const std::string&)` (which throws std::invalid_argument).
#define HOLDFAST_DECLARE_ENUM_NAMES(Enum, prefix) \
  const NameTable<Enum>& prefix##_names();       \
  std::string to_string(Enum value);             \
  Enum prefix##_from_string(const std::string& name)

// Defines `const NameTable<Enum>& prefix_names()`, the table built from the remaining arguments
// (NameTable's: what, names, aliases), and `std::string to_string(Enum)`.
#define HOLDFAST_DEFINE_ENUM_NAMES(Enum, prefix, ...)                               \
  const NameTable<Enum>& prefix##_names() {                                         \
    static const NameTable<Enum> names(__VA_ARGS__);                                \
    return names;                                                                   \
  }                                                                                 \
  std::string to_string(Enum value) { return prefix##_names().to_string(value); }

// Defines `Enum prefix_from_string(const std::string&)`, which throws std::invalid_argument
// naming the value and every allowed name.
#define HOLDFAST_DEFINE_ENUM_PARSER(Enum, prefix) \
  Enum prefix##_from_string(const std::string& name) { return prefix##_names().from_string(name); }
