// Settings declared once, in the manner of OMPL's declareParam. An Options struct declares each
// of its settings, bound to its member: the name (the command-line flag without "--"), the help,
// the kind and the allowed values. From that one declaration come the parser of a ParamMap, the
// list of the settings in effect (logs, JSON), `holdfast solvers` and the command-line flags with
// their help; the default shown anywhere is read from a default-constructed Options.
//
//   const SettingsDeclaration<MyOptions>& MyOptions::declaration() {
//     static const auto declared = SettingsDeclaration<MyOptions>()
//         .choice("sampling", &MyOptions::sampling, sampling_names(), "order of the visits")
//         .integer("max-subsets", &MyOptions::max_subsets, std::uint64_t{1}, UINT64_MAX, "refuse more");
//     return declared;
//   }
#pragma once

#include "holdfast/name_table.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace holdfast {

// Settings as typed: name (without "--") to text.
using ParamMap = std::map<std::string, std::string>;

enum class SettingKind {
  integer,  // a whole number between a minimum and a maximum
  number,   // a finite real number between a minimum and a maximum
  choice,   // one name of an enum's NameTable
  list,     // a comma list of items
  text,
  flag,     // true or false; on the command line --NAME, or --no-NAME when it is on by default
};
const NameTable<SettingKind>& setting_kind_names();  // integer, number, choice, list, text, flag

// The entries of `given` named by one of `declared`, moved out of `given`: a request holds the
// settings of several declarations (the case, the run, the limits, a solver), each parsed by its own.
struct Setting;
ParamMap take_settings(ParamMap& given, const std::vector<Setting>& declared);

// The first of `declared` whose value in `given` names a file that it would read
// (Setting::reads_file), if any.
std::optional<Setting> setting_reading_a_file(const ParamMap& given, const std::vector<Setting>& declared);

// A typed value, so that JSON prints numbers as numbers; whole numbers keep their signedness.
using SettingData = std::variant<std::int64_t, std::uint64_t, double, std::string, bool>;
// As typed on the command line: parsing the text gives the same value back.
std::string to_text(const SettingData& data);

// One setting in effect.
struct SettingValue {
  std::string name;
  SettingKind kind = SettingKind::text;
  SettingData data;

  std::string text() const { return to_text(data); }
  bool operator==(const SettingValue& other) const {
    return name == other.name && kind == other.kind && data == other.data;
  }
  bool operator!=(const SettingValue& other) const { return !(*this == other); }
};
using SettingValues = std::vector<SettingValue>;

// A setting that matters only while another one has certain values (swap's starts do not apply
// to manual sampling). Given anyway, it is refused; it is left out of the settings in effect.
struct SettingCondition {
  std::string setting;              // an earlier setting of the same declaration
  std::vector<std::string> values;  // as typed
  std::string why_not;              // ends the refusal: "which visits the --candidates list in order"
};

// What items a comma list takes: some names and, when `other` is set, anything `accepts_other`
// accepts (described by `other`, such as "element ids").
struct ListItems {
  std::vector<std::string> names;
  std::string other;
  std::function<bool(const std::string&)> accepts_other;

  bool accepts(const std::string& item) const;
};

// The declaration of one setting, apart from the struct it is bound to: what listings, help and
// messages read.
struct Setting {
  std::string name;
  std::string help;
  SettingKind kind = SettingKind::text;
  SettingData default_value;                     // of a default-constructed Options
  std::optional<SettingData> minimum, maximum;   // integers and numbers; empty = unbounded
  std::vector<std::string> choices;              // choice: every name; list: the named items
  std::string other_items;                       // list: what else an item may be
  std::optional<SettingCondition> condition;
  // An optional setting: the word typed for "not set" ("auto", "centroid", "all"), which is
  // also its default; empty for a setting that always has a value.
  std::string absent;
  // What a setting of its own shape takes, for help and messages ("x,y[,z]", "element ids").
  std::string shape_placeholder, shape_allowed;
  // The command line takes the flag more than once, its values joined as one comma list (as a
  // list is given in Python or JSON).
  bool repeatable = false;
  // A sweep may take a list of its values and run each, as it does m and mu (harness/sweep_case.h).
  bool axis = false;
  // For a setting whose value may name a file that it reads (--task FILE): true for such a value.
  // A front end that must read no file of its machine for its caller (the server) refuses those
  // values, saying what the setting takes instead: `inline_form` ("element ids (a list, or
  // \"1,2,3\")").
  std::function<bool(const std::string&)> reads_file;
  std::string inline_form;

