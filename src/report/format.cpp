#include "report/format.h"

#include <fmt/core.h>

#include <cctype>
#include <cmath>
#include <filesystem>

namespace holdfast::report {

std::string number(double value) { return significant(value, 10); }
std::string number(const std::optional<double>& value) { return value ? number(*value) : ""; }
std::string short_number(double value) { return significant(value, 4); }
std::string short_number(const std::optional<double>& value) { return value ? short_number(*value) : "—"; }
std::string percent(double fraction) { return significant(100.0 * fraction, 3) + " %"; }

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
