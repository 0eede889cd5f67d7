// The space-filling designs of sweep.sample (engine/study/sampling.h).
#include "engine/study/sampling.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "engine/study/plan.h"
#include "engine/study/study_reader.h"
#include "tests/test_support.h"

namespace studyrun::study {
namespace {

TEST(Sobol, FirstPointsAreThePublishedSequence) {
  // Joe and Kuo's sequence (new-joe-kuo-6.21201), its zero point skipped, as Boost does.
  const double expected[][3] = {{0.5, 0.5, 0.5},      {0.75, 0.25, 0.25},     {0.25, 0.75, 0.75},
                                {0.375, 0.375, 0.625}, {0.875, 0.875, 0.125}, {0.625, 0.125, 0.875},
                                {0.125, 0.625, 0.375}};
  const auto x = UnitDesign(SampleMethod::kSobol, 7, 3, 0);
  for (size_t k = 0; k < 7; ++k)
    for (size_t j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(x[k * 3 + j], expected[k][j]) << k << "," << j;
}

TEST(Sobol, RaisingTheCountKeepsTheEarlierPointsAndTheSeedShiftsThem) {
  const auto small = UnitDesign(SampleMethod::kSobol, 100, 4, 7), large = UnitDesign(SampleMethod::kSobol, 1000, 4, 7);
  EXPECT_TRUE(std::equal(small.begin(), small.end(), large.begin()));
  EXPECT_NE(UnitDesign(SampleMethod::kSobol, 100, 4, 8), small);
  EXPECT_EQ(UnitDesign(SampleMethod::kSobol, 100, 4, 7), small);  // deterministic
}

TEST(LatinHypercube, HasOnePointInEveryStratumOfEveryAxis) {
  const size_t n = 50, d = 5;
  const auto x = UnitDesign(SampleMethod::kLatinHypercube, n, d, 3);
  for (size_t j = 0; j < d; ++j) {
    std::set<size_t> strata;
    for (size_t k = 0; k < n; ++k) strata.insert(static_cast<size_t>(std::floor(x[k * d + j] * n)));
    EXPECT_EQ(strata.size(), n) << "axis " << j;
  }
}

TEST(Designs, SobolAndHaltonAreMoreEvenThanRandomPoints) {
  for (size_t d : {2, 4}) {
    const double random = L2StarDiscrepancy(UnitDesign(SampleMethod::kRandom, 256, d, 1), d);
    EXPECT_LT(L2StarDiscrepancy(UnitDesign(SampleMethod::kSobol, 256, d, 1), d), 0.5 * random) << d;
    EXPECT_LT(L2StarDiscrepancy(UnitDesign(SampleMethod::kHalton, 256, d, 1), d), 0.5 * random) << d;
  }
}

TEST(Designs, EveryPointLiesInTheUnitCubeAndLogAxesStayInTheirRange) {
  for (auto m : {SampleMethod::kSobol, SampleMethod::kHalton, SampleMethod::kLatinHypercube, SampleMethod::kRandom,
                 SampleMethod::kSaltelli}) {
    const auto x = UnitDesign(m, 64, 3, 11);
    EXPECT_EQ(x.size(), DesignPoints(m, 64, 3) * 3);
    for (double u : x) {
      ASSERT_GE(u, 0) << ToString(m);
      ASSERT_LT(u, 1) << ToString(m);
      const double v = MapToRange(u, 1e7, 1e10, true);
      ASSERT_GE(v, 1e7 * (1 - 1e-15));
      ASSERT_LE(v, 1e10 * (1 + 1e-15));
    }
  }
}

TEST(Saltelli, HoldsABAndEachABi) {
  const size_t n = 8, d = 3;
  const auto x = UnitDesign(SampleMethod::kSaltelli, n, d, 0);
  ASSERT_EQ(x.size(), n * (d + 2) * d);
  auto at = [&](size_t block, size_t k, size_t j) { return x[(block * n + k) * d + j]; };
  for (size_t i = 0; i < d; ++i)
    for (size_t k = 0; k < n; ++k)
      for (size_t j = 0; j < d; ++j) EXPECT_EQ(at(2 + i, k, j), j == i ? at(1, k, j) : at(0, k, j));
  // No point twice (it would be one case twice), whatever the seed: the
  // unshifted Sobol sequence's first point is all 0.5, so A_0 = B_0 there.
  for (uint64_t seed : {0, 1, 7}) {
    const auto y = UnitDesign(SampleMethod::kSaltelli, 64, 2, seed);
    std::set<std::pair<double, double>> points;
    for (size_t k = 0; k < y.size() / 2; ++k) points.insert({y[2 * k], y[2 * k + 1]});
    EXPECT_EQ(points.size(), y.size() / 2) << seed;
  }
}

TEST(SampleStudy, PlansTheDesignTimesTheGridAndIsStableAcrossRereads) {
  const std::string dir = testing::TempDir("sample");
  const std::string file = dir + "/s.yaml";
  testing::WriteFile(file, "study: s\n" + testing::SimpleShaftModelYaml() +
                               "analyses:\n  analytic: {}\nsweep:\n  grid:\n    model.rotor.modes: [1, 7]\n"
                               "  sample:\n    method: halton\n    count: 10\n    seed: 5\n    axes:\n"
                               "      model.contact.friction: {range: [0.05, 0.4]}\n"
                               "      model.contact.stiffness: {range: [1.0e7, 1.0e10], scale: log}\n");
  const Study a = ReadStudyFile(file), b = ReadStudyFile(file);
  const Plan pa(a), pb(b);
  ASSERT_EQ(pa.size(), 20u);
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa.Hash(pa.Case(i)), pb.Hash(pb.Case(i)));
  std::set<std::string> hashes;
  for (size_t i = 0; i < pa.size(); ++i) hashes.insert(pa.Hash(pa.Case(i)));
  EXPECT_EQ(hashes.size(), 20u);
  std::filesystem::remove_all(dir);
}

TEST(SampleStudy, ARaisedSobolCountRunsOnlyTheNewPoints) {
  const std::string dir = testing::TempDir("sample-raise");
  auto write = [&](int count) {
    testing::WriteFile(dir + "/s.yaml", "study: s\n" + testing::SimpleShaftModelYaml() +
                                            "analyses:\n  analytic: {max_frequency_hz: 30}\nsweep:\n  sample:\n"
                                            "    method: sobol\n    count: " + std::to_string(count) +
                                            "\n    seed: 7\n    axes:\n      model.contact.friction: {range: [0.05, 0.4]}\n"
                                            "      model.stator.stiffness: {range: [1.0e6, 1.0e7], scale: log}\n");
  };
  write(16);
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --jobs 1", dir).exit_code, 0);
  write(64);
  const auto r = testing::RunStudyrun("run s.yaml --db s.db --jobs 2", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("64 cases planned, 16 already done, 48 run"), std::string::npos) << r.output;
  // The first 16 cases are the first 16 points of the larger design, in plan order.
  EXPECT_EQ(testing::QueryCount(dir + "/s.db", "SELECT count(*) FROM cases WHERE case_id <= 16 AND plan_index < 16"), 16);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace studyrun::study
