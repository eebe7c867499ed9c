// A fake case setting, for the tests that show a setting declared once reaches every front end
// with no other code: --fake-grip, a whole number from 1 to 9 (default 4), the last of the
// contact settings, held in CaseSettings::added. Install it with
//   const holdfast::ScopedCaseDeclarations fake(holdfast::test::contact_with_fake_setting(),
//                                               holdfast::CaseSettings::production_search_declaration());
#pragma once

#include <holdfast/case_settings.h>
#include <holdfast/settings.h>

#include <cstdint>
#include <string>

namespace holdfast::test {

inline const std::string kFakeSetting = "fake-grip";

inline SettingsDeclaration<CaseSettings> contact_with_fake_setting() {
  SettingsDeclaration<CaseSettings> declared = CaseSettings::production_contact_declaration();
  Setting setting;
  setting.name = kFakeSetting;
  setting.help = "a test's fake case setting: how hard fake fingers grip";
  setting.kind = SettingKind::integer;
  setting.minimum = SettingData(std::int64_t{1});
  setting.maximum = SettingData(std::int64_t{9});
  declared.custom(
      setting,
      [](CaseSettings& options, const Setting& declared_setting, const std::string& text) {
        options.added[kFakeSetting] = SettingData(settings_detail::parse_signed(declared_setting, text, 1, 9));
      },
      [](const CaseSettings& options) {
        const auto it = options.added.find(kFakeSetting);
        return it != options.added.end() ? it->second : SettingData(std::int64_t{4});
      });
  return declared;
}

// The same setting declared a sweep axis (Setting::axis): a sweep given a list runs each value.
inline SettingsDeclaration<CaseSettings> contact_with_fake_axis() {
  SettingsDeclaration<CaseSettings> declared = contact_with_fake_setting();
  declared.axis();
  return declared;
}

}  // namespace holdfast::test
