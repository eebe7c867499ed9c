#include "test_support.h"

#include <exhaustive/exhaustive.h>
#include <holdfast/model_io.h>
#include <registry.h>
#include <swap/swap.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>

using namespace holdfast;

TEST(Registry, ListsTheSolversByStableId) {
  std::vector<std::string> ids;
  for (const auto& entry : solver_registry()) ids.push_back(entry.id);
  EXPECT_NE(std::find(ids.begin(), ids.end(), "swap"), ids.end());
  EXPECT_NE(std::find(ids.begin(), ids.end(), "exhaustive"), ids.end());
  EXPECT_THROW(make_solver("anneal-typo", {}), std::invalid_argument);
}

TEST(Registry, EverySolverTakesItsListedSettingsAndRefusesOthers) {
  for (const auto& entry : solver_registry()) {
    auto solver = make_solver(entry.id, {});
    EXPECT_EQ(solver->name(), entry.id);
    std::vector<std::string> listed, declared;
    for (const auto& setting : solver->settings()) {
      listed.push_back(setting.name);
      // Feeding the listed value back is accepted and gives the same settings.
      EXPECT_EQ(make_solver(entry.id, {{setting.name, setting.text()}})->settings(), solver->settings())
          << entry.id << " " << setting.name;
    }
    for (const auto& setting : entry.settings) declared.push_back(setting.name);
    EXPECT_EQ(listed, declared) << entry.id;
    EXPECT_THROW(make_solver(entry.id, {{"no-such-setting", "1"}}), std::invalid_argument);
  }
}

// Every registered solver on every small model: a valid result whose reported quality is that
// of its contacts (its elements' centres, unless it moved them).
TEST(Registry, EverySolverOnEverySmallModel) {
  for (const std::string name : {"square.xy", "triangle.xy", "lshape.xy", "octahedron.off", "tetrahedron.off"}) {
    auto model = std::make_shared<const Model>(refine(load_model(test::dataset(name)), 1));
    ContactSettings contact;
    contact.mu = 0.3;
    contact.cone_edges = 4;
    const int m = model->dimension() == 2 ? 3 : 4;
    const Problem problem(model, contact, m);
    for (const auto& entry : solver_registry()) {
      auto solver = make_solver(entry.id, {});
      const Result result = solver->solve(problem, Termination{});
      EXPECT_EQ(result.solver, entry.id);
      ASSERT_EQ(static_cast<int>(result.elements.size()), m) << entry.id << " on " << name;
      EXPECT_TRUE(std::is_sorted(result.elements.begin(), result.elements.end()));
      // Distinct elements, unless contacts moved off their centres (polish) share one.
      const bool at_centres = std::all_of(result.contacts.begin(), result.contacts.end(), [&](const Contact& c) {
        return c.point == model->centre(c.element);
      });
      if (at_centres) {
        EXPECT_TRUE(std::adjacent_find(result.elements.begin(), result.elements.end()) == result.elements.end());
        EXPECT_EQ(result.quality.q1, problem.report(result.elements).q1);
      }
      const Quality again = problem.report_contacts(result.contacts);
      EXPECT_EQ(result.quality.q1, again.q1);
      EXPECT_EQ(result.quality.q2, again.q2);
      EXPECT_GT(result.evaluations, 0);
    }
  }
}

namespace {

// Texts every declared setting must accept: each choice, each named list item (and two together),
// the bounds of a number, and the default.
std::vector<std::string> valid_texts(const Setting& setting) {
  std::vector<std::string> texts = {setting.default_setting().text()};
  switch (setting.kind) {
    case SettingKind::choice:
      texts.insert(texts.end(), setting.choices.begin(), setting.choices.end());
      break;
    case SettingKind::list:
      texts.insert(texts.end(), setting.choices.begin(), setting.choices.end());
      if (setting.choices.size() >= 2) texts.push_back(setting.choices[1] + "," + setting.choices[0]);
      break;
    case SettingKind::integer:
    case SettingKind::number:
      if (setting.minimum) texts.push_back(to_text(*setting.minimum));
      if (setting.maximum) texts.push_back(to_text(*setting.maximum));
      break;
    case SettingKind::flag:
      texts.insert(texts.end(), {"true", "false"});
      break;
    case SettingKind::text:
      break;
  }
  return texts;
}

// Texts no setting of its kind may accept.
std::vector<std::string> invalid_texts(const Setting& setting) {
  switch (setting.kind) {
    case SettingKind::choice: return {"no-such-choice", ""};
    case SettingKind::list: return {"no-such-item", "", ","};
    case SettingKind::integer: return {"x", "1.5", "", "99999999999999999999999"};
    case SettingKind::number: return {"x", "nan", ""};
    case SettingKind::flag: return {"yes", "1", ""};
    case SettingKind::text: return {};
  }
  return {};
}

// `name` = `text`, with whatever the setting's condition needs to apply.
ParamMap given(const Setting& setting, const std::string& text) {
  ParamMap params{{setting.name, text}};
  if (setting.condition) params[setting.condition->setting] = setting.condition->values.front();
  return params;
}

ParamMap as_params(const SettingValues& values) {
  ParamMap params;
  for (const auto& value : values) params[value.name] = value.text();
  return params;
}

const SettingValue* find_value(const SettingValues& values, const std::string& name) {
  for (const auto& value : values) {
    if (value.name == name) return &value;
  }
  return nullptr;
}

}  // namespace

