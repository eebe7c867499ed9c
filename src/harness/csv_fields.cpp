// The fields of a record of runs.csv by column name, read as the run table's columns need them,
// and the column types the README lists (run_columns.h).
#include "harness/run_columns.h"

#include <holdfast/text_parsing.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace holdfast::harness {

CsvFields::CsvFields(const std::vector<std::string>& header, const std::vector<std::string>& fields) : fields_(fields) {
  for (std::size_t i = 0; i < header.size(); ++i) index_[header[i]] = i;
}

bool CsvFields::has(const std::string& name) const { return index_.count(name) && index_.at(name) < fields_.size(); }

const std::string& CsvFields::text(const std::string& name) const {
  if (!has(name)) throw std::invalid_argument("no column '" + name + "'");
  return fields_[index_.at(name)];
}

std::string CsvFields::text_or(const std::string& name, const std::string& fallback) const {
  return has(name) ? text(name) : fallback;
}

long long CsvFields::integer(const std::string& name) const {
  const std::string& value = text(name);
  long long number = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (value.empty() || error != std::errc() || end != value.data() + value.size()) {
    throw std::invalid_argument("column " + name + ": '" + value + "' is not a whole number");
  }
  return number;
}

std::uint64_t CsvFields::unsigned_integer(const std::string& name) const {
  const std::string& value = text(name);
  std::uint64_t number = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (value.empty() || error != std::errc() || end != value.data() + value.size()) {
    throw std::invalid_argument("column " + name + ": '" + value + "' is not a whole number >= 0");
  }
  return number;
}

double CsvFields::number(const std::string& name) const {
  const std::string& value = text(name);
  char* end = nullptr;
  const double number = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size()) {
    throw std::invalid_argument("column " + name + ": '" + value + "' is not a number");
  }
  return number;
}

std::optional<double> CsvFields::optional_number(const std::string& name) const {
  if (!has(name) || text(name).empty()) return std::nullopt;
  return number(name);
}

bool CsvFields::flag(const std::string& name) const {
  const std::string& value = text(name);
  if (value == "true") return true;
  if (value == "false") return false;
  throw std::invalid_argument("column " + name + ": '" + value + "' is not true or false");
}

std::string column_type(ColumnKind kind) {
  switch (kind) {
    case ColumnKind::text: return "text";
    case ColumnKind::integer: return "integer";
    case ColumnKind::number: return "number";
    case ColumnKind::flag: return "boolean";
    case ColumnKind::ids: return "CSV ids / JSONL list";
    case ColumnKind::settings:
    case ColumnKind::limits: return "CSV text / JSONL object";
  }
  return "";
}

}  // namespace holdfast::harness
