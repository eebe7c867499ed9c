// A fake limit, for the tests that show a limit declared once (one LimitTable entry) reaches
// every front end with no other code: --max-fake, a whole number >= 1 bounding the evaluations
// of each walk, held in Termination::added; a walk that reaches it stops with evaluation-limit.
// Install it with
//   const holdfast::ScopedLimitTable fake(holdfast::test::limits_with_fake_limit());
#pragma once

#include <holdfast/termination.h>

#include <string>
#include <vector>

namespace holdfast::test {

inline constexpr Limit kFakeLimit{"max-fake"};

inline std::vector<LimitDeclaration> limits_with_fake_limit() {
  std::vector<LimitDeclaration> entries = production_limit_table().entries();
  LimitDeclaration fake{kFakeLimit};
  fake.kind = SettingKind::integer;
  fake.help = "a test's fake limit: stop each walk after N evaluations";
  fake.bounds = Quantity::evaluations;
  fake.scope = LimitScope::walk;
  fake.stops_with = Status::evaluation_limit;
  fake.what = "evaluations per walk";
  entries.push_back(fake);
  return entries;
}

}  // namespace holdfast::test
