// Comma-separated values as RFC 4180 has them: a field holding a comma, a double quote or a line
// break is quoted, its quotes doubled. What the run logs and the regression tables are written in.
#pragma once

#include <string>
#include <vector>

namespace holdfast::harness {

std::string csv_field(const std::string& text);
// The fields, each through csv_field, joined by commas, ending in '\n'.
std::string csv_line(const std::vector<std::string>& fields);

struct CsvRecord {
  long line = 0;  // of the file, from 1, where the record begins
  std::vector<std::string> fields;
};

// Every record of `text`. A last record not ended by a line break is left out and `torn` set:
// it may be half of a line a crash cut off. Throws InputError(file, line) for a quote left open
// before the end (`torn`, too, when it is in the last record) or text after a closing quote.
std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& file, bool* torn = nullptr);

}  // namespace holdfast::harness
