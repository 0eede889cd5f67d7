// The two-plane model (engine/model/two_plane.h) against references it does
// not share code with: Friswell's example 5.9.2 as ROSS's tests print it, the
// closed form of a Jeffcott rotor on cross-coupled supports, a plain dense
// solve of its own physical matrices, and the one-plane complex model on
// isotropic rotors.
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "engine/common/units.h"
#include "engine/model/bearing_coefficients.h"
#include "engine/model/disk_geometry.h"
#include "engine/model/fe_rotor.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/two_plane.h"
#include "engine/model/whirl_modes.h"

namespace studyrun::model {
namespace {

// ross.materials.steel.
constexpr double kRho = 7810, kE = 2.11e11, kG = 8.12e10;

// ross DiskElement.from_geometry: m = rho pi w (do^2 - di^2) / 4,
// Ip = m (do^2 + di^2) / 8, Id = Ip / 2 + m w^2 / 12.
Disk DiskFromGeometry(double z, double width, double inner, double outer) {
  const double m = kRho * kPi * width * (outer * outer - inner * inner) / 4;
  const double ip = m * (outer * outer + inner * inner) / 8;
  return {z, m, ip, ip / 2 + m * width * width / 12};
}

Bearing General(double z, double kxx, double kxy, double kyx, double kyy, double cxx = 0, double cyy = 0) {
  Bearing b;
  b.location = z;
  b.kxx = kxx;
  b.kxy = kxy;
  b.kyx = kyx;
  b.kyy = kyy;
  b.cxx = cxx;
  b.cyy = cyy;
  return b;
}

// Friswell et al. (2010), examples 5.9.1-5.9.4: a 1.5 m steel shaft of 50 mm
// on bearings at its ends, disks (70 mm wide on a 50 mm bore, 280 and 350 mm
// outer diameter) at 0.5 m and 1 m; Timoshenko elements, gyroscopic moments.
FiniteElementRotor FriswellRotor(int elements, std::vector<Bearing> bearings) {
  FiniteElementRotor fe;
  fe.density = kRho;
  fe.youngs_modulus = kE;
  fe.shear_modulus = kG;
  fe.sections = {{1.5, 0.05, 0, elements}};
  fe.disks = {DiskFromGeometry(0.5, 0.07, 0.05, 0.28), DiskFromGeometry(1.0, 0.07, 0.05, 0.35)};
  fe.bearings = std::move(bearings);
  fe.modes = 4;
  fe.damping_ratio = {0};
  fe.gyroscopic = true;
  fe.contact_location = fe.imbalance_location = 0.5;
  return fe;
}

std::vector<double> SortedRadS(const std::vector<TwoPlaneMode>& modes) {
  std::vector<double> out;
  for (const auto& m : modes) out.push_back(kTwoPi * m.frequency_hz);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(TwoPlane, RossDiskFromGeometryTranscribed) {
  // ross DiskElement.from_geometry docstring: Ip = 0.32956362089137037.
  EXPECT_NEAR(DiskFromGeometry(0, 0.07, 0.05, 0.28).polar_inertia, 0.32956362089137037, 1e-15);
  // The engine's disks from geometry (disk_geometry.h): the same, of the
  // shaft's density or their own.
  Disk geometry{0.5};
  geometry.width = 0.07;
  geometry.inner_diameter = 0.05;
  geometry.outer_diameter = 0.28;
  EXPECT_TRUE(CheckDiskForms(geometry).empty());
  const Disk built = WithInertiasFromGeometry(geometry, kRho), reference = DiskFromGeometry(0.5, 0.07, 0.05, 0.28);
  EXPECT_DOUBLE_EQ(built.mass, reference.mass);
  EXPECT_DOUBLE_EQ(built.polar_inertia, 0.32956362089137037);
  EXPECT_DOUBLE_EQ(built.diametral_inertia, reference.diametral_inertia);
  geometry.density = 2 * kRho;
  EXPECT_DOUBLE_EQ(WithInertiasFromGeometry(geometry, kRho).mass, 2 * reference.mass);
  geometry.mass = 1;
  EXPECT_NE(CheckDiskForms(geometry).find("give one form"), std::string::npos);
  EXPECT_TRUE(CheckDiskForms(Disk{0.3, 2.5}).empty());  // a point mass: a disk of mass alone
}

TEST(TwoPlane, FriswellExample592AnisotropicBearingsAsRossPrintsThem) {
  // ross/tests/test_examples.py, rotor_example3 (bearings kxx = 1e6, kyy =
  // 8e5 N/m, undamped): ROT.wn in rad/s, two decimals. Its lists are the
  // 6-element mesh's (Friswell's own), to every printed digit; the test there
  // builds 48 elements and passes by its rel = 1e-3 alone (the 48-element
  // third pair lies 3e-4 to 5e-4 lower: mesh convergence), checked too.
  const std::vector<std::pair<double, std::vector<double>>> cases = {
      {0.0, {82.65, 86.66, 254.52, 274.31, 679.49, 716.79}},
      {4000.0, {82.33, 86.86, 239.64, 287.25, 583.49, 806.89}}};
  for (int elements : {6, 48}) {
    const FiniteElementRotor fe =
        FriswellRotor(elements, {General(0, 1e6, 0, 0, 8e5), General(1.5, 1e6, 0, 0, 8e5)});
    ASSERT_FALSE(HasIsotropicSupports(fe));
    const TwoPlaneRotor rotor(fe);
    for (const auto& [rpm, ross] : cases) {
      const auto ours = SortedRadS(rotor.WhirlModes(RpmToRadS(rpm), 8));
      ASSERT_GE(ours.size(), ross.size());
      for (size_t i = 0; i < ross.size(); ++i) {
        if (elements == 6)
          EXPECT_NEAR(ours[i], ross[i], 0.005 + 1e-9) << rpm << " rpm, mode " << i + 1;
        else
          EXPECT_NEAR(ours[i] / ross[i], 1, 1e-3) << rpm << " rpm, mode " << i + 1;
      }
    }
  }
}

TEST(TwoPlane, FriswellExample592WhirlDirections) {
  // Spinning, an anisotropic rotor's lowest pair splits into a backward and a
  // forward mode (Friswell Fig. 5.21): the orbits are ellipses, one each way.
  const FiniteElementRotor fe =
      FriswellRotor(12, {General(0, 1e6, 0, 0, 8e5), General(1.5, 1e6, 0, 0, 8e5)});
  const auto modes = TwoPlaneRotor(fe).WhirlModes(RpmToRadS(4000), 4);
  const TwoPlaneMode* lowest = &modes.front();
  for (const auto& m : modes)
    if (m.frequency_hz < lowest->frequency_hz) lowest = &m;
  EXPECT_EQ(lowest->whirl, Whirl::kBackward);
  int forward = 0;
  for (const auto& m : modes) forward += m.whirl == Whirl::kForward;
  EXPECT_GE(forward, 2);
}

TEST(TwoPlane, JeffcottOnCrossCoupledSupportsMatchesTheClosedForm) {
  // A disk of mass m at the middle of a massless Euler-Bernoulli shaft
  // (midspan stiffness k_s = 48 E I / L^3) on two bearings of direct
  // stiffness k_b/2 and skew cross-coupling kxy = -kyx = q/2 each. In Z = x
  // + j y the bearings are k_b - j q, in series with the shaft:
  //   m s^2 + k_e = 0,  k_e = k_s (k_b - j q) / (k_s + k_b - j q),
  // so s = j sqrt(k_e / m) (forward) and s = -j sqrt(k_e / m) (backward,
  // shown as its conjugate): the same frequency, the forward mode destabilised
  // by q > 0 and the backward one damped as much.
  const double length = 0.4, d = 0.02, m = 10, kb = 2e6, q = 4e5;
  FiniteElementRotor fe;
  fe.beam = BeamTheory::kEulerBernoulli;
  fe.density = 1e-3;  // the shaft's mass, 1e-7 of the disk's, is the closed form's only neglect
  fe.youngs_modulus = kE;
  fe.shear_modulus = kG;
  fe.sections = {{length, d, 0, 4}};
  fe.disks = {{length / 2, m, 0, 1e-2}};
  fe.bearings = {General(0, kb / 2, q / 2, -q / 2, kb / 2), General(length, kb / 2, q / 2, -q / 2, kb / 2)};
  fe.modes = 2;
  fe.damping_ratio = {0};
  fe.contact_location = fe.imbalance_location = length / 2;
  const double inertia = kPi * std::pow(d, 4) / 64, ks = 48 * kE * inertia / std::pow(length, 3);
  const std::complex<double> kbq(kb, -q), ke = ks * kbq / (ks + kbq);
  const std::complex<double> s = std::complex<double>(0, 1) * std::sqrt(ke / m);
  ASSERT_GT(s.real(), 0);  // the forward root grows
  const auto modes = TwoPlaneRotor(fe).WhirlModes(0, 1);
  const TwoPlaneMode *forward = nullptr, *backward = nullptr;
  for (const auto& mode : modes) {
    if (mode.whirl == Whirl::kForward) forward = &mode;
    if (mode.whirl == Whirl::kBackward) backward = &mode;
  }
  ASSERT_TRUE(forward && backward);
  EXPECT_NEAR(forward->frequency_hz / (s.imag() / kTwoPi), 1, 1e-6);
  EXPECT_NEAR(backward->frequency_hz / (s.imag() / kTwoPi), 1, 1e-6);
  EXPECT_NEAR(forward->damping_ratio / (-s.real() / std::abs(s)), 1, 1e-5);
  EXPECT_NEAR(backward->damping_ratio / (s.real() / std::abs(s)), 1, 1e-5);
}

// Every eigenvalue with Im s > 0 of M q'' + (C + Omega G) q' + K q = 0 by the
// plain first-order form [0 I; -M^-1 K, -M^-1 (C + Omega G)] in long double:
// its error, ~eps omega_max^2 / omega_1^2, is then ~1e-12 on a coarse mesh.
std::vector<std::complex<double>> DenseEigenvalues(const TwoPlaneMatrices& t, double spin) {
  using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::Index n = t.mass.rows();
  const MatrixL m_inv = t.mass.cast<long double>().inverse();
  MatrixL a = MatrixL::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -m_inv * t.stiffness.cast<long double>();
  a.bottomRightCorner(n, n) = -m_inv * (t.damping + spin * t.gyroscopic).cast<long double>();
  Eigen::EigenSolver<MatrixL> solver(a, false);
  std::vector<std::complex<double>> out;
  for (Eigen::Index k = 0; k < 2 * n; ++k) {
    const std::complex<double> s(static_cast<double>(solver.eigenvalues()(k).real()),
                                 static_cast<double>(solver.eigenvalues()(k).imag()));
    if (s.imag() > 1e-9 * std::abs(s)) out.push_back(s);
  }
  std::sort(out.begin(), out.end(), [](auto x, auto y) { return x.imag() < y.imag(); });
  return out;
}

TEST(TwoPlane, CrossCoupledDampedRotorMatchesADenseSolveOfItsPhysicalMatrices) {
  // Friswell's example 5.9.4 (kxy = 5e5 N/m), here with damped, anisotropic
  // and unsymmetric bearings (no modal damping ratio: the physical matrices
  // hold the dampers only).
  Bearing left = General(0, 1e6, 5e5, -1e5, 8e5, 300, 500), right = General(1.5, 1.2e6, 5e5, 0, 9e5, 200, 200);
  left.cxy = 40;
  right.cyx = -60;
  const FiniteElementRotor fe = FriswellRotor(6, {left, right});
  const TwoPlaneRotor rotor(fe);
  const TwoPlaneMatrices physical = AssembleTwoPlane(fe);
  for (double rpm : {0.0, 4000.0, 12000.0}) {
    const auto reference = DenseEigenvalues(physical, RpmToRadS(rpm));
    auto modes = rotor.WhirlModes(RpmToRadS(rpm), 100);
    std::sort(modes.begin(), modes.end(), [](const auto& x, const auto& y) { return x.frequency_hz < y.frequency_hz; });
    ASSERT_EQ(modes.size(), reference.size()) << rpm;
    for (size_t i = 0; i < 8; ++i) {
      EXPECT_NEAR(modes[i].frequency_hz / (reference[i].imag() / kTwoPi), 1, 1e-9) << rpm << " rpm, mode " << i;
      EXPECT_NEAR(modes[i].damping_ratio, -reference[i].real() / std::abs(reference[i]), 1e-9) << rpm << " rpm, mode " << i;
    }
  }
}

TEST(TwoPlane, IsotropicRotorAgreesWithTheOnePlaneModelTo1e9) {
  // Friswell's example 5.9.5's damped isotropic bearings and a modal damping
  // ratio: the one-plane complex model is exact here, the two-plane one must
  // give its every frequency, damping ratio and direction.
  FiniteElementRotor fe = FriswellRotor(12, {{0, 1e6, 3e3}, {1.5, 1e6, 3e3}});
  fe.damping_ratio = {0.01};
  ASSERT_TRUE(HasIsotropicSupports(fe));
  const ModalRotor one = ReduceFiniteElementRotor(fe, /*all_modes=*/true);
  const TwoPlaneRotor two(fe);
  for (double rpm : {1000.0, 4000.0, 20000.0}) {
    const double spin = RpmToRadS(rpm);
    const auto reference = WhirlModes(one, spin, 10);
    const auto ours = two.WhirlModes(spin, 10);
    ASSERT_EQ(ours.size(), reference.size()) << rpm;
    for (size_t i = 0; i < ours.size(); ++i) {
      EXPECT_EQ(ours[i].whirl == Whirl::kForward, reference[i].forward) << rpm << " rpm, mode " << i;
      EXPECT_NE(ours[i].whirl, Whirl::kMixed);
      EXPECT_NEAR(ours[i].frequency_hz / reference[i].frequency_hz, 1, 1e-9) << rpm << " rpm, mode " << i;
      EXPECT_NEAR(ours[i].damping_ratio, reference[i].damping_ratio, 1e-9) << rpm << " rpm, mode " << i;
    }
  }
  // At rest the two directions coincide (each pair is degenerate and its
  // direction a matter of the basis): compare the 10 lowest frequencies, which
  // both lists of 10 per direction hold whatever the labels.
  std::vector<double> at_rest_one, at_rest_two = SortedRadS(two.WhirlModes(0, 10));
  for (const auto& m : WhirlModes(one, 0, 10)) at_rest_one.push_back(kTwoPi * m.frequency_hz);
  std::sort(at_rest_one.begin(), at_rest_one.end());
  ASSERT_GE(at_rest_two.size(), 10u);
  for (size_t i = 0; i < 10; ++i) EXPECT_NEAR(at_rest_two[i] / at_rest_one[i], 1, 1e-9) << i;
}

TEST(TwoPlane, ShorthandAndEightCoefficientsAreOneBearing) {
  Bearing shorthand{0.3, 2e6, 400};
  const SupportCoefficients s = Coefficients(shorthand);
  EXPECT_EQ(s.k, (Eigen::Matrix2d() << 2e6, 0, 0, 2e6).finished());
  EXPECT_EQ(s.c, (Eigen::Matrix2d() << 400, 0, 0, 400).finished());
  EXPECT_TRUE(IsIsotropic(shorthand));
  EXPECT_TRUE(CheckCoefficientForms(shorthand).empty());
  Bearing general = General(0.3, 2e6, 0, 0, 2e6, 400, 400);
  EXPECT_TRUE(IsIsotropic(general));
  general.kxy = 1;
  EXPECT_FALSE(IsIsotropic(general));
  general.stiffness = 1;
  EXPECT_NE(CheckCoefficientForms(general).find("give one form"), std::string::npos);
}


// A bearing on a pedestal: a mass on its own spring and damper to ground in
// series with the bearing. The physical matrices hold the pedestal's x and y
// as two more degrees of freedom; the modal model must give their eigenvalues.
Bearing OnPedestal(Bearing b, double mass, double stiffness, double damping) {
  b.pedestal_mass = mass;
  b.pedestal_stiffness = stiffness;
  b.pedestal_damping = damping;
  return b;
}

TEST(TwoPlane, PedestalRotorMatchesADenseSolveOfItsPhysicalMatrices) {
  const FiniteElementRotor fe = FriswellRotor(6, {OnPedestal(General(0, 1e6, 0, 0, 8e5, 300, 500), 20, 5e6, 400),
                                                  OnPedestal(General(1.5, 1.2e6, 2e5, 0, 1.2e6, 200, 200), 35, 2e7, 0)});
  ASSERT_FALSE(HasIsotropicSupports(fe));
  const TwoPlaneRotor rotor(fe);
  const TwoPlaneMatrices physical = AssembleTwoPlane(fe);
  ASSERT_EQ(rotor.dofs(), 2 * rotor.modes() + 4);
  for (double rpm : {0.0, 4000.0}) {
    const auto reference = DenseEigenvalues(physical, RpmToRadS(rpm));
    auto modes = rotor.WhirlModes(RpmToRadS(rpm), 100);
    std::sort(modes.begin(), modes.end(), [](const auto& x, const auto& y) { return x.frequency_hz < y.frequency_hz; });
    ASSERT_EQ(modes.size(), reference.size()) << rpm;
    for (size_t i = 0; i < 10; ++i) {
      EXPECT_NEAR(modes[i].frequency_hz / (reference[i].imag() / kTwoPi), 1, 1e-9) << rpm << " rpm, mode " << i;
      EXPECT_NEAR(modes[i].damping_ratio, -reference[i].real() / std::abs(reference[i]), 1e-9) << rpm << " rpm, mode " << i;
    }
  }
}

TEST(TwoPlane, AStiffPedestalIsTheGroundedBearing) {
  const Bearing left = General(0, 1e6, 0, 0, 8e5, 300, 500), right = General(1.5, 1.2e6, 0, 0, 9e5, 200, 200);
  const TwoPlaneRotor grounded(FriswellRotor(6, {left, right}));
  const TwoPlaneRotor stiff(FriswellRotor(6, {OnPedestal(left, 10, 1e13, 0), OnPedestal(right, 10, 1e13, 0)}));
  const auto a = grounded.WhirlModes(RpmToRadS(3000), 4), b = stiff.WhirlModes(RpmToRadS(3000), 4);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(b[i].frequency_hz / a[i].frequency_hz, 1, 1e-6) << i;  // k_b / k_p = 1e-7
    EXPECT_EQ(a[i].whirl, b[i].whirl) << i;
  }
}

// The unbalance's steady response on the physical matrices: the rotating
// force U w^2 (cos w t, sin w t) at one node, phasors (1, -j) U w^2.
TEST(TwoPlane, SynchronousResponseMatchesADenseSolveOfItsPhysicalMatrices) {
  FiniteElementRotor fe = FriswellRotor(6, {OnPedestal(General(0, 1e6, 5e5, -1e5, 8e5, 300, 500), 20, 5e6, 400),
                                            General(1.5, 1.2e6, 5e5, 0, 9e5, 200, 200)});
  const TwoPlaneRotor rotor(fe);
  const TwoPlaneMatrices physical = AssembleTwoPlane(fe);
  const FeMesh mesh = BuildMesh(fe);
  const int disk = mesh.NodeAt(1.0), probe = mesh.NodeAt(0.5);
  const ModalBasis basis = SolveModalBasis(fe, /*all_modes=*/true);
  const std::complex<double> j(0, 1);
  const double u = 1e-4;
  for (double rpm : {1500.0, 7000.0}) {
    const double w = RpmToRadS(rpm);
    const Eigen::Index n = physical.mass.rows();
    Eigen::MatrixXcd a = physical.stiffness.cast<std::complex<double>>() - w * w * physical.mass.cast<std::complex<double>>() +
                         j * w * (physical.damping + w * physical.gyroscopic).cast<std::complex<double>>();
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
    f(TwoPlaneDof(disk, 0)) = u * w * w;
    f(TwoPlaneDof(disk, 2)) = -j * u * w * w;
    const Eigen::VectorXcd dense = a.partialPivLu().solve(f);
    const Eigen::Index m = rotor.modes();
    Eigen::VectorXcd modal(2 * m);
    modal << basis.shapes.row(2 * disk).transpose().cast<std::complex<double>>() * (u * w * w),
        basis.shapes.row(2 * disk).transpose().cast<std::complex<double>>() * (-j * u * w * w);
    const auto [x, y] = rotor.NodeOf(rotor.SynchronousResponse(w, modal), probe);
    EXPECT_NEAR(std::abs(x - dense(TwoPlaneDof(probe, 0))) / std::abs(dense(TwoPlaneDof(probe, 0))), 0, 1e-8) << rpm;
    EXPECT_NEAR(std::abs(y - dense(TwoPlaneDof(probe, 2))) / std::abs(dense(TwoPlaneDof(probe, 2))), 0, 1e-8) << rpm;
  }
}

// Undamped, without gyroscopic moments, on bearings stiffer in x than in y:
// every mode moves in x alone or in y alone, at the frequencies of the rotor
// on isotropic supports of kxx and of kyy (the one-plane model, independent).
TEST(TwoPlane, UncoupledPlanesAreTheOnePlaneRotorsOfEachDirectStiffness) {
  FiniteElementRotor fe = FriswellRotor(8, {General(0, 2e6, 0, 0, 5e5), General(1.5, 2e6, 0, 0, 5e5)});
  fe.gyroscopic = false;
  FiniteElementRotor in_x = fe, in_y = fe;
  in_x.bearings = {{0, 2e6, 0}, {1.5, 2e6, 0}};
  in_y.bearings = {{0, 5e5, 0}, {1.5, 5e5, 0}};
  std::vector<double> expected;
  for (const auto* r : {&in_x, &in_y})
    for (const auto& m : ReduceFiniteElementRotor(*r, true).modes) expected.push_back(m.natural_frequency);
  std::sort(expected.begin(), expected.end());
  const TwoPlaneRotor rotor(fe);
  const auto modes = rotor.WhirlModes(0, 6, /*vectors=*/true);
  std::vector<double> got;
  for (const auto& m : modes) {
    got.push_back(kTwoPi * m.frequency_hz);
    // A line orbit: all of the motion in x or all in y.
    const double x = m.x.cwiseAbs().maxCoeff(), y = m.y.cwiseAbs().maxCoeff();
    EXPECT_LT(std::min(x, y), 1e-9 * std::max(x, y)) << m.frequency_hz;
  }
  std::sort(got.begin(), got.end());
  for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(got[i] / expected[i], 1, 1e-9) << i;
}

}  // namespace
}  // namespace studyrun::model
