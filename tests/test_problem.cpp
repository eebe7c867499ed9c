// Problem (src/holdfast/problem.h): the counted evaluation of contacts anywhere on the surface.
#include "test_support.h"

#include <holdfast/problem.h>
#include <holdfast/quality.h>
#include <holdfast/wrench.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace holdfast;

TEST(ProblemContacts, CentresGiveExactlyTheQualityOfTheirElementsInAnyOrder) {
  for (const std::string name : {"lshape.xy", "pawn-312.off"}) {
    auto model = test::shared_dataset(name, name == "lshape.xy" ? 2 : 0);
    const Problem problem(model, test::contact_settings(0.2), 4);
    const std::vector<int> set = {1, 7, 13, 22};
    std::vector<Contact> contacts;
    for (int e : {22, 7, 1, 13}) contacts.push_back({model->centre(e), model->inward_normal(e), e});
    const Quality by_elements = problem.report(set);
    const Quality by_contacts = problem.report_contacts(contacts);
    EXPECT_EQ(by_contacts.q1, by_elements.q1) << name;
    EXPECT_EQ(by_contacts.q2, by_elements.q2) << name;
    EXPECT_EQ(by_contacts.signed_q1, by_elements.signed_q1) << name;
    std::reverse(contacts.begin(), contacts.end());
    EXPECT_EQ(problem.evaluate_contacts(contacts).signed_q1, problem.evaluate(set).signed_q1) << name;
  }
}

TEST(ProblemContacts, EveryEvaluationIsCountedAndReportsAreNot) {
  auto model = test::shared_dataset("square.xy");
  const Problem problem(model, test::contact_settings(0.3), 3);
  const std::vector<Contact> contacts = {{Eigen::Vector3d(0.2, 0.0, 0.0), model->inward_normal(0), 0},
                                         {Eigen::Vector3d(1.0, 0.9, 0.0), model->inward_normal(1), 1},
                                         {Eigen::Vector3d(0.0, 0.4, 0.0), model->inward_normal(3), 3}};
  long long own = 0;
  problem.evaluate_contacts(contacts, nullptr, &own);
  problem.evaluate_contacts(contacts, nullptr, &own);
  problem.evaluate({0, 1, 2});
  EXPECT_EQ(own, 2);
  EXPECT_EQ(problem.evaluations(), 3);
  problem.report_contacts(contacts);
  EXPECT_EQ(problem.evaluations(), 3);
  // Moved off the centres, the quality is that of the moved points, here worked out apart.
  ContactSettings settings = test::contact_settings(0.3);
  const WrenchTable table(contacts, 2, settings, problem.frame());
  EXPECT_NEAR(problem.report_contacts(contacts).q1, compute_quality(table.wrenches()).q1, 1e-15);
  EXPECT_NE(problem.report_contacts(contacts).q1, problem.report({0, 1, 3}).q1);
}

