// The finite-element rotor against closed forms: the pinned Euler beam of
// Eqs. (18)-(27) and the pinned Timoshenko beam as the mesh is refined, the
// Jeffcott limit of a heavy disk on a light shaft, and gyroscopic splitting.
#include "engine/model/fe_rotor.h"

#include "engine/model/fe_eigen.h"
#include "engine/model/fe_soft_support.h"

#include <chrono>
#include <cmath>

#include <gtest/gtest.h>

#include "engine/common/units.h"
#include "engine/model/paper_models.h"
#include "engine/model/shaft_element.h"
#include "engine/model/whirl_modes.h"
#include "tests/test_support.h"

namespace studyrun::model {
namespace {

constexpr double kLength = 12.04, kDiameter = 0.1778, kDensity = 7833, kModulus = 2.068e11, kShear = 2.068e11 / 2.6;

double Area() { return kPi / 4 * kDiameter * kDiameter; }
double Inertia() { return kPi / 64 * std::pow(kDiameter, 4); }

// The simple shaft as a finite-element rotor pinned by bearings stiff enough
// (1e15 N/m) that their compliance stays below the discretisation error of
// the finest mesh here; 1e12 N/m (the shipped study) moves omega_1 by ~1e-6.
Model PinnedShaft(int modes, double b, int elements, BeamTheory beam = BeamTheory::kEulerBernoulli) {
  Model m = PaperSimpleShaftFe(modes, b, elements, beam);
  for (auto& bearing : studyrun::testing::Fe(m.rotor).bearings) bearing.stiffness = 1e15;
  return m;
}

// Eq. (20): the pinned-pinned Euler beam.
double EulerFrequency(int i) { return std::pow(i * kPi / kLength, 2) * std::sqrt(kModulus * Inertia() / (kDensity * Area())); }
double EulerShape(int i, double z) { return std::sqrt(2 / (kDensity * Area() * kLength)) * std::sin(i * kPi * z / kLength); }

// The pinned-pinned Timoshenko beam: w = W sin kz, psi = Psi cos kz gives
// rho^2 I/(kappa G) w^4 - (rho A + rho I k^2 + rho E I k^2/(kappa G)) w^2 + E I k^4 = 0; the lower root.
double TimoshenkoFrequency(int i) {
  const double k = i * kPi / kLength, kappa = CowperShearCoefficient(0.3, 0);
  const double a = kDensity * kDensity * Inertia() / (kappa * kShear);
  const double b = kDensity * Area() + kDensity * Inertia() * k * k * (1 + kModulus / (kappa * kShear));
  const double c = kModulus * Inertia() * std::pow(k, 4);
  return std::sqrt((b - std::sqrt(b * b - 4 * a * c)) / (2 * a));
}

TEST(FiniteElementRotor, EulerMeshConvergesToThePinnedBeamAtTheRateOfCubicElements) {
  // Frequencies of the cubic Hermite element converge as h^4: each halving of
  // the element length divides the error by about 16.
  double previous_error = 0;
  for (int elements : {4, 8, 16, 32}) {
    const ModalRotor r = MakeModalRotor(PinnedShaft(3, 6.02, elements).rotor);
    double error = 0;
    for (int i = 1; i <= 3; ++i)
      error = std::max(error, std::abs(r.modes[static_cast<size_t>(i - 1)].natural_frequency / EulerFrequency(i) - 1));
    if (previous_error > 0) {
      EXPECT_GT(previous_error / error, 12) << elements << " elements";
      EXPECT_LT(previous_error / error, 20) << elements << " elements";
    }
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-5);
  // Mode shapes at the contact (mass-normalised, the sign of the sine).
  const ModalRotor fine = MakeModalRotor(PinnedShaft(5, 3.01, 64).rotor);
  for (int i = 1; i <= 5; ++i)
    EXPECT_NEAR(fine.modes[static_cast<size_t>(i - 1)].shape_at_contact, std::abs(EulerShape(i, 3.01)),
                1e-5 * EulerShape(1, kLength / 2))
        << "mode " << i;
}

TEST(FiniteElementRotor, TimoshenkoMeshConvergesToThePinnedTimoshenkoBeam) {
  double previous_error = 0;
  for (int elements : {8, 16, 32, 64, 128, 256}) {
    const ModalRotor r = MakeModalRotor(PinnedShaft(4, 6.02, elements, BeamTheory::kTimoshenko).rotor);
    double error = 0;
    for (int i = 1; i <= 4; ++i)
      error = std::max(error, std::abs(r.modes[static_cast<size_t>(i - 1)].natural_frequency / TimoshenkoFrequency(i) - 1));
    // Measured: 11, 7.4, 5.1, 4.3, 4.1: h^4 on coarse meshes, tending to h^2
    // as phi = 12 E I / (kappa G A l^2) grows on short elements.
    if (previous_error > 0) {
      EXPECT_GT(previous_error / error, 3.5) << elements << " elements";
    }
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-6);
  // Shear and rotary inertia lower every frequency below Euler's.
  for (int i = 1; i <= 4; ++i) EXPECT_LT(TimoshenkoFrequency(i), EulerFrequency(i));
}

TEST(FiniteElementRotor, HeavyDiskOnALightShaftIsAJeffcottRotor) {
  // Pinned light shaft, disk at midspan: k = 48 E I / L^3, m = disk mass.
  Model m = PaperSimpleShaftFe(1, 6.02, 8);
  FiniteElementRotor& fe = studyrun::testing::Fe(m.rotor);
  fe.sections[0].diameter = 0.02;
  const double shaft_mass = kDensity * kPi / 4 * 0.02 * 0.02 * kLength;
  fe.disks = {{6.02, 1e4 * shaft_mass, 0, 0}};
  const ModalRotor r = MakeModalRotor(m.rotor);
  const double k = 48 * kModulus * kPi / 64 * std::pow(0.02, 4) / std::pow(kLength, 3);
  EXPECT_NEAR(r.modes[0].natural_frequency / std::sqrt(k / fe.disks[0].mass), 1, 1e-4);
  EXPECT_NEAR(r.modes[0].shape_at_contact * std::sqrt(fe.disks[0].mass), 1, 1e-4);
}

TEST(FiniteElementRotor, GyroscopicsSplitTheSecondModeButNotTheFirstOfASymmetricRotor) {
  // A disk at midspan has no slope in mode 1 (no disk splitting there: what
  // remains is the shaft's own rotary inertia) and the largest slope in mode 2.
  Model m = PaperSimpleShaftFe(4, 6.02, 16, BeamTheory::kTimoshenko);
  studyrun::testing::Fe(m.rotor).disks = {{6.02, 500, 60, 30}};
  studyrun::testing::Fe(m.rotor).gyroscopic = true;
  const ModalRotor full = MakeFullModalRotor(m.rotor, 4);
  Model bare = m;
  studyrun::testing::Fe(bare.rotor).disks[0].polar_inertia = 0;
  const ModalRotor bare_full = MakeFullModalRotor(bare.rotor, 4);
  const double spin = RpmToRadS(3000);
  auto split = [&](const ModalRotor& r, int k, double w) {
    const auto modes = WhirlModes(r, w, 4);
    return modes[static_cast<size_t>(k)].frequency_hz - modes[static_cast<size_t>(4 + k)].frequency_hz;
  };
  EXPECT_NEAR(split(full, 0, spin), split(bare_full, 0, spin), 1e-7 * WhirlModes(full, spin, 4)[0].frequency_hz);
  EXPECT_GT(split(full, 1, spin), 10 * split(bare_full, 1, spin));
  EXPECT_GT(split(full, 1, spin), 0);  // forward above backward
  EXPECT_LT(split(full, 1, -spin), 0);  // the sign of the spin
  EXPECT_NEAR(split(full, 1, -spin), -split(full, 1, spin), 1e-9);
  // At rest each frequency appears once per direction.
  const auto rest = WhirlModes(full, 0, 4);
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(rest[static_cast<size_t>(k)].frequency_hz, rest[static_cast<size_t>(4 + k)].frequency_hz,
                1e-9 * rest[static_cast<size_t>(k)].frequency_hz);
}

TEST(FiniteElementRotor, AFreeRotorIsRefusedWithAMessage) {
  Model m = PaperSimpleShaftFe(2, 6.02, 8);
  studyrun::testing::Fe(m.rotor).bearings = {{6.02, 1e8, 0}};  // one bearing: the rotor can tilt about it
  try {
    MakeModalRotor(m.rotor);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rigid body"), std::string::npos) << e.what();
  }
}

TEST(FiniteElementRotor, IterativeModesAreTheDenseSolversToRoundOff) {
  // 100 elements (202 degrees of freedom): the Lanczos path, checked against
  // the dense generalised solver on a rotor with disks and soft bearings.
  Model m = PaperSimpleShaftFe(10, 6.02, 100, BeamTheory::kTimoshenko);
  studyrun::testing::Fe(m.rotor).disks = {{3.0, 300, 20, 10}, {9.0, 150, 8, 4}};
  studyrun::testing::Fe(m.rotor).bearings = {{0.5, 2e7, 0}, {11.5, 5e7, 0}};
  const FeMatrices fe = Assemble(studyrun::testing::Fe(m.rotor));
  ASSERT_GE(fe.dofs(), 200);
  const LowestModes fast = SolveLowestModes(fe.stiffness, fe.mass, 10);
  const LowestModes dense = SolveLowestModesDense(fe.stiffness, fe.mass, 10);
  ASSERT_TRUE(fast.iterative) << "the Lanczos path's checks failed: the dense solver answered";
  ASSERT_FALSE(dense.iterative);
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(fast.lambda(i) / dense.lambda(i), 1, 1e-11) << i;
    const double sign = fast.shapes.col(i).dot(dense.shapes.col(i)) > 0 ? 1 : -1;
    EXPECT_LT((fast.shapes.col(i) - sign * dense.shapes.col(i)).norm(), 1e-7 * dense.shapes.col(i).norm()) << i;
  }
}

// A 1 m, 20 mm steel Euler beam on two bearings of k_b N/m at its ends.
FiniteElementRotor NearlyFreeBeam(int elements, double bearing_stiffness) {
  FiniteElementRotor fe;
  fe.beam = BeamTheory::kEulerBernoulli;
  fe.density = 7800;
  fe.youngs_modulus = 2e11;
  fe.shear_modulus = 2e11 / 2.6;
  fe.sections = {{1.0, 0.02, 0, elements}};
  fe.bearings = {{0, bearing_stiffness, 0}, {1.0, bearing_stiffness, 0}};
  fe.modes = 4;
  fe.damping_ratio = {0};
  fe.contact_location = fe.imbalance_location = 0.5;
  return fe;
}

TEST(FiniteElementRotor, RotorOnVanishingBearingsHasTheFreeFreeBeamsModes) {
  // Issue 19, item 7: on 1e-10 N/m bearings the direct solve gave 8.8e-6,
  // 22.54, 121.8, 300.9 Hz (10 elements) or threw (100). The modes are the
  // two rigid motions on the bearings, lambda = 2 k_b / m (translation) and
  // 6 k_b / m (tilt about the middle: k_b L^2 / 2 over m L^2 / 12), then the
  // free-free beam's, beta_n L = 4.730041, 7.853205.
  const double area = kPi / 4 * 0.02 * 0.02, inertia = kPi / 64 * std::pow(0.02, 4), mass = 7800 * area;
  const double kb = 1e-10;
  for (int elements : {10, 100}) {
    const ModalRotor r = ReduceFiniteElementRotor(NearlyFreeBeam(elements, kb));
    ASSERT_EQ(r.modes.size(), 4u);
    EXPECT_NEAR(r.modes[0].natural_frequency / std::sqrt(2 * kb / mass), 1, 1e-9) << elements;
    EXPECT_NEAR(r.modes[1].natural_frequency / std::sqrt(6 * kb / mass), 1, 1e-9) << elements;
    EXPECT_NEAR(r.modes[0].shape_at_contact, 1 / std::sqrt(mass), 1e-9) << elements;  // translation, mass-normalised
    const double tolerance = elements == 10 ? 5e-4 : 1e-7;  // h^4 discretisation error
    for (int n : {0, 1}) {
      const double beta = n == 0 ? 4.730040745 : 7.853204624;
      const double closed = beta * beta * std::sqrt(2e11 * inertia / (7800 * area));
      EXPECT_NEAR(r.modes[static_cast<size_t>(n + 2)].natural_frequency / closed, 1, tolerance) << elements << " " << n;
    }
  }
}

TEST(FiniteElementRotor, SoftSupportSplitIsTheDirectSolveWhereBothHold) {
  // 1e-2 N/m: the rigid pair ~1e7 below the first bending mode, where the split
  // is taken and the direct solve still keeps ~1e-9; the two must agree. Stiff
  // bearings keep the direct path (the shipped studies' results unchanged).
  const FiniteElementRotor rotor = NearlyFreeBeam(30, 1e-2);
  const FeMatrices fe = Assemble(rotor);
  BandMatrix bearings(fe.dofs());
  for (const auto& b : rotor.bearings) bearings.At(2 * fe.mesh.NodeAt(b.location), 2 * fe.mesh.NodeAt(b.location)) += b.stiffness;
  const Eigen::MatrixXd rigid = RigidBodyMotions(fe.mesh.nodes);
  EXPECT_LT((fe.stiffness.TimesColumns(rigid) - bearings.TimesColumns(rigid)).norm(), 1e-6);  // the shaft: 0 on R
  ASSERT_TRUE(SupportsTooSoftForDirectSolve(fe.stiffness, fe.mass, bearings, rigid));
  const LowestModes split = SolveSoftlySupportedModes(fe.stiffness, fe.mass, bearings, rigid, 6);
  const LowestModes direct = SolveLowestModesDense(fe.stiffness, fe.mass, 6);
  for (int i = 0; i < 6; ++i) {
    // The direct solve's rigid pair carries the Cholesky's backward error,
    // ~eps |K| / k_b ~ 1e-6 here; its bending modes ~eps lambda_i / lambda_1.
    EXPECT_NEAR(split.lambda(i) / direct.lambda(i), 1, i < 2 ? 1e-5 : 1e-8) << i;
    const double sign = split.shapes.col(i).dot(direct.shapes.col(i)) > 0 ? 1 : -1;
    EXPECT_LT((split.shapes.col(i) - sign * direct.shapes.col(i)).norm(), 1e-5 * direct.shapes.col(i).norm()) << i;
  }
  // The split's translation: the bearings' own 2 k_b / m, lowered (second
  // order) by the coupling to the symmetric bending modes, whose free ends move
  // 2 / sqrt(m): by 16 (k_b / m)^2 / lambda_n each, 8 (k_b / m) / lambda_1 times
  // sum over odd n of (beta_1 / beta_n)^4, beta_n L ~ (n + 1/2) pi for n >= 3.
  // The direct solve misses it (~1e-7).
  const double area = kPi / 4 * 0.02 * 0.02, mass = 7800 * area, kb_m = 1e-2 / mass;
  const double lambda_1 = std::pow(4.730040745, 4) * 2e11 * kPi / 64 * std::pow(0.02, 4) / (7800 * area);
  double sum = 1;
  for (int n = 3; n < 200; n += 2) sum += std::pow(4.730040745 / ((n + 0.5) * kPi), 4);
  EXPECT_NEAR((split.lambda(0) / (2 * kb_m) - 1) / (-8 * kb_m / lambda_1), sum, 2e-3);
  for (double stiff : {1e3, 2e6, 1e12}) {
    const FiniteElementRotor held = NearlyFreeBeam(30, stiff);
    const FeMatrices f = Assemble(held);
    BandMatrix kb(f.dofs());
    for (const auto& b : held.bearings) kb.At(2 * f.mesh.NodeAt(b.location), 2 * f.mesh.NodeAt(b.location)) += b.stiffness;
    EXPECT_FALSE(SupportsTooSoftForDirectSolve(f.stiffness, f.mass, kb, RigidBodyMotions(f.mesh.nodes))) << stiff;
  }
}

TEST(FiniteElementRotor, AShaftStifferThanAnyMaterialIsARigidBodyOnItsBearings) {
  // E = 1e300 Pa on 1e8 N/m bearings (Euler elements, no overflow): the round-off
  // of the shaft's entries dwarfs the bearings, and the direct solve gave
  // 1.9e139 Hz for the rigid modes. They are sqrt(2 k_b / m) and sqrt(6 k_b / m).
  FiniteElementRotor rotor = NearlyFreeBeam(10, 1e8);
  rotor.youngs_modulus = 1e300;
  const double mass = 7800 * kPi / 4 * 0.02 * 0.02;
  const ModalRotor r = ReduceFiniteElementRotor(rotor);
  EXPECT_NEAR(r.modes[0].natural_frequency / std::sqrt(2 * 1e8 / mass), 1, 1e-9);
  EXPECT_NEAR(r.modes[1].natural_frequency / std::sqrt(6 * 1e8 / mass), 1, 1e-9);
  // Timoshenko elements overflow (phi = 12 E I / (kappa G A l^2)): refused naming E.
  rotor.beam = BeamTheory::kTimoshenko;
  try {
    ReduceFiniteElementRotor(rotor);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("model.rotor.material.youngs_modulus: E = 1e+300 Pa overflows", 0), 0u) << e.what();
  }
}