  std::string placeholder() const;     // N, X, a|b|c, LIST, TEXT, or empty for a flag
  // On the command line: "--name", or for a flag on by default "--no-name".
  std::string flag_name() const;
  std::string usage() const;           // the flag with its placeholder: "--max-subsets N", "--no-prune"
  std::string default_text() const;    // "[default: 2000000]", or for a flag "[on by default]"
  std::string allowed() const;         // "a whole number >= 1", "deterministic, random or manual", ...
  std::string condition_text() const;  // "only with --sampling deterministic", or empty
  std::string help_text() const;       // the help, then the condition in brackets
  SettingValue default_setting() const { return {name, kind, default_value}; }
};

namespace settings_detail {
// Each throws std::invalid_argument naming the setting, the bad value and what is allowed.
[[noreturn]] void refuse(const Setting& setting, const std::string& bad);
std::int64_t parse_signed(const Setting& setting, const std::string& text, std::int64_t minimum, std::int64_t maximum);
std::uint64_t parse_unsigned(const Setting& setting, const std::string& text, std::uint64_t minimum,
                             std::uint64_t maximum);
double parse_real(const Setting& setting, const std::string& text);
bool parse_flag(const Setting& setting, const std::string& text);
std::vector<std::string> parse_list(const Setting& setting, const ListItems& items, const std::string& text);
std::string join_list(const std::vector<std::string>& items);
[[noreturn]] void refuse_unknown(const std::string& name, const std::string& owner,
                                 const std::vector<Setting>& declared);
[[noreturn]] void refuse_inapplicable(const Setting& setting, const std::string& other_value);
[[noreturn]] void declaration_error(const std::string& problem);
}  // namespace settings_detail

