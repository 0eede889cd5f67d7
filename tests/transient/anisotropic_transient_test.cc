// The transient on anisotropic supports (issue 22): its equations of motion
// hold the elliptical steady state of the directional system, and its whip
// frequency is compared with the directional analytic one, the difference
// against the analytic result's anisotropy_coupling.
#include <cmath>
#include <complex>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "engine/analytic/analysis.h"
#include "engine/model/directional_system.h"
#include "engine/model/paper_models.h"
#include "engine/transient/rub_system.h"
#include "engine/transient/simulate.h"
#include "tests/test_support.h"

namespace studyrun::transient {
namespace {

// The paper's simple shaft on soft damped bearings kxx = k (1 + e), kyy =
// k (1 - e), k = 2e5 N/m (tests/analytic/anisotropic_supports_test.cc).
model::Model SoftAnisotropicShaft(double e) {
  model::Model m = testing::StiffContact(model::PaperSimpleShaftFe(4, 6.02, 24, model::BeamTheory::kEulerBernoulli, 0.02));
  for (size_t i = 0; i < 2; ++i) {
    model::Bearing b{i == 0 ? 0.0 : 12.04};
    if (e == 0) {
      b.stiffness = 2e5;
      b.damping = 2e3;
    } else {
      b.kxx = 2e5 * (1 + e);
      b.kyy = 2e5 * (1 - e);
      b.cxx = b.cyy = 2e3;
    }
    testing::Fe(m.rotor).bearings[i] = b;
  }
  return m;
}

TEST(AnisotropicTransient, TheEquationsOfMotionHoldTheDirectionalSteadyState) {
  // No contact (a clearance of 1 m) and an imbalance at constant speed w:
  // eta = A e^{jwt} + B e^{-jwt} with (A, conj B) from the directional system
  // (model/directional_system.h, itself checked against the physical
  // two-plane matrices) must have eta'' = -w^2 eta in Derivative at any t.
  model::Model m = SoftAnisotropicShaft(0.3);
  auto& fe = testing::Fe(m.rotor);
  fe.bearings[1].kxy = 5e4;
  fe.bearings[1].kyx = -8e4;
  fe.bearings[0].cxy = 400;
  fe.gyroscopic = true;
  fe.disks = {{6.02, 400, 150, 75}};
  m.contact.clearance = 1;
  m.rotor.imbalance = 0.1;
  const model::ModalRotor rotor = model::MakeModalRotor(m.rotor);
  ASSERT_TRUE(rotor.Anisotropic());
  const double w = 11.0;  // rad/s, between the split first modes
  const RubSystem system(MakeRubModel(m, rotor), {w, 0, false});
  const int n = static_cast<int>(rotor.modes.size());
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(2 * n);
  for (int i = 0; i < n; ++i) rhs(i) = rotor.modes[static_cast<size_t>(i)].shape_at_imbalance * m.rotor.imbalance * w * w;
  const Eigen::VectorXcd x = model::DirectionalSystem(rotor).At(w, w).partialPivLu().solve(rhs);
  const std::complex<double> j(0, 1);
  double forward = 0, backward = 0;
  for (double t : {0.0, 0.13, 0.4}) {
    State y = State::Zero(system.size()), dy = State::Zero(system.size());
    for (int i = 0; i < n; ++i) {
      const std::complex<double> a = x(i) * std::exp(j * w * t), b = std::conj(x(n + i)) * std::exp(-j * w * t);
      const std::complex<double> eta = a + b, rate = j * w * (a - b);
      y[2 * i] = eta.real();
      y[2 * i + 1] = eta.imag();
      y[2 * n + 2 * i] = rate.real();
      y[2 * n + 2 * i + 1] = rate.imag();
    }
    const int phi = system.size() - 2;
    y[phi] = w * t;
    y[phi + 1] = w;
    ASSERT_FALSE(system.InContact(y));
    system.Derivative(t, y, dy);
    double scale = 0;
    for (int i = 0; i < 2 * n; ++i) scale = std::max(scale, std::abs(w * w * y[i]));
    for (int i = 0; i < 2 * n; ++i) EXPECT_NEAR(dy[2 * n + i], -w * w * y[i], 1e-9 * scale) << t << " " << i;
  }
  for (int i = 0; i < n; ++i) {
    forward += std::abs(x(i));
    backward += std::abs(x(n + i));
  }
  EXPECT_GT(backward, 0.05 * forward);  // an elliptical orbit: the check sees the conjugate terms
}

TEST(AnisotropicTransient, WhipFrequencyDiffersFromTheDirectionalAnalyticOneByTheSquareOfTheCoupling) {
  // At 1.5 times the analytic onset, started on the analytic whip: the
  // isotropic rotor whips 1.0 % below the analytic frequency (the contact's
  // compliance and the finite friction); the anisotropic ones further below,
  // by an excess of 0.63 c^2 (c = anisotropy_coupling: 0.119 -> 0.9 %,
  // 0.333 -> 6.9 %), which the test bounds by c^2 (and from below by c^2 / 4, so that it holds the relation found).
  const model::Model iso = SoftAnisotropicShaft(0);
  const auto iso_analytic = analytic::EvaluateAnalytic({50, 0, {}}, iso);
  const auto iso_run = SimulateRun(iso, testing::TransientSettings(40, -*iso_analytic.whirl.whip_hz), 1.5 * *iso_analytic.onset_rpm);
  ASSERT_EQ(iso_run.regime, Regime::kBackwardWhip);
  const double baseline = -iso_run.precession_hz / *iso_analytic.whirl.whip_hz - 1;
  EXPECT_NEAR(baseline, -0.01, 0.005);
  for (double e : {0.1, 0.3}) {
    const model::Model m = SoftAnisotropicShaft(e);
    const auto a = analytic::EvaluateAnalytic({50, 0, {}}, m);
    ASSERT_TRUE(a.whirl.whip_hz && a.onset_rpm && a.anisotropy_coupling) << e;
    const auto r = SimulateRun(m, testing::TransientSettings(40, -*a.whirl.whip_hz), 1.5 * *a.onset_rpm);
    ASSERT_FALSE(r.failed) << r.error;
    EXPECT_EQ(r.regime, Regime::kBackwardWhip) << e;
    const double c = *a.anisotropy_coupling;
    const double excess = std::abs(-r.precession_hz / *a.whirl.whip_hz - 1 - baseline);
    EXPECT_LT(excess, c * c) << e << " coupling " << c;
    EXPECT_GT(excess, c * c / 4) << e << " coupling " << c;
  }
}

}  // namespace
}  // namespace studyrun::transient
