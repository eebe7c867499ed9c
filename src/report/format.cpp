#include "report/format.h"

#include <fmt/core.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace holdfast::report {
namespace {

// The text of significant(value, digits) (printf's %.*g), from std::to_chars, which the standard
// defines as that printf and which is several times faster: a report of 10^5 rows writes millions.
std::string fast_significant(double value, int digits) {
  if (!std::isfinite(value)) return significant(value, digits);
  char text[48];
  const auto end = std::to_chars(text, text + sizeof text, value + 0.0, std::chars_format::general, digits).ptr;
  return std::string(text, end);
}

}  // namespace

std::string number(double value) { return fast_significant(value, 10); }
std::string number(const std::optional<double>& value) { return value ? number(*value) : ""; }
std::string short_number(double value) { return fast_significant(value, 4); }
std::string short_number(const std::optional<double>& value) { return value ? short_number(*value) : "—"; }
std::string percent(double fraction) { return fast_significant(100.0 * fraction, 3) + " %"; }

std::string plural(int count, const char* noun) { return fmt::format("{} {}{}", count, noun, count == 1 ? "" : "s"); }

std::string slug(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.';
    if (keep) {
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!out.empty() && out.back() != '-') {
      out += '-';
    }
  }
  while (!out.empty() && (out.back() == '-' || out.back() == '.')) out.pop_back();
  return out.empty() ? "x" : out;
}

std::string basename_of(const std::string& path) { return std::filesystem::path(path).filename().string(); }

}  // namespace holdfast::report