template <typename Options>
class SettingsDeclaration {
 public:
  // A whole number from `minimum` to `maximum`, bound to a member of any integer type.
  template <typename Int>
  SettingsDeclaration& integer(std::string name, Int Options::*member, Int minimum, Int maximum, std::string help) {
    static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>, "integer settings bind whole numbers");
    using Wide = std::conditional_t<std::is_signed_v<Int>, std::int64_t, std::uint64_t>;
    Setting setting = described(std::move(name), std::move(help), SettingKind::integer);
    setting.minimum = SettingData(static_cast<Wide>(minimum));
    if (maximum != std::numeric_limits<Int>::max()) setting.maximum = SettingData(static_cast<Wide>(maximum));
    auto assign = [member, minimum, maximum](Options& options, const Setting& declared, const std::string& text) {
      if constexpr (std::is_signed_v<Int>) {
        options.*member = static_cast<Int>(settings_detail::parse_signed(declared, text, minimum, maximum));
      } else {
        options.*member = static_cast<Int>(settings_detail::parse_unsigned(declared, text, minimum, maximum));
      }
    };
    auto check = [member, minimum, maximum](const Options& options, const Setting& declared) {
      const Int value = options.*member;
      if (value < minimum || value > maximum) settings_detail::refuse(declared, std::to_string(value));
    };
    auto read = [member](const Options& options) { return SettingData(static_cast<Wide>(options.*member)); };
    return add(std::move(setting), assign, check, read);
  }

  // A finite real number from `minimum` to `maximum` (either may be infinite: unbounded).
  SettingsDeclaration& number(std::string name, double Options::*member, double minimum, double maximum,
                              std::string help) {
    Setting setting = described(std::move(name), std::move(help), SettingKind::number);
    if (minimum > -std::numeric_limits<double>::infinity()) setting.minimum = SettingData(minimum);
    if (maximum < std::numeric_limits<double>::infinity()) setting.maximum = SettingData(maximum);
    auto assign = [member](Options& options, const Setting& declared, const std::string& text) {
      options.*member = settings_detail::parse_real(declared, text);
    };
    auto check = [member](const Options& options, const Setting& declared) {
      settings_detail::parse_real(declared, to_text(SettingData(options.*member)));
    };
    auto read = [member](const Options& options) { return SettingData(options.*member); };
    return add(std::move(setting), assign, check, read);
  }

  // One of the names of `names` (which must outlive the declaration: tables are static).
  template <typename E>
  SettingsDeclaration& choice(std::string name, E Options::*member, const NameTable<E>& names, std::string help) {
    Setting setting = described(std::move(name), std::move(help), SettingKind::choice);
    setting.choices = names.names();
    const NameTable<E>* table = &names;
    auto assign = [member, table](Options& options, const Setting& declared, const std::string& text) {
      const auto value = table->find(text);
      if (!value) settings_detail::refuse(declared, text);
      options.*member = *value;
    };
    auto check = [member, table](const Options& options, const Setting& declared) {
      const std::string& text = table->to_string(options.*member);
      if (table->find(text) != options.*member) settings_detail::refuse(declared, text);
    };
    auto read = [member, table](const Options& options) { return SettingData(table->to_string(options.*member)); };
    return add(std::move(setting), assign, check, read);
  }

  // A comma list of at least one item, each accepted by `items`.
  SettingsDeclaration& list(std::string name, std::vector<std::string> Options::*member, ListItems items,
                            std::string help) {
    Setting setting = described(std::move(name), std::move(help), SettingKind::list);
    setting.choices = items.names;
    setting.other_items = items.other;
    auto assign = [member, items](Options& options, const Setting& declared, const std::string& text) {
      options.*member = settings_detail::parse_list(declared, items, text);
    };
    auto check = [member, items](const Options& options, const Setting& declared) {
      if ((options.*member).empty()) settings_detail::refuse(declared, "");
      for (const auto& item : options.*member) {
        if (!items.accepts(item)) settings_detail::refuse(declared, item);
      }
    };
    auto read = [member](const Options& options) { return SettingData(settings_detail::join_list(options.*member)); };
    return add(std::move(setting), assign, check, read);
  }

  // An optional number: unset unless given; `absent` is the word that means unset ("auto").
  SettingsDeclaration& optional_number(std::string name, std::optional<double> Options::*member, double minimum,
                                       double maximum, std::string absent, std::string help) {
    Setting setting = described(std::move(name), std::move(help), SettingKind::number);
    if (minimum > -std::numeric_limits<double>::infinity()) setting.minimum = SettingData(minimum);
    if (maximum < std::numeric_limits<double>::infinity()) setting.maximum = SettingData(maximum);
    setting.absent = absent;
    auto assign = [member, absent](Options& options, const Setting& declared, const std::string& text) {
      if (text == absent) {
        options.*member = std::nullopt;
      } else {
        options.*member = settings_detail::parse_real(declared, text);
      }
    };
    auto check = [member](const Options& options, const Setting& declared) {
      if (options.*member) settings_detail::parse_real(declared, to_text(SettingData(*(options.*member))));
    };
    auto read = [member, absent](const Options& options) {
      return options.*member ? SettingData(*(options.*member)) : SettingData(absent);
    };
    return add(std::move(setting), assign, check, read);
  }

  // An optional whole number (a limit): unset unless given; `absent` means unset.
  template <typename Int>
  SettingsDeclaration& optional_integer(std::string name, std::optional<Int> Options::*member, Int minimum,
                                        Int maximum, std::string absent, std::string help) {
    static_assert(std::is_integral_v<Int> && std::is_signed_v<Int>, "optional integers are signed");
    Setting setting = described(std::move(name), std::move(help), SettingKind::integer);
    setting.minimum = SettingData(static_cast<std::int64_t>(minimum));
    if (maximum != std::numeric_limits<Int>::max()) setting.maximum = SettingData(static_cast<std::int64_t>(maximum));
    setting.absent = absent;
    auto assign = [member, minimum, maximum, absent](Options& options, const Setting& declared, const std::string& text) {
      if (text == absent) {
        options.*member = std::nullopt;
      } else {
        options.*member = static_cast<Int>(settings_detail::parse_signed(declared, text, minimum, maximum));
      }
    };
    auto check = [member, minimum, maximum](const Options& options, const Setting& declared) {
      if (options.*member && (*(options.*member) < minimum || *(options.*member) > maximum)) {
        settings_detail::refuse(declared, std::to_string(*(options.*member)));
      }
    };
    auto read = [member, absent](const Options& options) {
      return options.*member ? SettingData(static_cast<std::int64_t>(*(options.*member))) : SettingData(absent);
    };
    return add(std::move(setting), assign, check, read);
  }

  // A value of a shape of its own (a point, a list of ids), unset (`absent`) by default:
  // `parse` reads the text (throwing std::invalid_argument naming the setting), `print` writes
  // it back as typed.
  template <typename T>
  SettingsDeclaration& shaped(std::string name, std::optional<T> Options::*member, std::string placeholder,
                              std::string allowed, std::string absent,
                              std::function<T(const Setting&, const std::string&)> parse,
                              std::function<std::string(const T&)> print, std::string help) {
    Setting setting = described(std::move(name), std::move(help), SettingKind::list);
    setting.absent = absent;
    setting.shape_placeholder = std::move(placeholder);
    setting.shape_allowed = std::move(allowed);
    auto assign = [member, absent, parse](Options& options, const Setting& declared, const std::string& text) {
      if (text == absent) {
        options.*member = std::nullopt;
      } else {
        options.*member = parse(declared, text);
      }
    };
    auto check = [member, parse, print](const Options& options, const Setting& declared) {
      if (options.*member) parse(declared, print(*(options.*member)));
    };
    auto read = [member, absent, print](const Options& options) {
      return SettingData(options.*member ? print(*(options.*member)) : absent);
    };
    return add(std::move(setting), assign, check, read);
  }

  // On or off ("true" or "false").
  SettingsDeclaration& flag(std::string name, bool Options::*member, std::string help) {
    Setting setting = described(std::move(name), std::move(help), SettingKind::flag);
    auto assign = [member](Options& options, const Setting& declared, const std::string& text) {
      options.*member = settings_detail::parse_flag(declared, text);
    };
    auto check = [](const Options&, const Setting&) {};
    auto read = [member](const Options& options) { return SettingData(options.*member); };
    return add(std::move(setting), assign, check, read);
  }

  // Any text.
  SettingsDeclaration& text(std::string name, std::string Options::*member, std::string help) {
    Setting setting = described(std::move(name), std::move(help), SettingKind::text);
    auto assign = [member](Options& options, const Setting&, const std::string& text) { options.*member = text; };
    auto check = [](const Options&, const Setting&) {};
    auto read = [member](const Options& options) { return SettingData(options.*member); };
    return add(std::move(setting), assign, check, read);
  }

  // A setting bound through functions of its own rather than a member: `setting` describes it
  // (its default is read from Options{}), `assign` sets it from its text (throwing
  // std::invalid_argument through settings_detail::refuse), `read` gives it back. For a setting
  // added to a declaration at run time, such as a test's fake one (CaseSettings::added).
  SettingsDeclaration& custom(Setting setting, std::function<void(Options&, const Setting&, const std::string&)> assign,
                              std::function<SettingData(const Options&)> read) {
    described(setting.name, setting.help, setting.kind);  // refuses a bad or repeated name
    auto check = [assign, read](const Options& options, const Setting& declared) {
      Options scratch = options;
      assign(scratch, declared, to_text(read(options)));
    };
    return add(std::move(setting), assign, check, read);
  }

  // The setting declared last applies only while the earlier setting `other` has one of
  // `values`; `why_not` ends the message that refuses it otherwise.
  SettingsDeclaration& only_with(const std::string& other, std::vector<std::string> values, std::string why_not = "") {
    if (bound_.empty()) settings_detail::declaration_error("only_with() follows the setting it restricts");
    if (index_of(other) < 0 || index_of(other) + 1 == static_cast<int>(bound_.size())) {
      settings_detail::declaration_error("only_with(" + other + "): not an earlier setting");
    }
    bound_.back().setting.condition = SettingCondition{other, std::move(values), std::move(why_not)};
    return *this;
  }

  // The setting declared last may be given more than once on the command line (Setting::repeatable).
  SettingsDeclaration& repeatable() {
    if (bound_.empty()) settings_detail::declaration_error("repeatable() follows the setting it marks");
    bound_.back().setting.repeatable = true;
    return *this;
  }

  // The setting declared last reads a file when `names_file` holds for its value (Setting::reads_file).
  SettingsDeclaration& reads_file(std::function<bool(const std::string&)> names_file, std::string inline_form) {
    if (bound_.empty()) settings_detail::declaration_error("reads_file() follows the setting it marks");
    bound_.back().setting.reads_file = std::move(names_file);
    bound_.back().setting.inline_form = std::move(inline_form);
    return *this;
  }

  // The setting declared last may be a sweep's axis (Setting::axis): a choice, a flag or a
  // number, whose values hold no comma, so that "l1,linf" lists two.
  SettingsDeclaration& axis() {
    if (bound_.empty()) settings_detail::declaration_error("axis() follows the setting it marks");
    Setting& setting = bound_.back().setting;
    if (setting.kind == SettingKind::list || setting.kind == SettingKind::text) {
      settings_detail::declaration_error("setting '" + setting.name + "': a list or a text cannot be an axis");
    }
    setting.axis = true;
    return *this;
  }

  // Whether a setting of this name is declared (without copying the settings).
  bool declares(const std::string& name) const { return index_of(name) >= 0; }

  // In declaration order.
  std::vector<Setting> settings() const {
    std::vector<Setting> list;
    for (const auto& bound : bound_) list.push_back(bound.setting);
    return list;
  }

  // Options{} with the given settings parsed in. Throws std::invalid_argument for a name that
  // is not declared ("--x does not apply to `owner` (its settings: ...)"), a bad value, or a
  // setting whose condition the others rule out. A setting given at its default counts as not
  // given (--flip-normals false needs no --allow-open): a listing of every setting in effect,
  // such as experiment.json, parses back whatever its conditions.
  Options parse(const ParamMap& given, const std::string& owner) const {
    Options options{};
    parse_into(options, given, owner);
    return options;
  }

  // The same over `options` as they are: the settings of another declaration of the same struct
  // (a search's over a case's contact settings) parsed in already.
  void parse_into(Options& options, const ParamMap& given, const std::string& owner) const {
    for (const auto& entry : given) {
      if (index_of(entry.first) < 0) settings_detail::refuse_unknown(entry.first, owner, settings());
    }
    for (const auto& bound : bound_) {
      const auto it = given.find(bound.setting.name);
      if (it != given.end()) bound.assign(options, bound.setting, it->second);
    }
    for (const auto& bound : bound_) {
      if (given.count(bound.setting.name) && !applies(bound, options) &&
          bound.read(options) != bound.setting.default_value) {
        settings_detail::refuse_inapplicable(bound.setting, other_value(bound, options));
      }
    }
  }

  // The settings in effect, in declaration order, without those whose condition is not met:
  // parsing their texts gives the same values back.
  SettingValues values(const Options& options) const {
    SettingValues list;
    for (const auto& bound : bound_) {
      if (applies(bound, options)) list.push_back({bound.setting.name, bound.setting.kind, bound.read(options)});
    }
    return list;
  }

  // Throws std::invalid_argument naming the first setting (that applies) whose value the
  // declaration does not allow: for Options built in code rather than parsed.
  void validate(const Options& options) const {
    for (const auto& bound : bound_) {
      if (applies(bound, options)) bound.check(options, bound.setting);
    }
  }

 private:
  struct Bound {
    Setting setting;
    std::function<void(Options&, const Setting&, const std::string&)> assign;
    std::function<void(const Options&, const Setting&)> check;
    std::function<SettingData(const Options&)> read;
  };

  Setting described(std::string name, std::string help, SettingKind kind) const {
    if (name.empty() || name[0] == '-') settings_detail::declaration_error("setting names go without '--': " + name);
    if (index_of(name) >= 0) settings_detail::declaration_error("setting '" + name + "' is declared twice");
    Setting setting;
    setting.name = std::move(name);
    setting.help = std::move(help);
    setting.kind = kind;
    return setting;
  }

  template <typename Assign, typename Check, typename Read>
  SettingsDeclaration& add(Setting setting, Assign assign, Check check, Read read) {
    setting.default_value = read(Options{});
    bound_.push_back({std::move(setting), assign, check, read});
    return *this;
  }

  int index_of(const std::string& name) const {
    for (std::size_t i = 0; i < bound_.size(); ++i) {
      if (bound_[i].setting.name == name) return static_cast<int>(i);
    }
    return -1;
  }

  std::string other_value(const Bound& bound, const Options& options) const {
    return to_text(bound_[index_of(bound.setting.condition->setting)].read(options));
  }

  bool applies(const Bound& bound, const Options& options) const {
    if (!bound.setting.condition) return true;
    const auto& allowed = bound.setting.condition->values;
    const std::string value = other_value(bound, options);
    for (const auto& candidate : allowed) {
      if (candidate == value) return true;
    }
    return false;
  }

  std::vector<Bound> bound_;
};

}  // namespace holdfast
