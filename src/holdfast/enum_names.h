// The definitions every named enum has (its table, to_string and, where its header declares it,
// <prefix>_from_string), written by one macro each so that a .cpp states only the table.
#pragma once

#include "holdfast/name_table.h"

#include <string>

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
