// The analytic model on finite-element rotors: Table 1 through the FE path,
// and rotors whose modes couple (bearing damping, gyroscopic moments at the
// rolling speed) against direct solves of their matrices and a dense
// reference of Eq. (12).
#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "engine/analytic/analysis.h"
#include "engine/analytic/receptance.h"
#include "engine/analytic/whirl_bands.h"
#include "engine/model/fe_rotor.h"
#include "engine/model/paper_models.h"
#include "tests/analytic/dense_reference.h"
#include "tests/test_support.h"

namespace studyrun::analytic {
namespace {

constexpr double kTwoPi = 2 * M_PI;

TEST(CoupledRotor, TableOneThroughTheFiniteElementPath) {
  // The simple shaft as 40 Euler elements on 1e12 N/m bearings: the whip
  // frequencies of the uniform-beam closed form (Table 1) within 0.1 %.
  struct Row {
    int modes;
    double b, whip_hz;
  };
  for (const Row& row : {Row{1, 6.02, 8.2989}, Row{7, 6.02, 7.7766}, Row{1, 3.01, 6.2580}, Row{7, 3.01, 4.7612}}) {
    const model::Model m = model::PaperSimpleShaftFe(row.modes, row.b, 40);
    const AnalyticCaseResult r = EvaluateAnalytic({50, 0, {}}, m);
    ASSERT_TRUE(r.whirl.whip_hz.has_value()) << row.modes << " modes at " << row.b;
    EXPECT_NEAR(*r.whirl.whip_hz / row.whip_hz, 1, 1e-3) << row.modes << " modes at " << row.b;
  }
}

// A rotor whose modes couple: a disk, damped bearings of unequal stiffness,
// gyroscopic moments.
model::Model CoupledRotor() {
  model::Model m = model::PaperSimpleShaftFe(6, 3.01, 24, model::BeamTheory::kTimoshenko, 0.002);
  studyrun::testing::Fe(m.rotor).disks = {{7.5, 800, 300, 150}};
  studyrun::testing::Fe(m.rotor).bearings = {{0.3, 4e7, 3e4}, {11.7, 9e7, 1e5}};
  studyrun::testing::Fe(m.rotor).gyroscopic = true;
  return m;
}

// alpha(b, w; spin) of the modal matrices, solved directly.
std::complex<double> DirectAlpha(const model::ModalRotor& r, double w, double spin, bool cross = false) {
  const auto n = static_cast<Eigen::Index>(r.modes.size());
  Eigen::MatrixXcd a(n, n);
  Eigen::VectorXcd phi_b(n), phi_u(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto ui = static_cast<size_t>(i);
    phi_b(i) = r.modes[ui].shape_at_contact;
    phi_u(i) = r.modes[ui].shape_at_imbalance;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto uj = static_cast<size_t>(j);
      a(i, j) = std::complex<double>(w * spin * r.Gyroscopic(ui, uj), w * r.Damping(ui, uj));
    }
    a(i, i) += std::pow(r.modes[ui].natural_frequency, 2) - w * w;
  }
  return phi_b.transpose() * a.partialPivLu().solve(cross ? phi_u : phi_b);
}

TEST(CoupledRotor, BackwardReceptanceIsTheDirectSolveAlongRolling) {
  const model::Model m = CoupledRotor();
  const model::ModalRotor rotor = model::MakeModalRotor(m.rotor);
  ASSERT_FALSE(rotor.Uncoupled());
  const double kappa = m.contact.clearance / m.rotor.radius;
  const Receptance s(rotor, m.stator, kappa);
  for (double hz : {0.3, 2.0, 4.7, 9.9, 17.0, 33.0}) {
    const double omega = kTwoPi * hz;
    const auto expected = DirectAlpha(rotor, -omega, kappa * omega) + s.Stator(-omega);
    EXPECT_LT(std::abs(s.Backward(omega) - expected), 1e-10 * std::abs(expected)) << hz;
    // Synchronous whirl: precession = spin = w.
    EXPECT_LT(std::abs(s.Rotor(omega) - DirectAlpha(rotor, omega, omega)), 1e-10 * std::abs(DirectAlpha(rotor, omega, omega)));
    EXPECT_LT(std::abs(s.RotorCross(omega) - DirectAlpha(rotor, omega, omega, true)),
              1e-10 * std::abs(DirectAlpha(rotor, omega, omega, true)));
  }
}

TEST(CoupledRotor, AllModesReproduceTheFiniteElementDynamicStiffness) {
  // Kept to every mode, the reduction is exact: alpha is the contact entry of
  // (K - w^2 M + j w C + w spin G)^{-1} of the assembled model.
  model::Model m = CoupledRotor();
  const model::FeMatrices fe = model::Assemble(studyrun::testing::Fe(m.rotor));
  const model::ModalRotor all = model::ReduceFiniteElementRotor(studyrun::testing::Fe(m.rotor), /*all_modes=*/true);
  // Modal damping 0 here: the assembled model has only the bearings' damping.
  model::ModalRotor undamped_modes = all;
  for (auto& mode : undamped_modes.modes) mode.damping_ratio = 0;
  const int b = 2 * fe.mesh.NodeAt(studyrun::testing::Fe(m.rotor).contact_location);
  for (double hz : {1.0, 6.0, 25.0}) {
    const double w = -kTwoPi * hz, spin = 0.5 * kTwoPi * hz;
    const Eigen::MatrixXcd z = (fe.stiffness.Dense() - w * w * fe.mass.Dense()).cast<std::complex<double>>() +
                               std::complex<double>(0, w) * fe.damping.Dense().cast<std::complex<double>>() +
                               std::complex<double>(w * spin, 0) * fe.gyroscopic.Dense().cast<std::complex<double>>();
    Eigen::VectorXcd e = Eigen::VectorXcd::Zero(fe.dofs());
    e(b) = 1;
    const std::complex<double> expected = z.partialPivLu().solve(e)(b);
    EXPECT_LT(std::abs(DirectAlpha(undamped_modes, w, spin) - expected), 1e-8 * std::abs(expected)) << hz;
  }
}

TEST(CoupledRotor, BandsMatchADenseReferenceOfEquation12) {
  const model::Model m = CoupledRotor();
  const Receptance s(model::MakeModalRotor(m.rotor), m.stator, m.contact.clearance / m.rotor.radius);
  const WhirlAnalysis w = AnalyzeWhirl(s, m.contact.friction, 50.0);
  const auto dense = reference::DenseBands(
      [&](double hz) {
        const auto v = s.Backward(kTwoPi * hz);
        const double mu_star = -v.imag() / v.real();
        return v.real() < 0 && mu_star > 0 && mu_star <= m.contact.friction;
      },
      1e-3, 50.0, 400000);
  ASSERT_FALSE(dense.empty());
  ASSERT_EQ(w.bands.size(), dense.size());
  for (size_t k = 0; k < dense.size(); ++k) {
    EXPECT_NEAR(w.bands[k].low_hz, dense[k].first, 1e-7 * dense[k].first) << k;
    EXPECT_NEAR(w.bands[k].high_hz, dense[k].second, 1e-7 * dense[k].second) << k;
  }
}

TEST(CoupledRotor, GyroscopicsAlongRollingLowerTheBackwardResonances) {
  // Backward precession with forward spin: the disk's gyroscopic moment
  // softens the tilting modes, so the resonances the sampling uses drop.
  model::Model m = CoupledRotor();
  const double kappa = m.contact.clearance / m.rotor.radius;
  const model::ModalRotor with = model::MakeModalRotor(m.rotor);
  studyrun::testing::Fe(m.rotor).gyroscopic = false;
  const model::ModalRotor without = model::MakeModalRotor(m.rotor);
  const auto r_with = Receptance(with, m.stator, kappa).Resonances();
  const auto r_without = Receptance(without, m.stator, kappa).Resonances();
  ASSERT_EQ(r_with.size(), r_without.size());
  double lowered = 0;
  for (size_t i = 0; i + 1 < r_with.size(); ++i) lowered += r_without[i].frequency - r_with[i].frequency;
  EXPECT_GT(lowered, 0);
}

}  // namespace
}  // namespace studyrun::analytic
