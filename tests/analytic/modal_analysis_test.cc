// The modal analysis (analyses.modal): the iterative solver against the dense
// solve of every eigenvalue, log decrements against their definition (the
// ratio of successive peaks of an independently integrated free decay),
// critical speeds against the Jeffcott closed form, and mode shapes against
// a pinned-pinned beam's sin(k pi z / L).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "engine/analytic/modal_analysis.h"
#include "engine/common/units.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/paper_models.h"
#include "engine/model/model.h"
#include "engine/model/rotor_stations.h"
#include "engine/model/whirl_modes.h"
#include "tests/analytic/rotor_examples.h"

namespace studyrun::analytic {
namespace {

using model::WhirlSolver;

void ExpectSameModes(const model::WhirlSolution& a, const model::WhirlSolution& b, const std::string& what) {
  for (const auto& [x, y] : {std::pair{&a.forward, &b.forward}, std::pair{&a.backward, &b.backward}}) {
    ASSERT_EQ(x->size(), y->size()) << what;
    for (size_t k = 0; k < x->size(); ++k) {
      EXPECT_NEAR((*x)[k].FrequencyHz(), (*y)[k].FrequencyHz(), 1e-9 * (*y)[k].FrequencyHz()) << what << " k " << k + 1;
      EXPECT_NEAR((*x)[k].DampingRatio(), (*y)[k].DampingRatio(), 1e-9) << what << " k " << k + 1;
    }
  }
}

// The Arnoldi path is the one taken, and it finds what the dense solve finds:
// light and heavy bearing damping, at rest and spinning fast, few and many modes.
TEST(ModalSolver, ArnoldiAgreesWithTheDenseSolve) {
  for (double c : {40.0, 3000.0})
    for (int count : {2, 4, 8}) {
      const auto m = examples::TwoDiskRotor(45, c);
      const auto full = model::MakeFullModalModel(m.rotor, count);
      for (double rpm : {0.0, 3000.0, 12000.0}) {
        const double w = RpmToRadS(rpm);
        const auto fast = model::SolveWhirlModes(full.modal, w, count, false);
        const auto dense = model::SolveWhirlModes(full.modal, w, count, false, WhirlSolver::kDense);
        EXPECT_TRUE(fast.iterative) << "c " << c << " count " << count << " rpm " << rpm;
        EXPECT_FALSE(dense.iterative);
        ExpectSameModes(fast, dense, "c " + std::to_string(c) + " count " + std::to_string(count) + " rpm " + std::to_string(rpm));
      }
    }
}

// Eigenvectors of the iteration are those of the dense solve (up to a complex scale).
TEST(ModalSolver, ArnoldiVectorsAreTheDenseOnes) {
  const auto m = examples::TwoDiskRotor(45);
  const auto full = model::MakeFullModalModel(m.rotor, 4);
  const double w = RpmToRadS(9000);
  const auto fast = model::SolveWhirlModes(full.modal, w, 4, true);
  const auto dense = model::SolveWhirlModes(full.modal, w, 4, true, WhirlSolver::kDense);
  ASSERT_TRUE(fast.iterative);
  for (size_t k = 0; k < 4; ++k) {
    const Eigen::VectorXcd& a = fast.forward[k].eta;
    const Eigen::VectorXcd& b = dense.forward[k].eta;
    const double alignment = std::abs(a.dot(b)) / (a.norm() * b.norm());  // |cos| of the angle between them
    EXPECT_NEAR(alignment, 1.0, 1e-9) << "forward " << k + 1;
  }
}

// The modal analysis of a small model (the dense path) and a large one (the
// iteration) agree with the dense reference through EvaluateModal too.
TEST(ModalAnalysis, ModesAndCriticalSpeedsDoNotDependOnTheSolver) {
  const auto m = examples::TwoDiskRotor(45);
  ModalConfig fast;
  for (int i = 0; i <= 24; ++i) fast.speeds_rpm.push_back(500.0 * i);
  fast.modes = 4;
  ModalConfig dense = fast;
  dense.solver = WhirlSolver::kDense;
  const auto a = EvaluateModal(fast, m), b = EvaluateModal(dense, m);
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (size_t i = 0; i < a.modes.size(); ++i) {
    EXPECT_NEAR(a.modes[i].frequency_hz, b.modes[i].frequency_hz, 1e-9 * b.modes[i].frequency_hz);
    EXPECT_NEAR(a.modes[i].log_decrement, b.modes[i].log_decrement, 1e-8);
  }
  ASSERT_EQ(a.critical_speeds.size(), 2u);  // modes 1 and 2 cross 1x below 12000 rpm
  ASSERT_EQ(b.critical_speeds.size(), 2u);
  for (size_t i = 0; i < 2; ++i) EXPECT_NEAR(a.critical_speeds[i].speed_rpm, b.critical_speeds[i].speed_rpm, 1e-6);
}

// A critical speed is where that forward mode's frequency equals the speed.
TEST(ModalAnalysis, ACriticalSpeedIsOnTheOneTimesLine) {
  const auto m = examples::TwoDiskRotor(28);
  ModalConfig c;
  for (int i = 0; i <= 48; ++i) c.speeds_rpm.push_back(250.0 * i);
  c.modes = 4;
  const auto r = EvaluateModal(c, m);
  ASSERT_FALSE(r.critical_speeds.empty());
  const auto full = model::MakeFullModalModel(m.rotor, 4);
  for (const auto& cs : r.critical_speeds) {
    const auto at = model::SolveWhirlModes(full.modal, RpmToRadS(cs.speed_rpm), 4, false, WhirlSolver::kDense);
    const auto& mode = at.forward[static_cast<size_t>(cs.k - 1)];
    EXPECT_NEAR(mode.FrequencyHz() * 60, cs.speed_rpm, 1e-8 * cs.speed_rpm) << "k " << cs.k;
    EXPECT_NEAR(mode.DampingRatio(), cs.damping_ratio, 1e-9);
  }
}

// Jeffcott: the critical speed is sqrt(k/m) undamped, omega_n sqrt(1 - zeta^2) damped.
TEST(ModalAnalysis, JeffcottCriticalSpeedIsItsNaturalFrequency) {
  const double mass = 1171, k = 2.832e5;
  for (double zeta : {0.0, 0.05, 0.3}) {
    const double c = 2 * zeta * std::sqrt(k * mass);
    ModalConfig config;
    config.speeds_rpm = {0, 100, 200, 300};
    config.modes = 1;
    const auto r = EvaluateModal(config, examples::Jeffcott(mass, k, c));
    ASSERT_EQ(r.critical_speeds.size(), 1u) << zeta;
    const double expected = RadSToRpm(std::sqrt(k / mass) * std::sqrt(1 - zeta * zeta));
    EXPECT_NEAR(r.critical_speeds[0].speed_rpm, expected, 1e-9 * expected) << zeta;
    EXPECT_NEAR(r.critical_speeds[0].damping_ratio, zeta, 1e-12) << zeta;
    EXPECT_EQ(r.critical_speeds[0].whirl, Whirl::kForward);
  }
}

// delta = ln(x_i / x_{i+1}) over successive peaks of the free decay of
// m x'' + c x' + k x = 0, integrated by classical Runge-Kutta (independent of
// the eigenvalue solve), equals the `log_decrement` of the modes.
TEST(ModalAnalysis, LogDecrementIsTheRatioOfSuccessivePeaks) {
  const double mass = 10, k = 4.0e4;
  for (double zeta : {0.01, 0.1, 0.4}) {
    const double c = 2 * zeta * std::sqrt(k * mass);
    ModalConfig config;
    config.speeds_rpm = {0};
    config.modes = 1;
    const auto r = EvaluateModal(config, examples::Jeffcott(mass, k, c));
    ASSERT_EQ(r.modes.size(), 2u);  // forward and backward at rest
    EXPECT_NEAR(r.modes[0].log_decrement, LogDecrement(zeta), 1e-12);
    // Integrate from x = 1, v = 0 and collect the maxima of x.
    const double h = 2 * kPi / std::sqrt(k / mass) / 20000;
    double x = 1, v = 0, previous = 0, before = 0;
    std::vector<double> peaks;
    auto accel = [&](double xx, double vv) { return -(c * vv + k * xx) / mass; };
    for (int step = 0; step < 200000 && peaks.size() < 3; ++step) {
      const double k1x = v, k1v = accel(x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
      before = previous;
      previous = x;
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      if (step > 1 && previous > before && previous >= x) {  // a maximum at the previous step: refine it by a parabola
        const double denom = before - 2 * previous + x;
        peaks.push_back(previous - 0.125 * (before - x) * (before - x) / denom);
      }
    }
    ASSERT_GE(peaks.size(), 2u) << zeta;
    EXPECT_NEAR(std::log(peaks[0] / peaks[1]), r.modes[0].log_decrement, 1e-6) << zeta;
  }
}

// A pinned-pinned beam's mode k is sin(k pi z / L) at every station; y lags
// x by 90 degrees in a forward mode and leads it in a backward one.
TEST(ModalAnalysis, BeamModeShapesAreSines) {
  const auto m = model::PaperSimpleShaft(3, 6.02);
  ModalConfig config;
  config.speeds_rpm = {0, 100};
  config.modes = 3;
  config.shapes = true;
  const auto r = EvaluateModal(config, m);
  ASSERT_EQ(r.shapes.size(), 2u * 6u * 21u);
  const double length = m.rotor.As<model::UniformBeamRotor>()->length;
  for (const auto& p : r.shapes) {
    const double expected = std::abs(std::sin(p.k * kPi * p.z / length));
    EXPECT_NEAR(p.x_amplitude, expected, 1e-9) << "k " << p.k << " z " << p.z;
    EXPECT_NEAR(p.y_amplitude, expected, 1e-9);
    if (expected < 1e-6) continue;
    EXPECT_NEAR(std::remainder(p.x_phase_deg, 180.0), 0.0, 1e-6);  // a standing shape: in phase or opposite
    const double lag = std::remainder(p.x_phase_deg - p.y_phase_deg, 360.0);
    EXPECT_NEAR(lag, p.whirl == Whirl::kForward ? 90.0 : -90.0, 1e-6) << "k " << p.k << " z " << p.z;
  }
}

// The shapes of a finite-element rotor are normalised (largest amplitude 1,
// phase 0 there) and read at its mesh nodes; opt-in.
TEST(ModalAnalysis, FiniteElementShapesAreNormalisedAndOptIn) {
  const auto m = examples::TwoDiskRotor(28);
  ModalConfig config;
  config.speeds_rpm = {6000};
  config.modes = 2;
  EXPECT_TRUE(EvaluateModal(config, m).shapes.empty());
  config.shapes = true;
  const auto r = EvaluateModal(config, m);
  const auto nodes = model::MakeFullModalModel(m.rotor, 2).station_z.size();
  ASSERT_EQ(r.shapes.size(), 4 * nodes);
  for (size_t mode = 0; mode < 4; ++mode) {
    double largest = 0;
    for (size_t i = 0; i < nodes; ++i) largest = std::max(largest, r.shapes[mode * nodes + i].x_amplitude);
    EXPECT_NEAR(largest, 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(r.shapes[mode * nodes].z, 0.0);
    EXPECT_NEAR(r.shapes[mode * nodes + nodes - 1].z, 0.56, 1e-12);
  }
}

// The two-plane model (anisotropic bearings): undamped and without gyroscopic
// moments, each mode moves in x alone or in y alone at a natural frequency of
// the rotor on isotropic kxx or kyy supports (the one-plane model): those are
// its critical speeds, each crossing found between the grid's speeds; its
// shapes are line orbits, normalised to 1.
TEST(ModalAnalysis, TwoPlaneCriticalSpeedsAndShapesOfUncoupledPlanes) {
  model::Model m = examples::TwoDiskRotor(20, 0, 0, false);
  model::Model in_x = m, in_y = m;
  in_x.rotor.As<model::FiniteElementRotor>()->bearings = {{0.0, 2e6, 0}, {0.56, 2e6, 0}};
  in_y.rotor.As<model::FiniteElementRotor>()->bearings = {{0.0, 5e5, 0}, {0.56, 5e5, 0}};
  auto& fe = *m.rotor.As<model::FiniteElementRotor>();
  fe.bearings = {{0.0}, {0.56}};
  for (auto& b : fe.bearings) b.kxx = 2e6, b.kyy = 5e5;
  std::vector<double> expected_rpm;
  for (const auto* r : {&in_x, &in_y})
    for (const auto& mode : model::MakeFullModalModel(r->rotor, 2).modal.modes)
      expected_rpm.push_back(mode.natural_frequency * 60 / kTwoPi);
  std::sort(expected_rpm.begin(), expected_rpm.end());
  ModalConfig config;
  config.speeds_rpm = {0, 1500, 3000, 4500, 6000, 7500, 9000};
  config.modes = 2;
  const auto r = EvaluateModal(config, m);
  std::vector<double> got;
  for (const auto& c : r.critical_speeds) {
    EXPECT_EQ(c.whirl, Whirl::kForward);  // line orbits count as forward
    EXPECT_NEAR(c.damping_ratio, 0, 1e-9);
    got.push_back(c.speed_rpm);
  }
  std::sort(got.begin(), got.end());
  ASSERT_EQ(got.size(), 2u) << "k = 1 and 2 below 9000 rpm";
  EXPECT_LT(expected_rpm[1], 9000);
  for (size_t i = 0; i < 2; ++i) EXPECT_NEAR(got[i] / expected_rpm[i], 1, 1e-9) << i;
  config.speeds_rpm = {3000};
  config.shapes = true;
  const auto shaped = EvaluateModal(config, m);
  const size_t nodes = model::MakeFullModalModel(m.rotor, 2).station_z.size();
  ASSERT_EQ(shaped.shapes.size(), shaped.modes.size() * nodes);
  for (size_t mode = 0; mode < shaped.modes.size(); ++mode) {
    double largest = 0, x = 0, y = 0;
    for (size_t i = 0; i < nodes; ++i) {
      const auto& p = shaped.shapes[mode * nodes + i];
      largest = std::max({largest, p.x_amplitude, p.y_amplitude});
      x = std::max(x, p.x_amplitude);
      y = std::max(y, p.y_amplitude);
    }
    EXPECT_NEAR(largest, 1.0, 1e-12);
    EXPECT_LT(std::min(x, y), 1e-9) << "mode " << mode << ": a line orbit";
  }
}

// A gyroscopic rotor on anisotropic bearings: a backward mode falls with
// speed and can cross 1x only if it reaches it; the forward crossings are
// where the forward mode's frequency equals the speed, checked on the grid's
// modes themselves (the refined speed's gap closes).
TEST(ModalAnalysis, TwoPlaneCrossingsCloseTheirGap) {
  model::Model m = examples::TwoDiskRotor(20, 40, 0.01, true);
  auto& fe = *m.rotor.As<model::FiniteElementRotor>();
  fe.bearings = {{0.0}, {0.56}};
  for (auto& b : fe.bearings) b.kxx = 2e6, b.kyy = 8e5, b.cxx = b.cyy = 40;
  ModalConfig config;
  for (double rpm = 0; rpm <= 12000; rpm += 1000) config.speeds_rpm.push_back(rpm);
  config.modes = 3;
  const auto r = EvaluateModal(config, m);
  ASSERT_FALSE(r.critical_speeds.empty());
  for (const auto& c : r.critical_speeds) {
    ModalConfig at = config;
    at.speeds_rpm = {c.speed_rpm};
    const auto there = EvaluateModal(at, m);
    bool found = false;
    for (const auto& p : there.modes)
      if (p.whirl == c.whirl && p.k == c.k) {
        EXPECT_NEAR(p.frequency_hz, c.speed_rpm / 60, 1e-6 * c.speed_rpm / 60) << c.k;
        found = true;
      }
    EXPECT_TRUE(found);
  }
}

TEST(ModalAnalysis, LogDecrementClosedForm) {
  EXPECT_DOUBLE_EQ(LogDecrement(0), 0);
  EXPECT_NEAR(LogDecrement(0.1), 2 * kPi * 0.1 / std::sqrt(0.99), 1e-15);
}

}  // namespace
}  // namespace studyrun::analytic
