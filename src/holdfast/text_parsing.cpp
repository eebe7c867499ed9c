#include "holdfast/text_parsing.h"

#include "holdfast/errors.h"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace holdfast {

std::vector<std::string> split_fields(const std::string& text, bool commas_separate) {
  std::vector<std::string> fields;
  split_fields(text, fields, commas_separate);
  return fields;
}

void split_fields(const std::string& text, std::vector<std::string>& fields, bool commas_separate) {
  const auto separator = [commas_separate](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || (commas_separate && c == ',');
  };
  std::size_t count = 0;
  const std::size_t size = text.size();
  for (std::size_t at = 0; at < size;) {
    if (separator(text[at])) {
      ++at;
      continue;
    }
    std::size_t end = at + 1;
    while (end < size && !separator(text[end])) ++end;
    if (count < fields.size()) {
      fields[count].assign(text, at, end - at);
    } else {
      fields.emplace_back(text, at, end - at);
    }
    ++count;
    at = end;
  }
  fields.resize(count);
}

std::string join_rows(const std::vector<std::string>& rows) {
  std::string text;
  for (const auto& row : rows) text += (text.empty() ? "" : std::string(1, kRowSeparator)) + row;
  return text;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::string::size_type begin = 0;
  for (;;) {
    const auto comma = text.find(',', begin);
    std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    items.push_back(std::move(item));
    if (comma == std::string::npos) return items;
    begin = comma + 1;
  }
}

double parse_number(const std::string& token, const std::string& file, long line, const char* what) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  // strtod also reads C's hexadecimal notation ("0x10" is 16, "0x1p3" is 8); files hold decimals.
  const bool hexadecimal = token.find_first_of("xX") != std::string::npos;
  if (end == begin || *end != '\0' || hexadecimal) {
    throw InputError(file, line, std::string("expected a number for ") + what + ", found '" + token + "'");
  }
  if (!std::isfinite(value)) {
    throw InputError(file, line, std::string(what) + " must be a finite number, found '" + token + "'");
  }
  return value;
}

long long parse_integer(const std::string& token, const std::string& file, long line, const char* what) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(begin, &end, 10);
  if (end == begin || *end != '\0') {
    throw InputError(file, line, std::string("expected an integer for ") + what + ", found '" + token + "'");
  }
  if (errno == ERANGE) throw InputError(file, line, std::string(what) + " is out of range: '" + token + "'");
  return value;
}

std::string significant(double value, int digits) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[48];
  std::snprintf(text, sizeof text, "%.*g", digits, value + 0.0);
  return text;
}

std::string format_number(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, end);
}

bool LineReader::next(std::string& line) {
  while (std::getline(in_, line)) {
    ++line_number_;
    if (strip_comments_) {
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
    }
    if (line.find_first_not_of(" \t\r\v\f") != std::string::npos) return true;
  }
  if (in_.bad()) throw InputError(file_, line_number_, "read error");
  return false;
}

}  // namespace holdfast
