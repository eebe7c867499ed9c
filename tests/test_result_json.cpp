// The JSON of results and settings that the command line and the harness share.
#include <holdfast/result_json.h>

#include <gtest/gtest.h>

#include <limits>

using namespace holdfast;
using nlohmann::json;

namespace {

Result example_result() {
  Result result;
  result.solver = "swap";
  result.elements = {2, 5, 9};
  result.quality.q1 = 0.25;
  result.quality.q2 = 1.5;
  result.quality.q3 = 0.25 / 1.5;
  result.quality.signed_q1 = 0.25;
  result.quality.force_closure = true;
  result.status = Status::stalled;
  result.evaluations = 40;
  result.visits = 44;
  result.seconds = 0.5;
  result.seed = 7;
  result.start = "closest";
  result.start_element = 5;
  result.trace = {{0.1, 1, false, -0.5}, {0.4, 30, true, 0.25}};
  return result;
}

}  // namespace

TEST(ResultJson, QualityAndResultKeys) {
  const json quality = quality_json(example_result().quality);
  EXPECT_EQ(quality, (json{{"q1", 0.25}, {"q2", 1.5}, {"q3", 0.25 / 1.5}, {"signed_q1", 0.25}, {"force_closure", true}}));
  const json result = result_json(example_result());
  EXPECT_EQ(result.at("elements"), json::array({2, 5, 9}));
  EXPECT_EQ(result.at("status"), "stalled");
  EXPECT_EQ(result.at("evaluations"), 40);
  EXPECT_EQ(result.at("visited"), 44);
  EXPECT_EQ(result.at("seed"), 7);
  EXPECT_EQ(result.at("start"), "closest");
  EXPECT_EQ(result.at("start_element"), 5);
  ASSERT_EQ(result.at("trace").size(), 2u);
  EXPECT_EQ(result["trace"][1], (json{{"seconds", 0.4}, {"evaluations", 30}, {"force_closure", true}, {"value", 0.25}}));
  Result no_start;
  EXPECT_TRUE(result_json(no_start).at("start_element").is_null());
}

TEST(ResultJson, SettingsAreTypedNumbersStayNumbers) {
  const SettingValues settings = {
      {"max-subsets", SettingKind::integer, SettingData(std::uint64_t{2'000'000})},
      {"offset", SettingKind::integer, SettingData(std::int64_t{-3})},
      {"rate", SettingKind::number, SettingData(0.125)},
      {"sampling", SettingKind::choice, SettingData(std::string("random"))},
      {"starts", SettingKind::list, SettingData(std::string("closest,12"))},
  };
  const json object = settings_json(settings);
  EXPECT_TRUE(object.at("max_subsets").is_number_unsigned());
  EXPECT_EQ(object.at("max_subsets"), 2'000'000);
  EXPECT_EQ(object.at("offset"), -3);
  EXPECT_EQ(object.at("rate"), 0.125);
  EXPECT_EQ(object.at("sampling"), "random");
  EXPECT_EQ(object.at("starts"), "closest,12");
  EXPECT_EQ(json_key("max-subsets"), "max_subsets");
  EXPECT_EQ(setting_data_json(SettingData(std::numeric_limits<std::uint64_t>::max())).get<std::uint64_t>(),
            std::numeric_limits<std::uint64_t>::max());
}

TEST(ResultJson, LimitsAreNullUnlessSet) {
  Termination termination;
  termination.max_visits = 30;
  termination.time_limit = 2.5;
  const json limits = limits_json(termination);
  EXPECT_EQ(limits.at("max_visited"), 30);
  EXPECT_EQ(limits.at("time_limit"), 2.5);
  for (const char* key : {"target", "max_stall", "max_evaluations"}) EXPECT_TRUE(limits.at(key).is_null()) << key;
  EXPECT_EQ(limits.size(), 5u);
}

TEST(ResultJson, SolveJsonHasTheSettingsTheLimitsAndTheRuns) {
  Result result = example_result();
  result.runs = {example_result(), example_result()};
  result.runs[1].start = "random";
  RunSettings run;
  run.seed = 7;
  run.threads = 2;
  const SettingValues settings = {{"sampling", SettingKind::choice, SettingData(std::string("random"))},
                                  {"status", SettingKind::text, SettingData(std::string("a clash"))}};
  const json solve = solve_json(result, settings, Termination{}, run);
  EXPECT_EQ(solve.at("solver"), "swap");
  EXPECT_EQ(solve.at("seed"), 7);
  EXPECT_EQ(solve.at("threads"), 2);
  EXPECT_EQ(solve.at("sampling"), "random");  // flat, as SPEC section 5 lists the settings
  EXPECT_EQ(solve.at("status"), "stalled");   // a setting never hides a key of the result...
  EXPECT_EQ(solve.at("solver_settings").at("status"), "a clash");  // ...and solver_settings keeps it
  EXPECT_TRUE(solve.at("limits").at("target").is_null());
  ASSERT_EQ(solve.at("runs").size(), 2u);
  EXPECT_EQ(solve["runs"][1].at("start"), "random");
}

TEST(ResultJson, DeclaredSettingsForListings) {
  Setting setting;
  setting.name = "starts";
  setting.kind = SettingKind::list;
  setting.help = "where from";
  setting.default_value = std::string("closest");
  setting.choices = {"closest", "random"};
  setting.other_items = "element ids";
  setting.condition = SettingCondition{"sampling", {"deterministic", "random"}, "why"};
  const json described = setting_json(setting);
  EXPECT_EQ(described.at("name"), "starts");
  EXPECT_EQ(described.at("kind"), "list");
  EXPECT_EQ(described.at("default"), "closest");
  EXPECT_EQ(described.at("items"), json::array({"closest", "random"}));
  EXPECT_EQ(described.at("other_items"), "element ids");
  EXPECT_EQ(described.at("only_with").at("values"), json::array({"deterministic", "random"}));
  EXPECT_FALSE(described.contains("choices"));
  EXPECT_FALSE(described.contains("minimum"));
}
