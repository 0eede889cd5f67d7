// Black's analysis on anisotropic and cross-coupled supports (issue 22): the
// directional receptance against a Jeffcott rotor's closed form and against
// the physical two-plane matrices of a finite-element rotor, and the
// isotropic limit of the analysis and of its trust indicator.
#include <cmath>
#include <complex>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "engine/analytic/analysis.h"
#include "engine/analytic/anisotropy_coupling.h"
#include "engine/analytic/directional_receptance.h"
#include "engine/analytic/receptance.h"
#include "engine/common/units.h"
#include "engine/model/directional_system.h"
#include "engine/model/fe_rotor.h"
#include "engine/model/paper_models.h"
#include "engine/model/two_plane.h"
#include "tests/test_support.h"

namespace studyrun::analytic {
namespace {

using C = std::complex<double>;

// The paper's simple shaft (4 modes, zeta 0.02) on two soft damped bearings,
// kxx = k (1 + e), kyy = k (1 - e), k = 2e5 N/m: the bearings carry a good
// part of the mode's stiffness, so their anisotropy shows.
model::Model SoftAnisotropicShaft(double e) {
  model::Model m = testing::StiffContact(model::PaperSimpleShaftFe(4, 6.02, 24, model::BeamTheory::kEulerBernoulli, 0.02));
  for (size_t i = 0; i < 2; ++i) {
    model::Bearing b{i == 0 ? 0.0 : 12.04};
    if (e == 0) {
      b.stiffness = 2e5;  // the isotropic shorthand: the one-plane model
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

// A one-mode rotor (mass m at the contact, mode shape 1/sqrt(m)) on supports
// of mean stiffness kf, anisotropy kb = (kx - ky)/2 and skew cross term q
// (kxy = q = -kyx, so k_f = kf - j q), damping c.
model::ModalRotor OneMassRotor(double m, double kf, double kb, double q, double c) {
  model::ModalRotor r;
  const double phi = 1 / std::sqrt(m);
  r.modes.push_back({std::sqrt(kf / m), phi, phi, c / (2 * std::sqrt(kf * m))});
  r.forward_stiffness = {C(0, -q / m)};
  r.forward_damping = {C(0)};
  r.backward_stiffness = {C(kb / m)};
  r.backward_damping = {C(0)};
  return r;
}

TEST(DirectionalReceptance, AMassOnUnequalSupportsIsItsClosedForm) {
  // m Z'' + c Z' + (kf - j q) Z + kb conj(Z) = F e^{-j Omega t}: with
  // d = kf - j q - m Omega^2 - j c Omega and e = kf + j q - m Omega^2 - j c Omega
  // (the conjugate of the e^{+j Omega t} equation's), Z = a_b F e^{-j Omega t} + a_fb conj(F) e^{j Omega t},
  //   a_b = e / (d e - kb^2),  a_fb = -kb / conj(d e - kb^2);
  // without the cross term a_b = d / ((kx - m Omega^2 - j c Omega)(ky - m Omega^2 - j c Omega)).
  const double m = 12, kx = 3.1e6, ky = 1.9e6, c = 900;
  const double kf = (kx + ky) / 2, kb = (kx - ky) / 2;
  for (double q : {0.0, 4e5}) {
    const DirectionalReceptance a(OneMassRotor(m, kf, kb, q, c), 0);
    for (double omega : {50.0, 390.0, 455.0, 520.0, 2000.0}) {
      const C d(kf - m * omega * omega, -q - c * omega), e(kf - m * omega * omega, q - c * omega);
      const C det = d * e - kb * kb;
      const DirectionalPair p = a.At(-omega, 0);
      EXPECT_NEAR(std::abs(p.direct / (e / det) - 1.0), 0, 1e-12) << q << " " << omega;
      EXPECT_NEAR(std::abs(p.coupling / (-kb / std::conj(det)) - 1.0), 0, 1e-12) << q << " " << omega;
      const DirectionalPair rolling = a.Rolling(omega);  // the eigenvalue expansion
      EXPECT_NEAR(std::abs(rolling.direct / (e / det) - 1.0), 0, 1e-10) << q << " " << omega;
      EXPECT_NEAR(std::abs(rolling.coupling / (-kb / std::conj(det)) - 1.0), 0, 1e-10) << q << " " << omega;
      if (q == 0) {
        const C by_axes = d / (C(kx - m * omega * omega, -c * omega) * C(ky - m * omega * omega, -c * omega));
        EXPECT_NEAR(std::abs(p.direct / by_axes - 1.0), 0, 1e-12);
      }
    }
  }
  // Isotropic (kb = 0): no coupling, and a_b is the one-plane 1 / d.
  const DirectionalReceptance iso(OneMassRotor(m, kf, 0, 0, c), 0);
  const DirectionalPair p = iso.At(-400, 0);
  EXPECT_EQ(p.coupling, C(0));
  EXPECT_NEAR(std::abs(p.direct * C(kf - m * 400 * 400, -c * 400) - 1.0), 0, 1e-13);
}

TEST(DirectionalReceptance, EqualsThePhysicalTwoPlaneSolveOfAFiniteElementRotor) {
  // Every mode of the mesh kept, no modal damping: the modal system is the
  // physical one, M q'' + (C + spin G) q' + K q = f (two_plane.h). A force
  // e^{j w t} at the contact node is f_x = cos w t, f_y = sin w t (phasors 1,
  // -j); x = Re(X e^{jwt}), y = Re(Y e^{jwt}) give Z = (X + jY)/2 e^{jwt} +
  // (conj X + j conj Y)/2 e^{-jwt}.
  model::Model m = SoftAnisotropicShaft(0.3);
  model::FiniteElementRotor& fe = testing::Fe(m.rotor);
  fe.sections[0].elements = 8;
  fe.damping_ratio = {0.0};
  fe.gyroscopic = true;
  fe.disks = {{6.02, 400, 150, 75}};
  fe.bearings[1].kxy = 6e4;
  fe.bearings[1].kyx = -9e4;
  fe.bearings[1].cxy = 300;
  fe.bearings[0].cyy = 5e3;
  fe.seals = {model::Bearing{9.0}};
  fe.seals[0].kxx = 1e4;
  fe.seals[0].kyy = 3e4;
  fe.seals[0].kyx = 2e4;
  fe.seals[0].cyx = -100;
  fe.seals[0].cxx = 50;
  const model::ModalRotor rotor = model::ReduceFiniteElementRotor(fe, /*all_modes=*/true);
  ASSERT_TRUE(rotor.Anisotropic());
  const model::DirectionalSystem system(rotor);
  const model::TwoPlaneMatrices physical = model::AssembleTwoPlane(fe);
  const int node = physical.mesh.NodeAt(fe.contact_location);
  const Eigen::Index n = static_cast<Eigen::Index>(rotor.modes.size());
  Eigen::VectorXd phi(n);
  for (Eigen::Index i = 0; i < n; ++i) phi(i) = rotor.modes[static_cast<size_t>(i)].shape_at_contact;
  for (double w : {-40.0, -13.0, -3.0, 7.0, 25.0})
    for (double spin : {0.0, 30.0}) {
      Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(2 * n);
      rhs.head(n) = phi.cast<C>();
      const Eigen::VectorXcd x = system.At(w, spin).partialPivLu().solve(rhs);
      const C direct = phi.cast<C>().dot(x.head(n)), coupling = std::conj(phi.cast<C>().dot(x.tail(n)));
      const Eigen::MatrixXcd a = (physical.stiffness - w * w * physical.mass).cast<C>() +
                                 C(0, w) * (physical.damping + spin * physical.gyroscopic).cast<C>();
      Eigen::VectorXcd f = Eigen::VectorXcd::Zero(a.rows());
      f(model::TwoPlaneDof(node, 0)) = 1;
      f(model::TwoPlaneDof(node, 2)) = C(0, -1);
      const Eigen::VectorXcd q = a.partialPivLu().solve(f);
      const C xs = q(model::TwoPlaneDof(node, 0)), ys = q(model::TwoPlaneDof(node, 2));
      const C j(0, 1);
      EXPECT_NEAR(std::abs(direct - (xs + j * ys) / 2.0) / std::abs(direct), 0, 1e-7) << w << " " << spin;
      EXPECT_NEAR(std::abs(coupling - (std::conj(xs) + j * std::conj(ys)) / 2.0) / std::abs(direct), 0, 1e-7)
          << w << " " << spin;
      EXPECT_GT(std::abs(coupling), 1e-3 * std::abs(direct));  // the check sees the coupling
    }
  // Along rolling (spin kappa Omega) the eigenvalue expansion is the dense solve.
  fe.damping_ratio = {0.01};
  const model::ModalRotor damped = model::ReduceFiniteElementRotor(fe);
  const double kappa = 0.02;
  const DirectionalReceptance d(damped, kappa);
  for (double omega : {1.0, 9.0, 14.0, 30.0, 80.0}) {
    const DirectionalPair sum = d.Rolling(omega), dense = d.At(-omega, kappa * omega);
    EXPECT_NEAR(std::abs(sum.direct - dense.direct) / std::abs(dense.direct), 0, 1e-10) << omega;
    EXPECT_NEAR(std::abs(sum.coupling - dense.coupling) / std::abs(dense.direct), 0, 1e-10) << omega;
  }
}

TEST(AnisotropicSupports, IsotropicEightCoefficientRecordsKeepTheOnePlaneResultBitForBit) {
  const model::Model shorthand = SoftAnisotropicShaft(0);
  model::Model eight = shorthand;
  for (auto& b : testing::Fe(eight.rotor).bearings) b = {b.location, 0, 0, 2e5, 0, 0, 2e5, 2e3, 0, 0, 2e3};
  EXPECT_FALSE(model::MakeModalRotor(eight.rotor).Anisotropic());
  const auto a = EvaluateAnalytic({50, 0, {}}, shorthand), b = EvaluateAnalytic({50, 0, {}}, eight);
  ASSERT_TRUE(a.whirl.whip_hz && b.whirl.whip_hz);
  EXPECT_EQ(*a.whirl.whip_hz, *b.whirl.whip_hz);
  EXPECT_EQ(a.whirl.bands.size(), b.whirl.bands.size());
  EXPECT_FALSE(a.anisotropy_coupling.has_value());
  EXPECT_FALSE(b.anisotropy_coupling.has_value());
}

TEST(AnisotropicSupports, TendingToIsotropicTheCouplingVanishesAndTheAnalysisBecomesTheIsotropicOne) {
  // kxx - kyy = 2 e k -> 0: the coupling |a_fb| / |S| falls in proportion to
  // e (measured: 1.19 e, 1.20 e, 1.20 e), the whip, the bands and the onset
  // tend to the isotropic ones as e^2 (measured: 0.22 e^2 for the whip).
  const auto iso = EvaluateAnalytic({50, 0, {}}, SoftAnisotropicShaft(0));
  ASSERT_TRUE(iso.whirl.whip_hz);
  ASSERT_EQ(iso.whirl.bands.size(), 2u);
  for (double e : {1e-1, 1e-2, 1e-3}) {
    const auto a = EvaluateAnalytic({50, 0, {}}, SoftAnisotropicShaft(e));
    ASSERT_TRUE(a.anisotropy_coupling && a.whirl.whip_hz && a.onset_rpm) << e;
    EXPECT_GT(*a.anisotropy_coupling, 1.0 * e);
    EXPECT_LT(*a.anisotropy_coupling, 1.4 * e);
    EXPECT_LT(std::abs(*a.whirl.whip_hz / *iso.whirl.whip_hz - 1), 0.5 * e * e) << e;
    EXPECT_LT(std::abs(*a.onset_rpm / *iso.onset_rpm - 1), 0.5 * e * e) << e;
    ASSERT_EQ(a.whirl.bands.size(), iso.whirl.bands.size());
    for (size_t k = 0; k < a.whirl.bands.size(); ++k) {
      EXPECT_LT(std::abs(a.whirl.bands[k].low_hz / iso.whirl.bands[k].low_hz - 1), 0.5 * e * e) << e;
      if (!iso.whirl.bands[k].clipped)
        EXPECT_LT(std::abs(a.whirl.bands[k].high_hz / iso.whirl.bands[k].high_hz - 1), 0.5 * e * e) << e;
    }
  }
}

TEST(AnisotropicSupports, TheSplitResonanceOfAModeIsNotThePinnedFrequency) {
  // kxx, kyy 1.3 k and 0.7 k split the first mode in two; between them Re S
  // dips below 0 briefly where the gap's orbit turns forward (|a_fb| > |S|).
  // The pinned frequency, and the whip below it, are those of the isotropic
  // rotor moved a little, not that dip.
  const auto iso = EvaluateAnalytic({50, 0, {}}, SoftAnisotropicShaft(0));
  const auto a = EvaluateAnalytic({50, 0, {}}, SoftAnisotropicShaft(0.3));
  ASSERT_TRUE(a.whirl.sign_change_hz && a.whirl.whip_hz);
  EXPECT_NEAR(*a.whirl.sign_change_hz / *iso.whirl.sign_change_hz, 1, 0.03);
  EXPECT_NEAR(*a.whirl.whip_hz / *iso.whirl.whip_hz, 1, 0.03);
  const model::Model m = SoftAnisotropicShaft(0.3);
  const Receptance s(model::MakeModalRotor(m.rotor), m.stator, m.contact.clearance / m.rotor.radius);
  EXPECT_GT(GapEllipticity(s, HzToRadS(1.55)), 1);  // inside the dip
  EXPECT_LT(GapEllipticity(s, HzToRadS(*a.whirl.whip_hz)), *a.anisotropy_coupling * (1 + 1e-12));
}

}  // namespace
}  // namespace studyrun::analytic
