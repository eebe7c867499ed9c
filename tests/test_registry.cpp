#include "test_support.h"

#include <holdfast/model_io.h>
#include <registry.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>

using namespace holdfast;

namespace {

// A value other than the default for every setting of the solvers known here (solvers added
// later are checked with their defaults only).
const std::map<std::string, ParamMap> non_default_settings = {
    {"swap", {{"sampling", "random"}, {"distance", "discrete"}, {"neighborhood", "standard"},
              {"starts", "furthest,3"}, {"seed", "77"}}},
    {"exhaustive", {{"max-subsets", "99"}, {"threads", "1"}, {"seed", "5"}}},
};

}  // namespace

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
    std::vector<std::string> listed;
    for (const auto& [name, value] : solver->settings()) {
      listed.push_back(name);
      // Feeding the listed value back is accepted and gives the same settings.
      EXPECT_EQ(make_solver(entry.id, {{name, value}})->settings(), solver->settings()) << entry.id << " " << name;
    }
    EXPECT_EQ(listed, entry.settings) << entry.id;
    EXPECT_THROW(make_solver(entry.id, {{"no-such-setting", "1"}}), std::invalid_argument);
    // Non-default values are kept, listed as given, and read back to the same settings: a
    // setting the solver ignored, or listed under another name, would show here.
    const auto others = non_default_settings.find(entry.id);
    if (others == non_default_settings.end()) continue;
    const auto changed = make_solver(entry.id, others->second);
    const ParamList settings = changed->settings();
    for (const auto& [name, value] : others->second) {
      const auto it = std::find_if(settings.begin(), settings.end(), [&](const auto& item) { return item.first == name; });
      ASSERT_NE(it, settings.end()) << entry.id << " " << name;
      EXPECT_EQ(it->second, value) << entry.id << " " << name;
    }
    EXPECT_NE(settings, solver->settings()) << entry.id;
    const ParamMap fed_back(settings.begin(), settings.end());
    EXPECT_EQ(make_solver(entry.id, fed_back)->settings(), settings) << entry.id;
  }
}

// Every registered solver on every small model: a valid result whose reported quality is that
// of its elements.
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
      EXPECT_TRUE(std::adjacent_find(result.elements.begin(), result.elements.end()) == result.elements.end());
      const Quality again = problem.report(result.elements);
      EXPECT_EQ(result.quality.q1, again.q1);
      EXPECT_EQ(result.quality.q2, again.q2);
      EXPECT_GT(result.evaluations, 0);
    }
  }
}
