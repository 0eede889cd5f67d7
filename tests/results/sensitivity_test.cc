// Sobol indices through the estimator studyrun sensitivity uses, on the
// Ishigami function (Ishigami & Homma 1990), whose indices are known.
#include "engine/results/sensitivity.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/study/sampling.h"

namespace studyrun::results {
namespace {

double Ishigami(double x1, double x2, double x3) {
  return std::sin(x1) + 7 * std::sin(x2) * std::sin(x2) + 0.1 * std::pow(x3, 4) * std::sin(x1);
}

std::vector<double> IshigamiOutputs(size_t n) {
  const auto u = study::UnitDesign(study::SampleMethod::kSaltelli, n, 3, 0);
  std::vector<double> f;
  for (size_t k = 0; k < u.size() / 3; ++k) {
    auto x = [&](size_t j) { return study::MapToRange(u[k * 3 + j], -M_PI, M_PI, false); };
    f.push_back(Ishigami(x(0), x(1), x(2)));
  }
  return f;
}

TEST(SobolIndices, IshigamiReachesItsKnownIndices) {
  // a = 7, b = 0.1: V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2.
  const double a = 7, b = 0.1, pi4 = std::pow(M_PI, 4);
  const double v1 = 0.5 * std::pow(1 + b * pi4 / 5, 2), v2 = a * a / 8, v13 = b * b * pi4 * pi4 * (1.0 / 18 - 1.0 / 50);
  const double v = v1 + v2 + v13;
  const double s[3] = {v1 / v, v2 / v, 0}, st[3] = {(v1 + v13) / v, v2 / v, v13 / v};
  const auto r = SobolIndices(IshigamiOutputs(8192), 3);
  ASSERT_EQ(r.indices.size(), 3u);
  EXPECT_NEAR(r.variance, v, 0.02 * v);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.indices[i].first, s[i], 0.02) << i;
    EXPECT_NEAR(r.indices[i].total, st[i], 0.02) << i;
    // The intervals bracket the estimate and are narrow at this N.
    EXPECT_LE(r.indices[i].first_low, r.indices[i].first);
    EXPECT_GE(r.indices[i].first_high, r.indices[i].first);
    EXPECT_LT(r.indices[i].total_high - r.indices[i].total_low, 0.08) << i;
  }
}

TEST(SobolIndices, ConvergesAsTheBaseCountGrows) {
  const double truth = 0.3139;  // S_1
  const double coarse = std::abs(SobolIndices(IshigamiOutputs(256), 3).indices[0].first - truth);
  const double fine = std::abs(SobolIndices(IshigamiOutputs(16384), 3).indices[0].first - truth);
  EXPECT_LT(fine, 0.01);
  EXPECT_LT(fine, coarse + 1e-3);
}

TEST(SobolIndices, RowsWithAMissingOutputAreLeftOut) {
  auto f = IshigamiOutputs(1024);
  f[5] = NAN;  // an A row
  f[3 * 1024 + 7] = NAN;  // an AB_2 row
  const auto r = SobolIndices(f, 3);
  EXPECT_EQ(r.rows, 1022u);
  EXPECT_THROW(SobolIndices(std::vector<double>(5 * 4, 1.0), 3), std::invalid_argument);  // no variance
}

}  // namespace
}  // namespace studyrun::results
