// Small helpers for the line-oriented text formats: numbers parsed exactly (strtod), messages
// that name the file and line.
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace holdfast {

// Splits on white space, and also on commas when `commas_separate`.
std::vector<std::string> split_fields(const std::string& text, bool commas_separate = false);
// The same into `fields`, whose strings are reused: a reader's loop over millions of lines
// allocates nothing once its lines' fields have been seen.
void split_fields(const std::string& text, std::vector<std::string>& fields, bool commas_separate = false);

// Splits a comma-separated list, each item trimmed of spaces and tabs, empty items kept (so that
// "1,,2" can be refused by name): "a, b" gives {"a", "b"}, "" gives {""}.
std::vector<std::string> split_list(const std::string& text);

// A setting given as rows (a task's wrenches: Python's [[0, 0, -1], [1, 0, 0]], a JSON or TOML
// array of arrays) is one text: each row a comma list, rows joined by kRowSeparator.
constexpr char kRowSeparator = ';';
std::string join_rows(const std::vector<std::string>& rows);

// Parses the whole of `token` as a finite decimal double / a decimal integer, or throws
// InputError(file, line).
double parse_number(const std::string& token, const std::string& file, long line, const char* what);
long long parse_integer(const std::string& token, const std::string& file, long line, const char* what);

// The shortest text that reads back as exactly `value` ("0.1", not "0.10000000000000001").
std::string format_number(double value);

// `value` to `digits` significant digits, as printf's %g ("0.0909601" for 6): what a person
// reads (results, progress lines, reports); JSON carries every digit. The same text for the same
// value on every machine: -0 written as 0, infinities as inf and -inf.
std::string significant(double value, int digits);

// Reads lines, dropping '#' comments, trailing '\r' and blank lines; counts lines from 1.
class LineReader {
 public:
  LineReader(std::istream& in, std::string file, bool strip_comments = true)
      : in_(in), file_(std::move(file)), strip_comments_(strip_comments) {}
  // Next non-blank line (comment removed); false at the end of the input.
  bool next(std::string& line);
  long line_number() const { return line_number_; }
  const std::string& file() const { return file_; }

 private:
  std::istream& in_;
  std::string file_;
  bool strip_comments_;
  long line_number_ = 0;
};

}  // namespace holdfast
