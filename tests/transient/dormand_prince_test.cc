// The Dormand-Prince 5(4) integrator with dense output and contact events,
// against a closed form.
#include "engine/transient/dormand_prince.h"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "engine/transient/rub_system.h"

namespace studyrun::transient {
namespace {

// A system the integrator must get right to its tolerance: an undamped
// oscillator, x'' = -w^2 x, with a fake "contact" when x > 0.5.
struct Oscillator {
  double w = 3.0;
  int size() const { return 2; }
  void Derivative(double, const State& y, State& dy) const {
    dy[0] = y[1];
    dy[1] = -w * w * y[0];
  }
  bool InContact(const State& y) const { return y[0] > 0.5; }
};

TEST(DormandPrince, MatchesTheClosedFormAndStopsAtEveryContactEvent) {
  const Oscillator osc;
  State y0(2);
  y0 << 1.0, 0.0;
  IntegratorOptions o;
  o.relative_tolerance = 1e-10;
  o.absolute_scale = State::Constant(2, 1e-12);
  o.max_step = 0.1;
  int crossings = 0;
  bool was_in = true;
  double worst_event_miss = 0;
  auto observer = [&](const DenseStep& d, const State& y) {
    const bool in = osc.InContact(y);
    if (in != was_in) {
      ++crossings;
      worst_event_miss = std::max(worst_event_miss, std::abs(y[0] - 0.5));
    }
    was_in = in;
    State mid;
    d.Eval(0.5, mid);
    EXPECT_NEAR(mid[0], std::cos(osc.w * (d.t0 + 0.5 * d.h)), 1e-7);
    return std::string();
  };
  const double t1 = 10.0;
  const auto out = IntegrateDormandPrince(osc, y0, 0.0, t1, o, observer);
  ASSERT_TRUE(out.ok) << out.error;
  EXPECT_NEAR(out.t_end, t1, 1e-12);
  // x = cos(3t) crosses 0.5 twice per period: 2 * 10 * 3 / (2 pi) = 9.5 -> 9 or 10.
  EXPECT_GE(crossings, 9);
  EXPECT_GE(out.events, crossings);  // a cut that lands a hair early is cut again
  EXPECT_LT(worst_event_miss, 1e-6);  // each step ends just past the crossing
}

}  // namespace
}  // namespace studyrun::transient
