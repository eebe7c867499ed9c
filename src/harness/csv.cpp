#include "harness/csv.h"

#include <holdfast/errors.h>

namespace holdfast::harness {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + csv_field(fields[i]);
  return line + '\n';
}

std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& file, bool* torn) {
  if (torn) *torn = false;
  std::vector<CsvRecord> records;
  CsvRecord record;
  std::string field;
  long line = 1;
  record.line = 1;
  std::size_t i = 0;
  bool quoted_field = false;  // the current field was quoted (so it is a field even when empty)
  const auto end_field = [&] {
    record.fields.push_back(std::move(field));
    field.clear();
    quoted_field = false;
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '"' && field.empty() && !quoted_field) {
      const long opened = line;
      ++i;
      for (;;) {
        if (i >= text.size()) {
          if (torn) *torn = true;
          throw InputError(file, opened, "a quoted field is not closed");
        }
        if (text[i] == '"') {
          if (i + 1 < text.size() && text[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        if (text[i] == '\n') ++line;
        field += text[i++];
      }
      quoted_field = true;
      if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
        throw InputError(file, line, "text after a closing quote");
      }
      continue;
    }
    if (c == ',') {
      end_field();
      ++i;
      continue;
    }
    if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      ++i;
      continue;
    }
    if (c == '\n') {
      end_field();
      records.push_back(std::move(record));
      record = CsvRecord{};
      ++line;
      record.line = line;
      ++i;
      continue;
    }
    field += c;
    ++i;
  }
  if (!field.empty() || quoted_field || !record.fields.empty()) {
    if (torn) *torn = true;  // no line break at the end: possibly cut off
  }
  return records;
}

}  // namespace holdfast::harness
