// What makes the report of a large run log fast must not change a byte of it: the report's
// number text (std::to_chars) against printf's %.*g, which it replaced, on random and edge values.
#include <gtest/gtest.h>
#include <report/format.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

namespace report = holdfast::report;

std::string printf_g(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value + 0.0);
  return text;
}

TEST(ReportScale, NumbersAreTheTextOfPrintf) {
  std::vector<double> values{0.0, -0.0, 1.0, -1.0, 0.1, 0.5, 1e-300, 5e-324, 1e300, 123456789012.0, 0.35355339059327373,
                             9.9999999995, 9.99999999949, 99995.0, 0.00012345678905, 1e-5, 1e-4, 1e10, 1e11,
                             std::numeric_limits<double>::max(), std::numeric_limits<double>::min()};
  std::mt19937_64 random(20);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t bits = random();
    double any;
    std::memcpy(&any, &bits, sizeof any);
    if (std::isfinite(any)) values.push_back(any);
    values.push_back(std::uniform_real_distribution<double>(-10, 10)(random));
    values.push_back(std::ldexp(std::uniform_real_distribution<double>(0, 1)(random), static_cast<int>(random() % 80) - 40));
    values.push_back(i * 0.05);  // mu and m grids, seconds
    values.push_back(static_cast<double>(random() % 100000000000ULL));
  }
  int differ = 0;
  for (const double v : values) {
    if (report::number(v) != printf_g(v, 10) || report::short_number(v) != printf_g(v, 4) ||
        report::percent(v) != printf_g(100.0 * v, 3) + " %") {
      if (++differ <= 5) ADD_FAILURE() << "value " << printf_g(v, 17) << ": " << report::number(v) << " / "
                                       << report::short_number(v) << " / " << report::percent(v);
    }
  }
  EXPECT_EQ(differ, 0) << "of " << values.size() << " values";
  EXPECT_EQ(report::number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(report::number(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(report::number(std::optional<double>()), "");
  EXPECT_EQ(report::short_number(std::optional<double>()), "—");
}

}  // namespace
