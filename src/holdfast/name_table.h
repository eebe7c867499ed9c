// One table of names per enum, read by parsing, printing and help alike, so that the list of
// allowed values is written once (as NLopt names its algorithms).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace holdfast {

// "a", "a or b", "a, b or c" (`last` = "or"), for messages and help.
std::string join_alternatives(const std::vector<std::string>& words, const std::string& last = "or");

template <typename E>
class NameTable {
 public:
  struct Name {
    E value;
    std::string name;
  };

  // `what` names the concept in messages ("sampling", "cone normalisation"). `aliases` are
  // accepted by from_string() but never printed or listed.
  NameTable(std::string what, std::vector<Name> names, std::vector<Name> aliases = {})
      : what_(std::move(what)), names_(std::move(names)), aliases_(std::move(aliases)) {}

  const std::string& what() const { return what_; }

  const std::string& to_string(E value) const {
    for (const auto& entry : names_) {
      if (entry.value == value) return entry.name;
    }
    static const std::string unknown = "unknown";  // a value missing from its table; tests prevent it
    return unknown;
  }

  std::optional<E> find(const std::string& name) const {
    for (const auto* list : {&names_, &aliases_}) {
      for (const auto& entry : *list) {
        if (entry.name == name) return entry.value;
      }
    }
    return std::nullopt;
  }

  // Throws std::invalid_argument naming the value and every allowed name.
  E from_string(const std::string& name) const {
    if (const auto value = find(name)) return *value;
    throw std::invalid_argument("unknown " + what_ + " '" + name + "' (expected " + join_alternatives(names()) + ")");
  }

  // Every printed name, in table order.
  std::vector<std::string> names() const {
    std::vector<std::string> list;
    for (const auto& entry : names_) list.push_back(entry.name);
    return list;
  }

  std::vector<E> values() const {
    std::vector<E> list;
    for (const auto& entry : names_) list.push_back(entry.value);
    return list;
  }

  // "deterministic|random|manual": the placeholder of a flag that takes one of them.
  std::string choices() const {
    std::string text;
    for (const auto& entry : names_) text += (text.empty() ? "" : "|") + entry.name;
    return text;
  }

 private:
  std::string what_;
  std::vector<Name> names_;
  std::vector<Name> aliases_;
};

}  // namespace holdfast
