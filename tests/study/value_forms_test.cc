#include "engine/study/value_forms.h"

#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace studyrun::study {
namespace {

TEST(ValueForms, LinspaceHitsBothEndsExactly) {
  const auto v = Linspace(0.1, 0.7, 7);
  ASSERT_EQ(v.size(), 7u);
  EXPECT_EQ(v.front(), 0.1);
  EXPECT_EQ(v.back(), 0.7);
  EXPECT_NEAR(v[3], 0.4, 1e-15);
  EXPECT_EQ(Linspace(3, 9, 1), std::vector<double>{3});
}

TEST(ValueForms, LogspaceIsGeometricFromStartToStop) {
  const auto v = Logspace(1e6, 1e9, 4);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v.front(), 1e6);
  EXPECT_NEAR(v[1], 1e7, 1e-6);
  EXPECT_NEAR(v[2], 1e8, 1e-5);
  EXPECT_EQ(v.back(), 1e9);
  const auto negative = Logspace(-1, -100, 3);
  EXPECT_NEAR(negative[1], -10, 1e-12);
}

TEST(ValueForms, LogspaceThroughZeroIsRefused) {
  EXPECT_THROW(Logspace(0, 10, 3), std::invalid_argument);
  EXPECT_THROW(Logspace(-1, 10, 3), std::invalid_argument);
}

TEST(ValueForms, RangeIncludesStopWhenReached) {
  EXPECT_EQ(Range(1, 7, 2), (std::vector<double>{1, 3, 5, 7}));
  EXPECT_EQ(Range(1, 8, 2), (std::vector<double>{1, 3, 5, 7}));
  const auto tenths = Range(0, 1, 0.1);  // 10 steps of a step that is not exact in binary
  ASSERT_EQ(tenths.size(), 11u);
  EXPECT_EQ(tenths.back(), 1.0);
  EXPECT_EQ(Range(10, 4, -3), (std::vector<double>{10, 7, 4}));
}

TEST(ValueForms, RangeRefusesZeroOrWrongWaySteps) {
  EXPECT_THROW(Range(0, 1, 0), std::invalid_argument);
  EXPECT_THROW(Range(0, 1, -0.1), std::invalid_argument);
}

TEST(ValueForms, CountsMustBeWholeAndPositive) {
  EXPECT_THROW(Linspace(0, 1, 0), std::invalid_argument);
  EXPECT_THROW(Linspace(0, 1, 2.5), std::invalid_argument);
  EXPECT_THROW(Logspace(1, 2, -1), std::invalid_argument);
}

}  // namespace
}  // namespace studyrun::study

namespace studyrun::study {
namespace {

TEST(ValueForms, PointsAUserWouldWriteAsShortDecimalsAreThoseDoubles) {
  // linspace 0.1..0.75 in 14 steps of 0.05: 0.3 is stored as the double of
  // "0.3" (plain double arithmetic gives 0.30000000000000004), so that
  // WHERE rotor_contact_location = 0.3 finds it.
  const auto l = Linspace(0.1, 0.75, 14);
  EXPECT_EQ(l[4], 0.3);
  EXPECT_EQ(l[9], 0.55);
  const auto r = Range(0, 1, 0.1);
  ASSERT_EQ(r.size(), 11u);
  for (int i = 0; i <= 10; ++i) EXPECT_EQ(r[static_cast<size_t>(i)], std::stod(fmt::format("{}", i / 10.0))) << i;
  const auto g = Logspace(1e-4, 1, 5);
  EXPECT_EQ(g[1], 1e-3);
  EXPECT_EQ(g[2], 1e-2);
  // Points that are not short decimals move by at most 5e-16 of themselves.
  const auto third = Linspace(0, 1, 4);
  EXPECT_NEAR(third[1], 1.0 / 3, 5e-16);
}

}  // namespace
}  // namespace studyrun::study