TEST(Registry, EveryDeclaredSettingParses) {
  for (const auto& entry : solver_registry()) {
    for (const auto& setting : entry.settings) {
      for (const auto& text : valid_texts(setting)) {
        SCOPED_TRACE(entry.id + " --" + setting.name + " " + text);
        const SettingValues settings = make_solver(entry.id, given(setting, text))->settings();
        const SettingValue* value = find_value(settings, setting.name);
        ASSERT_NE(value, nullptr);
        EXPECT_EQ(value->text(), text);
        EXPECT_EQ(value->kind, setting.kind);
      }
    }
  }
}

TEST(Registry, BadValuesAreRefusedNamingTheSettingAndWhatIsAllowed) {
  for (const auto& entry : solver_registry()) {
    for (const auto& setting : entry.settings) {
      for (const auto& text : invalid_texts(setting)) {
        SCOPED_TRACE(entry.id + " --" + setting.name + " '" + text + "'");
        try {
          make_solver(entry.id, given(setting, text));
          ADD_FAILURE() << "accepted";
        } catch (const std::invalid_argument& error) {
          EXPECT_TRUE(test::contains(error.what(), "--" + setting.name + ": '")) << error.what();
          EXPECT_TRUE(test::contains(error.what(), setting.allowed())) << error.what();
        }
      }
    }
    try {
      make_solver(entry.id, {{"no-such-setting", "1"}});
      ADD_FAILURE() << entry.id << " took --no-such-setting";
    } catch (const std::invalid_argument& error) {
      EXPECT_TRUE(test::contains(error.what(), "--no-such-setting does not apply to --solver " + entry.id))
          << error.what();
    }
  }
}

// settings() typed back in gives the same settings, for the defaults and for every choice of
// every choice setting (which also switches conditional settings on and off).
TEST(Registry, SettingsFedBackGiveIdenticalSettings) {
  for (const auto& entry : solver_registry()) {
    std::vector<ParamMap> variants = {{}};
    for (const auto& setting : entry.settings) {
      if (setting.kind != SettingKind::choice) continue;
      for (const auto& choice : setting.choices) variants.push_back(given(setting, choice));
    }
    for (const auto& variant : variants) {
      const SettingValues settings = make_solver(entry.id, variant)->settings();
      EXPECT_EQ(make_solver(entry.id, as_params(settings))->settings(), settings) << entry.id;
    }
  }
}

TEST(Registry, DefaultsAreThoseOfTheDefaultConstructedOptions) {
  for (const auto& entry : solver_registry()) {
    const SettingValues defaults = make_solver(entry.id, {})->settings();
    ASSERT_EQ(defaults.size(), entry.settings.size()) << entry.id;
    for (std::size_t i = 0; i < defaults.size(); ++i) EXPECT_EQ(entry.settings[i].default_setting(), defaults[i]);
  }
  // The same, read from the structs themselves.
  const auto& exhaustive = find_solver("exhaustive").settings;
  ASSERT_EQ(exhaustive.size(), 2u);
  EXPECT_EQ(exhaustive[0].default_value, SettingData(ExhaustiveOptions{}.max_subsets));
  EXPECT_EQ(exhaustive[1].default_value, SettingData(ExhaustiveOptions{}.prune));
  const auto& swap = find_solver("swap").settings;
  ASSERT_EQ(swap.size(), 6u);
  EXPECT_EQ(swap[4].default_value, SettingData(SwapOptions{}.prune));
  EXPECT_EQ(swap[5].default_value, SettingData(SwapOptions{}.init));
  EXPECT_EQ(swap[0].default_value, SettingData(to_string(SwapOptions{}.sampling)));
  EXPECT_EQ(swap[1].default_value, SettingData(to_string(SwapOptions{}.distance)));
  EXPECT_EQ(swap[2].default_value, SettingData(to_string(SwapOptions{}.neighborhood)));
  std::string starts;
  for (const auto& start : SwapOptions{}.starts) starts += (starts.empty() ? "" : ",") + start;
  EXPECT_EQ(swap[3].default_value, SettingData(starts));
}

// One command-line flag serves every solver that declares a name: the kinds must agree.
TEST(Registry, SolversSharingASettingNameDeclareTheSameKind) {
  std::map<std::string, SettingKind> kinds;
  for (const auto& entry : solver_registry()) {
    for (const auto& setting : entry.settings) {
      const auto [known, first] = kinds.emplace(setting.name, setting.kind);
      if (!first) {
        EXPECT_EQ(known->second, setting.kind) << setting.name;
      }
      for (const auto& run : RunSettings::declaration().settings()) EXPECT_NE(setting.name, run.name);
    }
  }
}

