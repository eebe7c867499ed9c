#include "holdfast/solver.h"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace holdfast {

std::string take_param(ParamMap& params, const std::string& name, const std::string& fallback) {
  const auto it = params.find(name);
  if (it == params.end()) return fallback;
  std::string value = it->second;
  params.erase(it);
  return value;
}

long long parse_count_param(const std::string& name, const std::string& value) {
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || errno == ERANGE || n < 1) {
    throw std::invalid_argument(name + " must be a whole number >= 1, got '" + value + "'");
  }
  return n;
}

std::uint64_t parse_seed_param(const std::string& value) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long seed = std::strtoull(value.c_str(), &end, 10);
  if (value.empty() || value[0] == '-' || *end != '\0' || errno == ERANGE) {
    throw std::invalid_argument("the seed must be a whole number from 0 to 2^64-1, got '" + value + "'");
  }
  return seed;
}

void reject_unknown_params(const ParamMap& params, const std::string& solver) {
  if (params.empty()) return;
  std::string names;
  for (const auto& [name, value] : params) names += (names.empty() ? "" : ", ") + name;
  throw std::invalid_argument("solver '" + solver + "' does not take the setting(s): " + names);
}

}  // namespace holdfast
