// Bearing and seal coefficients tabulated against running speed: the PCHIP
// interpolant (engine/model/pchip.h) against hand-worked values and its
// shape rules, and a tabulated rotor's modes at a table speed against the
// same rotor given that row's constants.
#include <cmath>
#include <algorithm>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "engine/common/units.h"
#include "engine/model/bearing_coefficients.h"
#include "engine/model/pchip.h"
#include "engine/model/two_plane.h"

namespace studyrun::model {
namespace {

TEST(Pchip, HandWorkedThreePointValues) {
  // x = (0, 1, 2), y = (0, 1, 4): secants 1 and 3; the interior slope is the
  // weighted harmonic mean 6 / (3/1 + 3/3) = 1.5; the ends' three-point
  // estimates are (3 * 1 - 3) / 2 = 0 and (3 * 3 - 1) / 2 = 4. Hermite at
  // the midpoints: 0.5 - 0.125 * 1.5 = 0.3125 and 0.5 + 0.125 * 1.5 + 2 - 0.5.
  const std::vector<double> x = {0, 1, 2}, y = {0, 1, 4};
  const auto d = PchipSlopes(x, y);
  EXPECT_DOUBLE_EQ(d[0], 0);
  EXPECT_DOUBLE_EQ(d[1], 1.5);
  EXPECT_DOUBLE_EQ(d[2], 4);
  EXPECT_DOUBLE_EQ(PchipAt(x, y, d, 0.5), 0.3125);
  EXPECT_DOUBLE_EQ(PchipAt(x, y, d, 1.5), 2.1875);
  for (size_t k = 0; k < x.size(); ++k) EXPECT_DOUBLE_EQ(PchipAt(x, y, d, x[k]), y[k]);
}

TEST(Pchip, ExactForLinearDataAndNeverOvershootsAStep) {
  const std::vector<double> x = {1000, 2500, 3000, 6000};
  std::vector<double> line;
  for (double s : x) line.push_back(2e7 + 3e3 * s);
  const auto d = PchipSlopes(x, line);
  for (double t = 1000; t <= 6000; t += 137) EXPECT_NEAR(PchipAt(x, line, d, t), 2e7 + 3e3 * t, 1e-6);
  // A step (flat, jump, flat): monotone data give a monotone interpolant
  // inside the data's range (a cubic spline would ring).
  const std::vector<double> step = {1, 1, 5, 5};
  const auto ds = PchipSlopes(x, step);
  double previous = 1;
  for (double t = 1000; t <= 6000; t += 10) {
    const double v = PchipAt(x, step, ds, t);
    EXPECT_GE(v, 1 - 1e-12);  // to round-off of the Hermite basis
    EXPECT_LE(v, 5 + 1e-12);
    EXPECT_GE(v, previous - 1e-12);
    previous = v;
  }
}

Bearing Tabulated(double z, bool hold) {
  Bearing b;
  b.location = z;
  Bearing::Table t;
  t.speeds_rpm = {1000, 3000, 6000};
  // stiffness, damping, kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy
  t.values = {{0, 0, 0.8e6, 1e5, -1e5, 0.6e6, 300, 0, 0, 250},
              {0, 0, 1.0e6, 2e5, -2e5, 0.8e6, 280, 10, -10, 240},
              {0, 0, 1.3e6, 4e5, -3e5, 1.1e6, 250, 20, -20, 220}};
  t.hold = hold;
  b.kxx = 0.8e6;  // the builder leaves the first row in the record's fields
  b.kxy = 1e5;
  b.kyx = -1e5;
  b.kyy = 0.6e6;
  b.cxx = 300;
  b.cyy = 250;
  b.table = t;
  return b;
}

TEST(BearingTable, RowsHoldAndRefusal) {
  const Bearing refuse = Tabulated(0, false), hold = Tabulated(0, true);
  EXPECT_FALSE(IsIsotropic(refuse));  // a table is the two-plane model's
  const SupportCoefficients at = CoefficientsAt(refuse, 3000);
  EXPECT_DOUBLE_EQ(at.k(0, 0), 1.0e6);
  EXPECT_DOUBLE_EQ(at.k(0, 1), 2e5);
  EXPECT_DOUBLE_EQ(at.c(1, 0), -10);
  const double between = CoefficientsAt(refuse, 2000).k(1, 1);
  EXPECT_GT(between, 0.6e6);
  EXPECT_LT(between, 0.8e6);
  EXPECT_THROW(CoefficientsAt(refuse, 500), std::invalid_argument);
  EXPECT_NE(CheckTableCovers(refuse, 7000).find("covers 1000 to 6000 rpm, not 7000 rpm"), std::string::npos);
  EXPECT_DOUBLE_EQ(CoefficientsAt(hold, 500).k(0, 0), 0.8e6);
  EXPECT_DOUBLE_EQ(CoefficientsAt(hold, 9000).k(1, 1), 1.1e6);
  EXPECT_TRUE(CheckTableCovers(hold, 9000).empty());
}

// A table's end speed back from rad/s (the two-plane model's spin) is a
// rounding off the end: still the end row, not a refusal (a modal speed of
// 1000 rpm on a 1000-6000 rpm table failed its case).
TEST(BearingTable, EndSpeedThroughRadiansPerSecondIsTheEndRow) {
  const Bearing refuse = Tabulated(0, false);
  const double two_pi = 6.283185307179586;
  const double low = 1000 * two_pi / 60 * 60 / two_pi, high = 6000 * two_pi / 60 * 60 / two_pi;
  EXPECT_TRUE(CheckTableCovers(refuse, std::nextafter(1000.0, 0.0)).empty());
  EXPECT_TRUE(CheckTableCovers(refuse, std::nextafter(6000.0, 1e9)).empty());
  EXPECT_DOUBLE_EQ(CoefficientsAt(refuse, low).k(0, 0), 0.8e6);
  EXPECT_DOUBLE_EQ(CoefficientsAt(refuse, high).k(1, 1), 1.1e6);
  EXPECT_EQ(CoefficientsAt(refuse, std::nextafter(1000.0, 0.0)).k(0, 1), 1e5);
  EXPECT_FALSE(CheckTableCovers(refuse, 999.99).empty());
}

TEST(BearingTable, ModesAtATableSpeedAreThoseOfThatRowsConstants) {
  FiniteElementRotor fe;
  fe.density = 7810;
  fe.youngs_modulus = 2.11e11;
  fe.shear_modulus = 8.12e10;
  fe.sections = {{1.5, 0.05, 0, 6}};
  fe.disks = {{0.5, 32.59, 0.3296, 0.1781}, {1.0, 51.53, 0.8051, 0.4236}};
  fe.modes = 4;
  fe.damping_ratio = {0};
  fe.gyroscopic = true;
  fe.contact_location = fe.imbalance_location = 0.5;
  FiniteElementRotor constant = fe;
  fe.bearings = {Tabulated(0, false), Tabulated(1.5, false)};
  Bearing row;
  row.kxx = 1.3e6;
  row.kxy = 4e5;
  row.kyx = -3e5;
  row.kyy = 1.1e6;
  row.cxx = 250;
  row.cxy = 20;
  row.cyx = -20;
  row.cyy = 220;
  Bearing left = row, right = row;
  left.location = 0;
  right.location = 1.5;
  constant.bearings = {left, right};
  const double spin = RpmToRadS(6000);
  const auto tabulated = TwoPlaneRotor(fe).WhirlModes(spin, 6);
  const auto reference = TwoPlaneRotor(constant).WhirlModes(spin, 6);
  ASSERT_EQ(tabulated.size(), reference.size());
  for (size_t i = 0; i < reference.size(); ++i) {
    EXPECT_EQ(tabulated[i].whirl, reference[i].whirl) << i;
    EXPECT_NEAR(tabulated[i].frequency_hz / reference[i].frequency_hz, 1, 1e-10) << i;
    EXPECT_NEAR(tabulated[i].damping_ratio, reference[i].damping_ratio, 1e-10) << i;
  }
  EXPECT_THROW(TwoPlaneRotor(fe).WhirlModes(RpmToRadS(7000), 6), std::invalid_argument);
}

}  // namespace
}  // namespace studyrun::model
