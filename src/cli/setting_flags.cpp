#include "setting_flags.h"

#include <registry.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace holdfast::cli {
namespace {

CLI::Option* add_setting_flag(CLI::App& command, const Setting& setting, const std::string& help, ParamMap& given) {
  const std::string name = setting.name;
  // An on/off setting is a bare flag that turns it from its default: --NAME, or --no-NAME.
  if (setting.kind == SettingKind::flag) {
    const std::string flag = setting.flag_name();
    if (command.get_option_no_throw(flag) != nullptr) {
      throw std::logic_error("setting " + name + " is already a flag of '" + command.get_name() + "'");
    }
    const std::string value = std::get<bool>(setting.default_value) ? "false" : "true";
    return command.add_flag_callback(flag, [&given, name, value] { given[name] = value; }, help);
  }
  const std::string flag = "--" + setting.name;
  if (command.get_option_no_throw(flag) != nullptr) {
    throw std::logic_error("setting " + setting.name + " is already a flag of '" + command.get_name() + "'");
  }
  if (setting.repeatable) {
    // Each occurrence adds to one comma list, as a list is given in Python or JSON.
    return command
        .add_option_function<std::vector<std::string>>(
            flag,
            [&given, name](const std::vector<std::string>& texts) {
              std::string joined;
              for (const auto& text : texts) joined += (joined.empty() ? "" : ",") + text;
              given[name] = joined;
            },
            help)
        ->type_name(setting.placeholder())
        ->default_str(setting.default_setting().text())
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  }
  return command
      .add_option_function<std::string>(
          flag, [&given, name](const std::string& text) { given[name] = text; }, help)
      ->type_name(setting.placeholder())
      ->default_str(setting.default_setting().text());
}

}  // namespace

void add_setting_flags(CLI::App& command, const std::vector<Setting>& settings, const std::string& group,
                       ParamMap& given) {
  for (const auto& setting : settings) add_setting_flag(command, setting, setting.help_text(), given)->group(group);
}

void add_solver_flags(CLI::App& command, ParamMap& given) {
  struct Flag {
    Setting setting;  // as the first solver declaring it declares it
    std::vector<std::string> solvers, helps, defaults;  // per solver
  };
  std::vector<Flag> flags;
  std::map<std::string, std::size_t> by_name;
  for (const auto& entry : solver_registry()) {
    for (const auto& setting : entry.settings) {
      const auto [seen, first] = by_name.emplace(setting.name, flags.size());
      if (first) flags.push_back({setting, {}, {}, {}});
      Flag& flag = flags[seen->second];
      // One flag serves every solver that declares the name: it must take the same kind of value.
      if (flag.setting.kind != setting.kind) {
        throw std::logic_error("solvers declare --" + setting.name + " with different kinds (" +
                               setting_kind_names().to_string(flag.setting.kind) + ", " +
                               setting_kind_names().to_string(setting.kind) + ")");
      }
      flag.solvers.push_back(entry.id);
      flag.helps.push_back(setting.help_text());
      flag.defaults.push_back(setting.default_setting().text());
    }
  }
  for (const auto& flag : flags) {
    // A shared flag says what it means to each solver, and its default to each when they differ.
    std::string help = flag.helps.front(), defaults = flag.defaults.front();
    const bool one_default = std::all_of(flag.defaults.begin(), flag.defaults.end(),
                                         [&](const std::string& d) { return d == flag.defaults.front(); });
    if (flag.solvers.size() > 1) {
      help.clear();
      if (!one_default) defaults.clear();
      for (std::size_t i = 0; i < flag.solvers.size(); ++i) {
        help += (i ? "; " : "") + flag.solvers[i] + ": " + flag.helps[i];
        if (!one_default) defaults += (i ? ", " : "") + flag.defaults[i] + " for " + flag.solvers[i];
      }
    }
    CLI::Option* option = add_setting_flag(command, flag.setting, help, given)->group(flag.solvers.front() + " settings");
    if (flag.setting.kind != SettingKind::flag) option->default_str(defaults);
  }
}

}  // namespace holdfast::cli
