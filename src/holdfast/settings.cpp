#include "holdfast/settings.h"

#include "holdfast/text_parsing.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace holdfast {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

// The whole of `text` as an integer of type T; empty when it is not one or does not fit.
template <typename T>
std::optional<T> whole_number(const std::string& text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) return std::nullopt;
  return value;
}

std::string flags(const std::vector<Setting>& settings) {
  std::vector<std::string> names;
  for (const auto& setting : settings) names.push_back("--" + setting.name);
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

const NameTable<SettingKind>& setting_kind_names() {
  static const NameTable<SettingKind> names("setting kind", {{SettingKind::integer, "integer"},
                                                             {SettingKind::number, "number"},
                                                             {SettingKind::choice, "choice"},
                                                             {SettingKind::list, "list"},
                                                             {SettingKind::text, "text"},
                                                             {SettingKind::flag, "flag"}});
  return names;
}

std::string to_text(const SettingData& data) {
  struct Visitor {
    std::string operator()(std::int64_t value) const { return std::to_string(value); }
    std::string operator()(std::uint64_t value) const { return std::to_string(value); }
    std::string operator()(double value) const { return format_number(value); }
    std::string operator()(const std::string& value) const { return value; }
    std::string operator()(bool value) const { return value ? "true" : "false"; }
  };
  return std::visit(Visitor{}, data);
}

ParamMap take_settings(ParamMap& given, const std::vector<Setting>& declared) {
  ParamMap taken;
  for (const auto& setting : declared) {
    const auto it = given.find(setting.name);
    if (it == given.end()) continue;
    taken.insert(*it);
    given.erase(it);
  }
  return taken;
}

std::optional<Setting> setting_reading_a_file(const ParamMap& given, const std::vector<Setting>& declared) {
  for (const auto& setting : declared) {
    const auto it = given.find(setting.name);
    if (setting.reads_file && it != given.end() && it->second != setting.absent && setting.reads_file(it->second)) {
      return setting;
    }
  }
  return std::nullopt;
}

bool ListItems::accepts(const std::string& item) const {
  for (const auto& name : names) {
    if (name == item) return true;
  }
  return accepts_other && accepts_other(item);
}

std::string Setting::placeholder() const {
  if (!shape_placeholder.empty()) return absent.empty() ? shape_placeholder : absent + "|" + shape_placeholder;
  if (!absent.empty()) {
    if (kind == SettingKind::integer) return absent + "|N";
    if (kind == SettingKind::number) return absent + "|X";
  }
  switch (kind) {
    case SettingKind::integer: return "N";
    case SettingKind::number: return "X";
    case SettingKind::choice: {
      std::string text;
      for (const auto& choice : choices) text += (text.empty() ? "" : "|") + choice;
      return text;
    }
    case SettingKind::list: return "LIST";
    case SettingKind::text: return "TEXT";
    case SettingKind::flag: return "";
  }
  return "TEXT";
}

std::string Setting::flag_name() const {
  const bool on_by_default = kind == SettingKind::flag && std::get<bool>(default_value);
  return (on_by_default ? "--no-" : "--") + name;
}

std::string Setting::usage() const {
  const std::string value = placeholder();
  return flag_name() + (value.empty() ? "" : " " + value);
}

std::string Setting::default_text() const {
  if (kind == SettingKind::flag) return std::get<bool>(default_value) ? "[on by default]" : "[off by default]";
  return "[default: " + to_text(default_value) + "]";
}

std::string Setting::allowed() const {
  if (!shape_allowed.empty()) return absent.empty() ? shape_allowed : absent + " or " + shape_allowed;
  const auto range = [this](const std::string& what) {
    if (minimum && maximum) return what + " from " + to_text(*minimum) + " to " + to_text(*maximum);
    if (minimum) return what + " >= " + to_text(*minimum);
    if (maximum) return what + " <= " + to_text(*maximum);
    return what;
  };
  switch (kind) {
    case SettingKind::integer: return (absent.empty() ? "" : absent + " or ") + range("a whole number");
    case SettingKind::number: return (absent.empty() ? "" : absent + " or ") + range("a finite number");
    case SettingKind::choice: return join_alternatives(choices);
    case SettingKind::flag: return "true or false";
    case SettingKind::list: {
      std::vector<std::string> items = choices;
      if (!other_items.empty()) items.push_back(other_items);
      return "a comma list of " + join_alternatives(items);
    }
    case SettingKind::text: return "any text";
  }
  return "any text";
}

std::string Setting::condition_text() const {
  if (!condition) return "";
  return "only with --" + condition->setting + " " + join_alternatives(condition->values);
}

std::string Setting::help_text() const {
  return condition ? help + " (" + condition_text() + ")" : help;
}

namespace settings_detail {

void refuse(const Setting& setting, const std::string& bad) {
  throw std::invalid_argument("--" + setting.name + ": '" + bad + "' is not valid (expected " + setting.allowed() + ")");
}

bool parse_flag(const Setting& setting, const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  refuse(setting, text);
}

std::int64_t parse_signed(const Setting& setting, const std::string& text, std::int64_t minimum,
                          std::int64_t maximum) {
  const auto value = whole_number<std::int64_t>(text);
  if (!value || *value < minimum || *value > maximum) refuse(setting, text);
  return *value;
}

std::uint64_t parse_unsigned(const Setting& setting, const std::string& text, std::uint64_t minimum,
                             std::uint64_t maximum) {
  const auto value = whole_number<std::uint64_t>(text);
  if (!value || *value < minimum || *value > maximum) refuse(setting, text);
  return *value;
}

double parse_real(const Setting& setting, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  // strtod reads hexadecimal ("0x10" as 16): numbers here are decimal, as everywhere in holdfast.
  const bool hexadecimal = text.find_first_of("xX") != std::string::npos;
  const bool whole_text = end != begin && *end == '\0' && !std::isspace(static_cast<unsigned char>(text[0])) &&
                          !hexadecimal;
  const bool in_range = (!setting.minimum || value >= std::get<double>(*setting.minimum)) &&
                        (!setting.maximum || value <= std::get<double>(*setting.maximum));
  if (!whole_text || !std::isfinite(value) || !in_range) refuse(setting, text);
  return value;
}

std::vector<std::string> parse_list(const Setting& setting, const ListItems& items, const std::string& text) {
  std::vector<std::string> list;
  std::string::size_type from = 0;
  for (;;) {
    const auto comma = text.find(',', from);
    const std::string item = trimmed(text.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (!items.accepts(item)) refuse(setting, item);
    list.push_back(item);
    if (comma == std::string::npos) return list;
    from = comma + 1;
  }
}

std::string join_list(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ",") + item;
  return text;
}

void refuse_unknown(const std::string& name, const std::string& owner, const std::vector<Setting>& declared) {
  const std::string its = declared.empty() ? "it has no settings" : "its settings: " + flags(declared);
  throw std::invalid_argument("--" + name + " does not apply to " + owner + " (" + its + ")");
}

void refuse_inapplicable(const Setting& setting, const std::string& other_value) {
  const SettingCondition& condition = *setting.condition;
  throw std::invalid_argument("--" + setting.name + " does not apply to --" + condition.setting + " " + other_value +
                              (condition.why_not.empty() ? "" : ", " + condition.why_not));
}

void declaration_error(const std::string& problem) {
  // A programming error in a declaration, met the first time it is built (every test builds them).
  throw std::logic_error("settings declaration: " + problem);
}

}  // namespace settings_detail
}  // namespace holdfast
