// The settings declaration (holdfast/settings.h) on an Options struct with every kind of
// setting, and the run settings declared with it.
#include "test_support.h"

#include <holdfast/case_settings.h>
#include <holdfast/run_settings.h>
#include <holdfast/sampling.h>
#include <holdfast/settings.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace holdfast;
using holdfast::test::contains;

namespace {

struct ToyOptions {
  int count = 3;
  std::uint64_t budget = 1000;
  double rate = 0.25;
  Sampling order = Sampling::random;
  std::vector<std::string> starts = {"left", "7"};
  std::string label = "toy";
  long long only_with_random = -2;

  static const SettingsDeclaration<ToyOptions>& declaration() {
    static const auto declared =
        SettingsDeclaration<ToyOptions>()
            .integer("count", &ToyOptions::count, 1, 10, "how many")
            .integer("budget", &ToyOptions::budget, std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max(),
                     "how much")
            .number("rate", &ToyOptions::rate, 0.0, 1.0, "how fast")
            .choice("order", &ToyOptions::order, sampling_names(), "in which order")
            .list("starts", &ToyOptions::starts,
                  ListItems{{"left", "right"}, "numbers",
                            [](const std::string& item) {
                              return !item.empty() && item.find_first_not_of("0123456789") == std::string::npos;
                            }},
                  "where from")
            .text("label", &ToyOptions::label, "a name")
            .integer("only-with-random", &ToyOptions::only_with_random, -5LL, 5LL, "a signed one")
            .only_with("order", {"random"}, "which has no use for it");
    return declared;
  }
};

const std::string kOwner = "--solver toy";

ToyOptions parse(const ParamMap& given) { return ToyOptions::declaration().parse(given, kOwner); }

// The message of the std::invalid_argument that parsing `given` throws (empty, and a failure,
// when it throws nothing).
std::string refusal(const ParamMap& given) {
  try {
    parse(given);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted: " << given.begin()->first << " = " << given.begin()->second;
  return "";
}

ParamMap as_params(const SettingValues& values) {
  ParamMap params;
  for (const auto& value : values) params[value.name] = value.text();
  return params;
}

}  // namespace

TEST(Settings, ParsesEveryKind) {
  const ToyOptions options = parse({{"count", "10"},
                                    {"budget", "18446744073709551615"},
                                    {"rate", "1e-3"},
                                    {"order", "manual"},
                                    {"starts", "right, 12,left"},
                                    {"label", "a b"}});
  EXPECT_EQ(options.count, 10);
  EXPECT_EQ(options.budget, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(options.rate, 1e-3);
  EXPECT_EQ(options.order, Sampling::manual);
  EXPECT_EQ(options.starts, (std::vector<std::string>{"right", "12", "left"}));
  EXPECT_EQ(options.label, "a b");
  EXPECT_EQ(parse({{"order", "random"}, {"only-with-random", "-5"}}).only_with_random, -5);
}

TEST(Settings, SettingsLeftOutKeepTheStructDefaults) {
  const ToyOptions options = parse({});
  const ToyOptions defaults;
  EXPECT_EQ(options.count, defaults.count);
  EXPECT_EQ(options.budget, defaults.budget);
  EXPECT_EQ(options.rate, defaults.rate);
  EXPECT_EQ(options.order, defaults.order);
  EXPECT_EQ(options.starts, defaults.starts);
  EXPECT_EQ(options.label, defaults.label);
}

TEST(Settings, BadValuesNameTheSettingTheValueAndWhatIsAllowed) {
  struct Case {
    std::string name, value;
    std::string quoted;   // the bad value (or list item) the message quotes
    std::string allowed;  // what it says is allowed
  };
  for (const Case& c : std::vector<Case>{
           {"count", "0", "0", "a whole number from 1 to 10"},
           {"count", "11", "11", "a whole number from 1 to 10"},
           {"count", "3.5", "3.5", "a whole number from 1 to 10"},
           {"count", " 3", " 3", "a whole number from 1 to 10"},
           {"count", "", "", "a whole number from 1 to 10"},
           {"count", "99999999999999999999", "99999999999999999999", "a whole number from 1 to 10"},
           {"budget", "0", "0", "a whole number >= 1"},
           {"budget", "-1", "-1", "a whole number >= 1"},
           {"budget", "18446744073709551616", "18446744073709551616", "a whole number >= 1"},
           {"rate", "1.5", "1.5", "a finite number from 0 to 1"},
           {"rate", "nan", "nan", "a finite number from 0 to 1"},
           {"rate", "0.5x", "0.5x", "a finite number from 0 to 1"},
           {"order", "sideways", "sideways", "deterministic, random or manual"},
           {"order", "Random", "Random", "deterministic, random or manual"},
           {"starts", "left,up", "up", "a comma list of left, right or numbers"},
           {"starts", "left,,right", "", "a comma list of left, right or numbers"},
           {"starts", "", "", "a comma list of left, right or numbers"},
       }) {
    EXPECT_EQ(refusal({{c.name, c.value}}), "--" + c.name + ": '" + c.quoted + "' is not valid (expected " + c.allowed + ")");
  }
}

TEST(Settings, UnknownSettingsAreRefusedByName) {
  EXPECT_EQ(refusal({{"colour", "red"}}),
            "--colour does not apply to --solver toy (its settings: --count, --budget, --rate, --order, --starts, "
            "--label, --only-with-random)");
  struct Empty {
    static const SettingsDeclaration<Empty>& declaration() {
      static const SettingsDeclaration<Empty> declared;
      return declared;
    }
  };
  try {
    Empty::declaration().parse({{"count", "1"}}, "--solver empty");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "--count does not apply to --solver empty (it has no settings)");
  }
}

TEST(Settings, ASettingOutsideItsConditionIsRefusedAndNotListed) {
  EXPECT_EQ(refusal({{"order", "manual"}, {"only-with-random", "1"}}),
            "--only-with-random does not apply to --order manual, which has no use for it");
  EXPECT_EQ(refusal({{"only-with-random", "1"}, {"order", "deterministic"}}),
            "--only-with-random does not apply to --order deterministic, which has no use for it");
  ToyOptions manual;
  manual.order = Sampling::manual;
  for (const auto& value : ToyOptions::declaration().values(manual)) EXPECT_NE(value.name, "only-with-random");
  EXPECT_EQ(ToyOptions::declaration().values(ToyOptions{}).back().name, "only-with-random");
  const auto declared = ToyOptions::declaration().settings();
  ASSERT_TRUE(declared.back().condition.has_value());
  EXPECT_EQ(declared.back().condition_text(), "only with --order random");
  EXPECT_EQ(declared.back().help_text(), "a signed one (only with --order random)");
  EXPECT_EQ(declared.front().help_text(), "how many");
}

// Given at its default, such a setting counts as not given (issue 17): a listing of every
// setting in effect, as experiment.json is, parses back whatever the conditions.
TEST(Settings, ASettingOutsideItsConditionGivenAtItsDefaultCountsAsNotGiven) {
  const ToyOptions options = parse({{"order", "manual"}, {"only-with-random", "-2"}});
  EXPECT_EQ(options.order, Sampling::manual);
  EXPECT_EQ(options.only_with_random, ToyOptions{}.only_with_random);
  for (const auto& value : ToyOptions::declaration().values(options)) EXPECT_NE(value.name, "only-with-random");
  // Any other value is still refused.
  EXPECT_EQ(refusal({{"order", "manual"}, {"only-with-random", "-1"}}),
            "--only-with-random does not apply to --order manual, which has no use for it");
}

TEST(Settings, ValuesAreTypedAndInDeclarationOrder) {
  const SettingValues values = ToyOptions::declaration().values(ToyOptions{});
  ASSERT_EQ(values.size(), 7u);
  EXPECT_EQ(values[0], (SettingValue{"count", SettingKind::integer, SettingData(std::int64_t{3})}));
  EXPECT_EQ(values[1], (SettingValue{"budget", SettingKind::integer, SettingData(std::uint64_t{1000})}));
  EXPECT_EQ(values[2], (SettingValue{"rate", SettingKind::number, SettingData(0.25)}));
  EXPECT_EQ(values[3], (SettingValue{"order", SettingKind::choice, SettingData(std::string("random"))}));
  EXPECT_EQ(values[4], (SettingValue{"starts", SettingKind::list, SettingData(std::string("left,7"))}));
  EXPECT_EQ(values[5], (SettingValue{"label", SettingKind::text, SettingData(std::string("toy"))}));
  EXPECT_EQ(values[6].data, SettingData(std::int64_t{-2}));
  EXPECT_EQ(values[2].text(), "0.25");
}

// The settings in effect, typed back in, give the same settings: for the defaults and for
// values chosen to be awkward (the largest whole number, a real that needs 17 digits).
TEST(Settings, ValuesFedBackThroughTheParserGiveTheSameValues) {
  ToyOptions awkward;
  awkward.count = 10;
  awkward.budget = std::numeric_limits<std::uint64_t>::max();
  awkward.rate = 0.1 + 0.2;
  awkward.order = Sampling::deterministic;
  awkward.starts = {"123456789", "right"};
  awkward.label = "";
  for (const ToyOptions& options : {ToyOptions{}, awkward}) {
    const SettingValues values = ToyOptions::declaration().values(options);
    EXPECT_EQ(ToyOptions::declaration().values(parse(as_params(values))), values);
  }
  EXPECT_EQ(parse(as_params(ToyOptions::declaration().values(awkward))).rate, 0.1 + 0.2);
}

TEST(Settings, DefaultsAreReadFromADefaultConstructedStruct) {
  const auto declared = ToyOptions::declaration().settings();
  const SettingValues defaults = ToyOptions::declaration().values(ToyOptions{});
  ASSERT_EQ(declared.size(), defaults.size());
  for (std::size_t i = 0; i < declared.size(); ++i) EXPECT_EQ(declared[i].default_setting(), defaults[i]);
  EXPECT_EQ(declared[0].default_setting().text(), std::to_string(ToyOptions{}.count));
}

TEST(Settings, DescriptionsForHelpAndListings) {
  const auto declared = ToyOptions::declaration().settings();
  EXPECT_EQ(declared[0].placeholder(), "N");
  EXPECT_EQ(declared[0].allowed(), "a whole number from 1 to 10");
  EXPECT_EQ(declared[1].allowed(), "a whole number >= 1");  // the type's maximum is no bound
  EXPECT_FALSE(declared[1].maximum.has_value());
  EXPECT_EQ(declared[2].placeholder(), "X");
  EXPECT_EQ(declared[3].placeholder(), "deterministic|random|manual");
  EXPECT_EQ(declared[3].choices, sampling_names().names());
  EXPECT_EQ(declared[4].placeholder(), "LIST");
  EXPECT_EQ(declared[5].placeholder(), "TEXT");
  EXPECT_EQ(setting_kind_names().to_string(declared[4].kind), "list");
}

TEST(Settings, ValidateChecksOptionsBuiltInCode) {
  ToyOptions options;
  EXPECT_NO_THROW(ToyOptions::declaration().validate(options));
  options.count = 0;
  EXPECT_THROW(ToyOptions::declaration().validate(options), std::invalid_argument);
  options = ToyOptions{};
  options.rate = std::nan("");
  EXPECT_THROW(ToyOptions::declaration().validate(options), std::invalid_argument);
  options = ToyOptions{};
  options.starts = {};
  EXPECT_THROW(ToyOptions::declaration().validate(options), std::invalid_argument);
  options.starts = {"left", "no where"};
  EXPECT_THROW(ToyOptions::declaration().validate(options), std::invalid_argument);
  options = ToyOptions{};
  options.order = static_cast<Sampling>(42);
  EXPECT_THROW(ToyOptions::declaration().validate(options), std::invalid_argument);
  // A setting outside its condition is not checked: it does not apply.
  options = ToyOptions{};
  options.order = Sampling::manual;
  options.only_with_random = 99;
  EXPECT_NO_THROW(ToyOptions::declaration().validate(options));
}

TEST(Settings, MistakesInADeclarationAreProgrammingErrors) {
  struct Twice {
    int a = 0;
  };
  EXPECT_THROW(SettingsDeclaration<Twice>().integer("a", &Twice::a, 0, 1, "").integer("a", &Twice::a, 0, 1, ""),
               std::logic_error);
  EXPECT_THROW(SettingsDeclaration<Twice>().integer("--a", &Twice::a, 0, 1, ""), std::logic_error);
  EXPECT_THROW(SettingsDeclaration<Twice>().integer("a", &Twice::a, 0, 1, "").only_with("b", {"1"}), std::logic_error);
  EXPECT_THROW(SettingsDeclaration<Twice>().integer("a", &Twice::a, 0, 1, "").only_with("a", {"1"}), std::logic_error);
}

TEST(RunSettings, SeedAndThreads) {
  const auto& declared = RunSettings::declaration();
  const RunSettings parsed = declared.parse({{"seed", "18446744073709551615"}, {"threads", "3"}}, "a run");
  EXPECT_EQ(parsed.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(parsed.threads, 3);
  EXPECT_EQ(parsed.thread_count(), 3);
  EXPECT_GE(RunSettings{}.thread_count(), 1);  // 0 = one per hardware thread
  for (const char* bad : {"-3", "x", "1.5", "18446744073709551616"}) {
    EXPECT_THROW(declared.parse({{"seed", bad}}, "a run"), std::invalid_argument) << bad;
  }
  EXPECT_THROW(declared.parse({{"threads", "-1"}}, "a run"), std::invalid_argument);
  RunSettings negative;
  negative.threads = -1;
  EXPECT_THROW(negative.validate(), std::invalid_argument);
  // The defaults shown are those of the struct.
  const auto settings = declared.settings();
  ASSERT_EQ(settings.size(), 2u);
  EXPECT_EQ(settings[0].default_setting().data, SettingData(RunSettings{}.seed));
  EXPECT_EQ(settings[1].default_setting().data, SettingData(std::int64_t{RunSettings{}.threads}));
}

namespace {
struct Switches {
  bool prune = true;
  bool verbose = false;
  static const SettingsDeclaration<Switches>& declaration() {
    static const auto declared = SettingsDeclaration<Switches>()
                                     .flag("prune", &Switches::prune, "rule sets out by bounds")
                                     .flag("verbose", &Switches::verbose, "say more");
    return declared;
  }
};
}  // namespace

// An on/off setting: "true" or "false" as text, a bare flag that turns it from its default on the
// command line (--no-prune, --verbose), a boolean in JSON.
TEST(Settings, FlagsAreOnOrOff) {
  const auto& declared = Switches::declaration();
  const Switches parsed = declared.parse({{"prune", "false"}, {"verbose", "true"}}, kOwner);
  EXPECT_FALSE(parsed.prune);
  EXPECT_TRUE(parsed.verbose);
  EXPECT_THROW(declared.parse({{"prune", "yes"}}, kOwner), std::invalid_argument);
  const auto settings = declared.settings();
  EXPECT_EQ(settings[0].usage(), "--no-prune");
  EXPECT_EQ(settings[0].default_text(), "[on by default]");
  EXPECT_EQ(settings[1].usage(), "--verbose");
  EXPECT_EQ(settings[1].default_text(), "[off by default]");
  const SettingValues values = declared.values(parsed);
  EXPECT_EQ(values[0].data, SettingData(false));
  EXPECT_EQ(values[0].text(), "false");
  EXPECT_EQ(declared.parse({{"prune", values[0].text()}}, kOwner).prune, false);
}

// The declaration says which values read a file (the case's --task FILE and --candidates FILE):
// what the server asks to refuse them, whatever else a request holds.
TEST(Settings, TheDeclarationSaysWhichValuesNameAFile) {
  const std::vector<Setting> settings = CaseSettings::settings();
  const auto naming = [&](const ParamMap& given) {
    const auto setting = setting_reading_a_file(given, settings);
    return setting ? setting->name : std::string();
  };
  EXPECT_EQ(naming({{"task", "/etc/passwd"}}), "task");
  EXPECT_EQ(naming({{"mu", "0.5"}, {"candidates", "ids.txt"}}), "candidates");
  EXPECT_EQ(naming({{"task", "0,-1,0;1,0,0"}, {"candidates", "1,2,3"}}), "");
  EXPECT_EQ(naming({{"task", "none"}, {"candidates", "all"}, {"measure", "q1"}}), "");
  for (const auto& setting : settings) {
    if (setting.reads_file) {
      EXPECT_FALSE(setting.inline_form.empty()) << setting.name;
    }
  }
}
