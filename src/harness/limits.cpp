#include "harness/limits.h"

#include <holdfast/text_parsing.h>

namespace holdfast::harness {

ParamMap limit_texts(const Termination& limits) {
  ParamMap texts;
  // A limit not set reads as its default (the word for none): Termination{} sets none.
  for (const auto& value : Termination::declaration().values(limits)) {
    for (const auto& setting : Termination::declaration().settings()) {
      if (setting.name == value.name && value.data != setting.default_value) texts[value.name] = value.text();
    }
  }
  return texts;
}

Termination limits_from_texts(const ParamMap& texts) {
  Termination limits = Termination::declaration().parse(texts, "the limits");
  limits.validate();
  return limits;
}

Termination limits_from_given(const GivenSettings& given, const Termination& base) {
  ParamMap texts = limit_texts(base);
  for (const auto& [name, setting] : given) {
    texts[name] = setting.text;
    parsed_at(setting.origin, [&] { return limits_from_texts(texts); });
  }
  return limits_from_texts(texts);
}

std::string limits_text(const Termination& limits) {
  const ParamMap texts = limit_texts(limits);
  std::string text;
  for (const auto& name : limit_names().names()) {
    if (const auto it = texts.find(name); it != texts.end()) text += (text.empty() ? "" : " ") + name + "=" + it->second;
  }
  return text;
}

Termination limits_from_text(const std::string& text, const Origin& origin) {
  ParamMap texts;
  for (const auto& item : split_fields(text)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || !limit_names().find(item.substr(0, eq))) {
      origin.refuse("'" + item + "' is not a limit (expected " + join_alternatives(limit_names().names()) + "=VALUE)");
    }
    texts[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return parsed_at(origin, [&] { return limits_from_texts(texts); });
}

Termination overlay(const Termination& base, const Termination& over) {
  ParamMap texts = limit_texts(base);
  for (const auto& [name, text] : limit_texts(over)) texts[name] = text;
  Termination limits = limits_from_texts(texts);
  limits.cancel = over.cancel ? over.cancel : base.cancel;
  return limits;
}

Termination without_limit(const Termination& limits, const std::string& name) {
  ParamMap texts = limit_texts(limits);
  texts.erase(name);
  Termination without = limits_from_texts(texts);
  without.cancel = limits.cancel;
  return without;
}

void validate_limits(const Termination& limits, const Origin& origin) {
  parsed_at(origin, [&] {
    limits.validate();
    return 0;
  });
}

}  // namespace holdfast::harness