TEST(Registry, EntriesComeFromTheSolverTypes) {
  const SolverEntry& swap = find_solver("swap");
  EXPECT_EQ(swap.id, SwapSolver::kId);
  EXPECT_FALSE(swap.deterministic);
  EXPECT_EQ(swap.honoured_limits(), SwapSolver::honoured_limits());
  EXPECT_EQ(swap.honoured_limits().size(), 5u);
  const SolverEntry& exhaustive = find_solver("exhaustive");
  EXPECT_TRUE(exhaustive.deterministic);
  EXPECT_EQ(exhaustive.honoured_limits(), (std::vector<Limit>{Limit::time_limit, Limit::max_evaluations}));
  Termination target;
  target.target_quality = 0.1;
  EXPECT_NO_THROW(swap.require_honoured(target));
  EXPECT_THROW(exhaustive.require_honoured(target), std::invalid_argument);
  EXPECT_THROW(find_solver("anneal-typo"), std::invalid_argument);
}

// The run settings reach every solver through its factory; a solver marked deterministic gives
// the same result for every seed.
TEST(Registry, RunSettingsReachEverySolver) {
  const Problem problem(test::shared_dataset("lshape.xy", 1), test::contact_settings(0.2), 3);
  for (const auto& entry : solver_registry()) {
    RunSettings run;
    run.seed = 12345;
    run.threads = 1;
    const auto solver = make_solver(entry.id, {}, run);
    EXPECT_EQ(solver->run_settings().seed, 12345u);
    EXPECT_EQ(solver->run_settings().threads, 1);
    const Result seeded = solver->solve(problem, Termination{});
    EXPECT_EQ(seeded.seed, 12345u) << entry.id;
    if (entry.deterministic) {
      const Result other = make_solver(entry.id, {})->solve(problem, Termination{});
      EXPECT_EQ(other.elements, seeded.elements) << entry.id;
      EXPECT_EQ(other.quality.q1, seeded.quality.q1) << entry.id;
    }
  }
  RunSettings bad;
  bad.threads = -4;
  EXPECT_THROW(make_solver("swap", {}, bad), std::invalid_argument);
}

// Every registered solver, stochastic or not, gives the identical result and trace for the same
// seed, from a new solver object and from the same object solving again: a solver added later
// is checked without its author writing the test (pagmo2's reproducibility tests).
TEST(Registry, EverySolverRepeatsItselfForTheSameSeed) {
  std::vector<int> candidates;
  for (int e = 0; e < 312; e += 24) candidates.push_back(e);  // 13: exhaustive enumerates them all
  const Problem problem(test::shared_dataset("pawn-312.off"), test::contact_settings(0.2), 5, Measure::q1, candidates);
  Termination limits;
  limits.max_evaluations = 400;
  for (const auto& entry : solver_registry()) {
    Termination honoured;
    for (const Limit limit : entry.honoured_limits()) {
      if (limit == Limit::max_evaluations) honoured.max_evaluations = limits.max_evaluations;
    }
    RunSettings run;
    run.seed = 99;
    run.threads = 1;  // a budget cut across threads may stop at another set: the seed is what is tested
    const auto solver = make_solver(entry.id, {}, run);
    const Result first = solver->solve(problem, honoured);
    const Result reused = solver->solve(problem, honoured);
    const Result fresh = make_solver(entry.id, {}, run)->solve(problem, honoured);
    test::expect_same_result(first, reused, entry.id + " reused");
    test::expect_same_result(first, fresh, entry.id + " new object");
    EXPECT_EQ(first.status, fresh.status) << entry.id;
    EXPECT_EQ(first.solver, entry.id);
    EXPECT_EQ(first.seed, 99u);
    EXPECT_NE(first.status, Status::not_run) << entry.id;
    EXPECT_FALSE(first.message.empty()) << entry.id;
    EXPECT_NE(first.brief_report().find(entry.id + ": Q1 "), std::string::npos) << first.brief_report();
  }
}

// The frame of Solver::solve refuses a limit the solver does not honour, for every solver.
TEST(Registry, TheFrameRefusesLimitsASolverDoesNotHonour) {
  const Problem problem(test::shared_dataset("square.xy"), test::contact_settings(0.5), 4);
  for (const auto& entry : solver_registry()) {
    for (const Limit limit : {Limit::target, Limit::max_visits, Limit::max_stall, Limit::max_evaluations, Limit::time_limit}) {
      const std::vector<Limit> honours = entry.honoured_limits();
      const bool honoured = std::find(honours.begin(), honours.end(), limit) != honours.end();
      if (honoured) continue;
      const Termination termination = Termination::declaration().parse({{limit_names().to_string(limit), "5"}}, "the limits");
      EXPECT_THROW(make_solver(entry.id, {})->solve(problem, termination), std::invalid_argument)
          << entry.id << " " << limit_names().to_string(limit);
    }
  }
  Result never;
  EXPECT_EQ(never.status, Status::not_run);
}