TEST(FiniteElementRotor, AVanishingBearingBesideAStiffOneIsRefusedNotSolvedWrong) {
  // 1e8 N/m at z = 0, 1e-10 N/m at z = L: the rotor pivots on the stiff one and
  // the soft one holds a tilt of omega^2 = 3 k_b / m ~ 1e-10, below the round-off
  // of K; the split does not apply (one rigid motion is stiff). A bearing a
  // thousand times softer than the shaft's round-off is refused naming the
  // bearings; one far above it (1 N/m) keeps the pinned-free beam's modes.
  FiniteElementRotor rotor = NearlyFreeBeam(20, 1e-10);
  rotor.bearings[0].stiffness = 1e8;
  try {
    ReduceFiniteElementRotor(rotor);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("model.rotor.bearings: a bearing of 1e-10 N/m beside others of up to 1e+08 N/m "
                                          "is too soft for double precision",
                                          0),
              0u)
        << e.what();
  }
  rotor.bearings[1].stiffness = 1;
  const ModalRotor r = ReduceFiniteElementRotor(rotor);
  const double mass = 7800 * kPi / 4 * 0.02 * 0.02;
  EXPECT_NEAR(r.modes[0].natural_frequency / std::sqrt(3 * 1.0 / mass), 1, 1e-4);  // the tilt about z = 0
  // The pinned-free beam's first mode, beta L = 3.926602 (measured 2.5e-4 low:
  // the 1e8 N/m spring is a pin to that order).
  const double closed = std::pow(3.926602312, 2) * std::sqrt(2e11 * kPi / 64 * std::pow(0.02, 4) / (7800 * kPi / 4 * 0.02 * 0.02));
  EXPECT_NEAR(r.modes[1].natural_frequency / closed, 1, 1e-3);
}

TEST(FiniteElementRotor, MeshHasNodesAtSectionEndsAndEveryLocation) {
  FiniteElementRotor fe;
  fe.sections = {{0.2, 0.01, 0, 2}, {0.36, 0.01, 0, 3}};
  fe.disks = {{0.24, 0.8, 0, 0}};
  fe.bearings = {{0, 1e8, 0}, {0.56, 1e8, 0}};
  fe.contact_location = 0.366;
  fe.imbalance_location = 0.1 + 1e-12;  // within 1e-9 L of a node: that node
  const FeMesh mesh = BuildMesh(fe);
  const std::vector<double> expected = {0, 0.1, 0.2, 0.24, 0.32, 0.366, 0.44, 0.56};
  ASSERT_EQ(mesh.nodes.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(mesh.nodes[i], expected[i], 1e-15) << i;
  EXPECT_EQ(mesh.section_of, (std::vector<int>{0, 0, 1, 1, 1, 1, 1}));
  EXPECT_EQ(mesh.NodeAt(0.366), 5);
}

}  // namespace
}  // namespace studyrun::model
