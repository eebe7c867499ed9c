#include "test_support.h"

#include <holdfast/contact.h>
#include <holdfast/element_graph.h>
#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/sampling.h>
#include <holdfast/termination.h>

#include <gtest/gtest.h>

#include <set>

using namespace holdfast;
using holdfast::test::contains;

namespace {

enum class Colour { red, green, blue };

const NameTable<Colour>& colours() {
  static const NameTable<Colour> names("colour", {{Colour::red, "red"}, {Colour::green, "green"}, {Colour::blue, "blue"}},
                                       {{Colour::red, "rouge"}});
  return names;
}

// Every value of `values` has its own name, which reads back as that value, and the table lists
// exactly those names.
template <typename E>
void expect_complete(const NameTable<E>& table, const std::vector<E>& values) {
  std::set<std::string> names;
  for (const E value : values) {
    const std::string& name = table.to_string(value);
    EXPECT_NE(name, "unknown") << table.what();
    EXPECT_EQ(table.from_string(name), value) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), values.size()) << table.what() << ": two values share a name";
  EXPECT_EQ(table.values(), values) << table.what();
}

}  // namespace

TEST(NameTable, NamesReadBackAndAliasesAreAcceptedButNotListed) {
  expect_complete(colours(), {Colour::red, Colour::green, Colour::blue});
  EXPECT_EQ(colours().from_string("rouge"), Colour::red);
  EXPECT_EQ(colours().names(), (std::vector<std::string>{"red", "green", "blue"}));
  EXPECT_EQ(colours().choices(), "red|green|blue");
  EXPECT_FALSE(colours().find("Red").has_value());  // names are exact
}

TEST(NameTable, AnUnknownNameIsRefusedWithEveryAllowedName) {
  try {
    colours().from_string("mauve");
    FAIL() << "mauve accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "unknown colour 'mauve' (expected red, green or blue)");
  }
}

TEST(NameTable, JoinAlternatives) {
  EXPECT_EQ(join_alternatives({}), "");
  EXPECT_EQ(join_alternatives({"a"}), "a");
  EXPECT_EQ(join_alternatives({"a", "b"}), "a or b");
  EXPECT_EQ(join_alternatives({"a", "b", "c"}, "and"), "a, b and c");
}

// The tables of the kernel's enums: every value named, and the old functions agree with them.
TEST(NameTable, EveryKernelEnumHasACompleteTable) {
  expect_complete(sampling_names(), {Sampling::deterministic, Sampling::random, Sampling::manual});
  expect_complete(distance_kind_names(), {DistanceKind::euclidean, DistanceKind::discrete});
  expect_complete(neighborhood_names(), {Neighborhood::standard, Neighborhood::extended});
  expect_complete(cone_norm_names(), {ConeNorm::unit_normal, ConeNorm::unit_edge});
  expect_complete(measure_names(), {Measure::q1, Measure::q2, Measure::task});
  expect_complete(nonclosure_ranking_names(), {NonClosureRanking::signed_q1, NonClosureRanking::zero});
  expect_complete(status_names(), {Status::exhausted, Status::target_reached, Status::stalled, Status::visit_limit,
                                   Status::time_limit, Status::evaluation_limit, Status::proved_optimal,
                                   Status::cancelled, Status::skipped, Status::not_run});
  expect_complete(limit_names(),
                  {Limit::target, Limit::max_visits, Limit::max_stall, Limit::max_evaluations, Limit::time_limit});

  EXPECT_EQ(to_string(Sampling::random), "random");
  EXPECT_EQ(sampling_from_string("manual"), Sampling::manual);
  EXPECT_EQ(to_string(DistanceKind::discrete), "discrete");
  EXPECT_EQ(to_string(ConeNorm::unit_edge), "unit-edge");
  EXPECT_EQ(cone_norm_from_string("unit-normal"), ConeNorm::unit_normal);
  EXPECT_EQ(measure_from_string("Q2"), Measure::q2);  // the capital alias
  EXPECT_EQ(measure_names().names(), (std::vector<std::string>{"q1", "q2", "task"}));
  EXPECT_EQ(to_string(NonClosureRanking::signed_q1), "signed-q1");
  EXPECT_EQ(limit_names().to_string(Limit::max_visits), "max-visited");  // the flag's name

  // Messages name the value and list the allowed ones, as before the tables.
  try {
    distance_kind_from_string("manhattan");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_TRUE(contains(error.what(), "manhattan")) << error.what();
    EXPECT_TRUE(contains(error.what(), "euclidean or discrete")) << error.what();
  }
}
