#include "parse_errors.h"

#include <algorithm>
#include <regex>
#include <vector>

namespace holdfast::cli {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Every flag of `command` as typed: "--name" and "-x".
std::vector<std::string> known_flags(const CLI::App& command) {
  std::vector<std::string> flags;
  for (const CLI::Option* option : command.get_options()) {
    for (const auto& name : option->get_lnames()) flags.push_back("--" + name);
    for (const auto& name : option->get_snames()) flags.push_back("-" + name);
  }
  return flags;
}

// The known flag nearest to `typed`: one it begins, or within a third of its length in edits.
std::optional<std::string> closest(const std::string& typed, const std::vector<std::string>& flags) {
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(2, typed.size() / 3) + 1;
  for (const auto& flag : flags) {
    const std::size_t distance = flag.rfind(typed, 0) == 0 ? 1 : edit_distance(typed, flag);
    if (distance < best_distance) {
      best_distance = distance;
      best = flag;
    }
  }
  return best;
}

// What a placeholder stands for, in words.
std::string value_kind(const std::string& placeholder) {
  if (placeholder == "N" || placeholder == "K" || placeholder == "M" || placeholder == "INT" || placeholder == "UINT") {
    return "a whole number in range";
  }
  if (placeholder == "X" || placeholder == "Q" || placeholder == "S" || placeholder == "FLOAT") return "a number";
  return "a valid value";
}

}  // namespace

std::optional<std::string> unknown_flag(const CLI::App& command, int argc, const char* const* argv, int first) {
  const std::vector<std::string> flags = known_flags(command);
  for (int i = first; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;  // the rest are positional
    const bool long_flag = word.size() > 2 && word.rfind("--", 0) == 0;
    const bool short_flag = word.size() == 2 && word[0] == '-' && std::isalpha(static_cast<unsigned char>(word[1]));
    if (!long_flag && !short_flag) continue;
    const std::string name = word.substr(0, word.find('='));
    if (std::find(flags.begin(), flags.end(), name) != flags.end()) continue;
    std::string message = "unknown option '" + name + "' for 'holdfast " + command.get_name() + "'";
    if (const auto near = long_flag ? closest(name, flags) : std::nullopt) message += " (did you mean '" + *near + "'?)";
    return message;
  }
  return std::nullopt;
}

std::string reworded(const CLI::ParseError& error, const CLI::App* command) {
  const std::string what = error.what();
  std::smatch match;
  static const std::regex conversion(R"(^Could not convert: (\S+) = (.*)$)");
  static const std::regex too_many(R"(^(\S+): At Most (\d+) required but received (\d+)$)");
  static const std::regex extras(R"(^The following arguments? (?:was|were) not expected: (.*)$)");
  static const std::regex exactly_one(R"(^Exactly 1 option from \[(.*)\] is required(?: and (\d+) were given)?$)");
  static const std::regex excludes(R"(^(\S+) excludes (\S+)$)");
  if (std::regex_match(what, match, conversion)) {
    const CLI::Option* option = command ? command->get_option_no_throw(match[1].str()) : nullptr;
    if (option != nullptr && option->get_expected_min() == 0) {
      return match[1].str() + " is a flag and takes no value, got '" + match[2].str() + "'";
    }
    const std::string kind = option != nullptr ? value_kind(option->get_type_name()) : "a valid value";
    return match[1].str() + ": '" + match[2].str() + "' is not " + kind;
  }
  if (std::regex_match(what, match, too_many)) {
    return match[1].str() + " is given " + match[3].str() + " times; give it once";
  }
  if (std::regex_match(what, match, extras)) {
    return "unexpected argument" + std::string(match[1].str().find(' ') != std::string::npos ? "s" : "") + " '" +
           match[1].str() + "'";
  }
  if (std::regex_match(what, match, exactly_one)) {
    std::string options = std::regex_replace(match[1].str(), std::regex(R"(\s*,\s*)"), " or ");
    return match[2].matched ? "give only one of " + options : "give one of " + options;
  }
  if (std::regex_match(what, match, excludes)) return match[1].str() + " and " + match[2].str() + " cannot be used together";
  return what;
}

}  // namespace holdfast::cli
