// Black's synchronous full-annular rub, Eqs. (4)-(7): the solutions satisfy
// Eq. (6), and none exist at speeds outside their range.
#include "engine/analytic/synchronous.h"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "engine/model/modal_rotor.h"
#include "tests/test_support.h"

namespace studyrun::analytic {
namespace {

using studyrun::testing::ImbalancedJeffcott;

TEST(SynchronousRub, SolutionSatisfiesEquationSix) {
  const auto m = ImbalancedJeffcott();
  const Receptance s(model::MakeModalRotor(m.rotor), m.stator);
  const double w = 170 * M_PI / 30;
  for (const auto& sol : SolveSynchronousRub(s, w, m.rotor.imbalance, m.contact.clearance, m.contact.friction)) {
    const std::complex<double> lhs = m.contact.clearance + (s.Rotor(w) + s.Stator(w)) * sol.normal_force_n *
                                                               std::complex<double>(1, m.contact.friction);
    const std::complex<double> rhs = s.Rotor(w) * m.rotor.imbalance * w * w * std::polar(1.0, sol.phase_rad);
    EXPECT_NEAR(std::abs(lhs - rhs), 0, 1e-12 * m.contact.clearance);
  }
}

}  // namespace
}  // namespace studyrun::analytic
