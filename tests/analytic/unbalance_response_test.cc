// The unbalance response (analyses.unbalance) against closed forms and an
// independent physical solve: the Jeffcott rotor's U w^2 / (k - m w^2 + j c w)
// (undamped away from resonance; damped: U w_n / c and -90 degrees at w_n,
// the peak at w_n / sqrt(1 - 2 zeta^2)), and a finite-element rotor against
// (K - w^2 M + j w C + w^2 G) Z = F on its assembled matrices, unbalances and
// probes on and between nodes, and its bearing loads (k + j w c) Z_b.
#include <cmath>
#include <complex>

#include <Eigen/LU>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/analytic/unbalance_response.h"
#include "engine/common/units.h"
#include "engine/model/fe_rotor.h"
#include "engine/model/model.h"
#include "engine/model/rotor_stations.h"
#include "tests/analytic/rotor_examples.h"
#include "tests/test_support.h"

namespace studyrun::analytic {
namespace {

using Complex = std::complex<double>;

UnbalanceConfig JeffcottConfig(std::vector<double> rpm, double magnitude, double angle_deg = 0) {
  UnbalanceConfig c;
  c.speeds_rpm = std::move(rpm);
  c.unbalances = {{std::nullopt, magnitude, 0}};
  c.probes = {{std::nullopt, angle_deg}};
  return c;
}

TEST(UnbalanceResponse, UndampedJeffcottIsTheClosedFormAwayFromResonance) {
  const double m = 20, k = 8.0e5, u = 2.0e-4;  // w_n = 200 rad/s = 1909.9 rpm
  const auto r = EvaluateUnbalance(JeffcottConfig({300, 1000, 1500, 2500, 4000, 9000}, u), examples::Jeffcott(m, k, 0));
  ASSERT_EQ(r.response.size(), 6u);
  for (const auto& p : r.response) {
    const double w = RpmToRadS(p.speed_rpm);
    const double expected = u * w * w / std::abs(k - m * w * w);
    EXPECT_NEAR(p.amplitude_m, expected, 1e-12 * expected) << p.speed_rpm;
    EXPECT_NEAR(p.major_m, expected, 1e-12 * expected);
    EXPECT_NEAR(p.minor_m, expected, 1e-12 * expected);  // a circle
    // In phase with the unbalance below resonance, opposite above.
    EXPECT_NEAR(std::abs(p.phase_deg), w < std::sqrt(k / m) ? 0.0 : 180.0, 1e-9) << p.speed_rpm;
  }
  // The support (its spring) carries k |Z|.
  ASSERT_EQ(r.bearing_loads.size(), 6u);
  EXPECT_NEAR(r.bearing_loads[0].major_n, k * r.response[0].amplitude_m, 1e-9 * k * r.response[0].amplitude_m);
}

TEST(UnbalanceResponse, WithoutALocationABeamsUnbalanceSitsAtItsImbalanceLocationAndAProbeAtItsContact) {
  auto m = testing::SimpleShaft(7, 6.02);
  std::get<model::UniformBeamRotor>(m.rotor.kind).imbalance_location = 3.01;
  UnbalanceConfig without = JeffcottConfig({100, 200}, 1e-4), with = without;
  with.unbalances[0].location = 3.01;
  with.probes[0].location = 6.02;
  const auto a = EvaluateUnbalance(without, m), b = EvaluateUnbalance(with, m);
  ASSERT_EQ(a.response.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.response[i].amplitude_m, b.response[i].amplitude_m);
    EXPECT_EQ(a.response[i].phase_deg, b.response[i].phase_deg);
  }
  // Below the first critical speed (148.6 rpm) in phase with the unbalance, above it opposite.
  EXPECT_NEAR(a.response[0].phase_deg, 0, 5);
  EXPECT_NEAR(std::abs(a.response[1].phase_deg), 180, 5);
}

TEST(UnbalanceResponse, AnUndampedResonanceIsSaidNotStoredAsANumber) {
  // Exactly at sqrt(k/m) with no damping the steady response is unbounded:
  // the case fails with the speed named, instead of a 1e11 m amplitude.
  const double m = 1, k = 1e4;
  const double critical = RadSToRpm(std::sqrt(k / m));
  try {
    EvaluateUnbalance(JeffcottConfig({100, critical}, 1e-4), examples::Jeffcott(m, k, 0));
    FAIL() << "an undamped resonance gave a number";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fmt::format("at {:g} rpm the steady response is unbounded", critical)),
              std::string::npos) << e.what();
  }
  // A light damping (zeta = 1e-4) is a finite peak, m a w / c.
  const double c = 2 * 1e-4 * std::sqrt(k * m);
  const auto r = EvaluateUnbalance(JeffcottConfig({critical}, 1e-4), examples::Jeffcott(m, k, c));
  ASSERT_EQ(r.response.size(), 1u);
  EXPECT_NEAR(r.response[0].amplitude_m, 1e-4 * std::sqrt(k / m) / c, 1e-6 * 1e-4 * std::sqrt(k / m) / c);
}

TEST(UnbalanceResponse, DampedJeffcottAtResonanceAndItsPeak) {
  const double m = 20, k = 8.0e5, u = 2.0e-4;
  const double wn = std::sqrt(k / m);
  for (double zeta : {0.02, 0.1, 0.3}) {
    const double c = 2 * zeta * std::sqrt(k * m);
    const double peak = wn / std::sqrt(1 - 2 * zeta * zeta);
    const double dw = 1e-4 * wn;
    const auto r = EvaluateUnbalance(
        JeffcottConfig({RadSToRpm(wn), RadSToRpm(peak - dw), RadSToRpm(peak), RadSToRpm(peak + dw)}, u, 0),
        examples::Jeffcott(m, k, c));
    ASSERT_EQ(r.response.size(), 4u);
    EXPECT_NEAR(r.response[0].amplitude_m, u * wn / c, 1e-9 * u * wn / c) << zeta;  // m a w / c
    EXPECT_NEAR(r.response[0].phase_deg, -90.0, 1e-7) << zeta;
    EXPECT_GT(r.response[2].amplitude_m, r.response[1].amplitude_m) << zeta;
    EXPECT_GT(r.response[2].amplitude_m, r.response[3].amplitude_m) << zeta;
    for (const auto& p : r.response) {
      const double w = RpmToRadS(p.speed_rpm);
      const Complex z = u * w * w / Complex(k - m * w * w, c * w);
      EXPECT_NEAR(p.amplitude_m, std::abs(z), 1e-12 * std::abs(z));
      EXPECT_NEAR(p.phase_deg, std::arg(z) * 180 / kPi, 1e-9);
    }
  }
}

// A probe along y reads the same circle a quarter period later.
TEST(UnbalanceResponse, AProbeAlongYLagsTheOneAlongXByNinetyDegrees) {
  UnbalanceConfig c = JeffcottConfig({1000}, 1e-4);
  c.probes = {{std::nullopt, 0}, {std::nullopt, 90}};
  c.unbalances = {{std::nullopt, 1e-4, 30}};
  const auto r = EvaluateUnbalance(c, examples::Jeffcott(20, 8.0e5, 50));
  ASSERT_EQ(r.response.size(), 2u);
  EXPECT_NEAR(r.response[0].amplitude_m, r.response[1].amplitude_m, 1e-15);
  EXPECT_NEAR(std::remainder(r.response[0].phase_deg - r.response[1].phase_deg, 360.0), 90.0, 1e-9);
}

// The physical solve on the assembled matrices, for a point force between nodes too.
struct Physical {
  model::FeMatrices fe;
  bool gyroscopic;
  Eigen::VectorXcd Solve(double w, const std::vector<std::pair<double, Complex>>& forces) const {
    const Eigen::MatrixXd k = fe.stiffness.Dense(), m = fe.mass.Dense(), c = fe.damping.Dense();
    const Eigen::MatrixXd g = gyroscopic ? fe.gyroscopic.Dense() : Eigen::MatrixXd::Zero(fe.dofs(), fe.dofs());
    const Eigen::MatrixXcd a = (k - w * w * m + w * w * g).cast<Complex>() + Complex(0, w) * c.cast<Complex>();
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(fe.dofs());
    for (const auto& [z, force] : forces) {
      const auto& nodes = fe.mesh.nodes;
      size_t e = 0;
      while (e + 2 < nodes.size() && nodes[e + 1] <= z) ++e;
      const double l = nodes[e + 1] - nodes[e];
      const Eigen::RowVector4d n = model::HermiteShape((z - nodes[e]) / l, l);
      for (int i = 0; i < 4; ++i) f(static_cast<Eigen::Index>(2 * e) + i) += n(i) * force;
    }
    return a.partialPivLu().solve(f);
  }
  Complex At(const Eigen::VectorXcd& q, double z) const {
    const auto& nodes = fe.mesh.nodes;
    size_t e = 0;
    while (e + 2 < nodes.size() && nodes[e + 1] <= z) ++e;
    const double l = nodes[e + 1] - nodes[e];
    const Eigen::RowVector4d n = model::HermiteShape((z - nodes[e]) / l, l);
    return n.cast<Complex>() * q.segment(static_cast<Eigen::Index>(2 * e), 4);
  }
};

void ExpectPhysical(const model::Model& m, const std::string& what) {
  UnbalanceConfig c;
  c.speeds_rpm = {700, 2500, 7300, 11000};
  c.unbalances = {{0.24, 1e-5, 0}, {0.3013, 4e-6, 120}};  // on a disk's node, and between nodes
  c.probes = {{0.24, 0}, {0.3013, 0}, {0.4567, 45}};
  const auto r = EvaluateUnbalance(c, m);
  const model::FiniteElementRotor& fe = *m.rotor.As<model::FiniteElementRotor>();
  const Physical reference{model::Assemble(fe), fe.gyroscopic};
  ASSERT_EQ(r.response.size(), 12u);
  ASSERT_EQ(r.bearing_loads.size(), 8u);
  for (size_t s = 0; s < c.speeds_rpm.size(); ++s) {
    const double w = RpmToRadS(c.speeds_rpm[s]);
    std::vector<std::pair<double, Complex>> forces;
    for (const auto& u : c.unbalances) forces.push_back({*u.location, u.magnitude * w * w * std::polar(1.0, u.phase_deg * kPi / 180)});
    const Eigen::VectorXcd q = reference.Solve(w, forces);
    for (size_t p = 0; p < c.probes.size(); ++p) {
      const Complex z = reference.At(q, *c.probes[p].location) * std::polar(1.0, -c.probes[p].angle_deg * kPi / 180);
      const auto& got = r.response[s * c.probes.size() + p];
      EXPECT_NEAR(got.amplitude_m, std::abs(z), 1e-10 * std::abs(z)) << what << " rpm " << c.speeds_rpm[s] << " probe " << p + 1;
      EXPECT_NEAR(got.phase_deg, std::arg(z) * 180 / kPi, 1e-8) << what << " rpm " << c.speeds_rpm[s] << " probe " << p + 1;
    }
    for (size_t b = 0; b < 2; ++b) {
      const auto& bearing = fe.bearings[b];
      const Complex load = Complex(bearing.stiffness, w * bearing.damping) * reference.At(q, bearing.location);
      const auto& got = r.bearing_loads[s * 2 + b];
      EXPECT_EQ(got.bearing, static_cast<int>(b + 1));
      EXPECT_NEAR(got.major_n, std::abs(load), 1e-10 * std::abs(load)) << what << " bearing " << b + 1;
      EXPECT_NEAR(got.x_phase_deg, std::arg(load) * 180 / kPi, 1e-8) << what;
    }
  }
}

// Undamped bearings, no gyroscopic moments: (K - w^2 M) Z = F.
TEST(UnbalanceResponse, FiniteElementRotorOnUndampedBearingsIsThePhysicalSolve) {
  ExpectPhysical(examples::TwoDiskRotor(28, 0, 0, false), "undamped");
}

// Damped bearings and gyroscopic moments (no modal damping, so the modal
// model is the physical one exactly): (K - w^2 M + j w C + w^2 G) Z = F.
TEST(UnbalanceResponse, FiniteElementRotorWithDampedBearingsAndGyroscopicsIsThePhysicalSolve) {
  ExpectPhysical(examples::TwoDiskRotor(28, 40, 0, true), "damped, gyroscopic");
}

// The two-plane model on an isotropic rotor is the one-plane model: every
// probe's amplitude, phase and orbit, and every bearing load, to 1e-9.
TEST(UnbalanceResponse, TheTwoPlaneModelOnAnIsotropicRotorIsTheOnePlaneOne) {
  const model::Model m = examples::TwoDiskRotor(20, 40, 0.01, true);
  UnbalanceConfig c;
  c.speeds_rpm = {700, 2500, 7300, 11000};
  c.unbalances = {{0.24, 1e-5, 0}, {0.3013, 4e-6, 120}};
  c.probes = {{0.24, 0}, {0.3013, 30}, {0.4567, 90}};
  const auto one = EvaluateUnbalance(c, m);
  c.two_plane = true;
  const auto two = EvaluateUnbalance(c, m);
  ASSERT_EQ(one.response.size(), two.response.size());
  for (size_t i = 0; i < one.response.size(); ++i) {
    EXPECT_NEAR(two.response[i].amplitude_m / one.response[i].amplitude_m, 1, 1e-9) << i;
    EXPECT_NEAR(two.response[i].phase_deg, one.response[i].phase_deg, 1e-7) << i;
    EXPECT_NEAR(two.response[i].major_m / one.response[i].major_m, 1, 1e-9) << i;
    EXPECT_NEAR(two.response[i].minor_m / one.response[i].major_m, one.response[i].minor_m / one.response[i].major_m, 1e-9) << i;
  }
  ASSERT_EQ(one.bearing_loads.size(), two.bearing_loads.size());
  for (size_t i = 0; i < one.bearing_loads.size(); ++i) {
    EXPECT_NEAR(two.bearing_loads[i].major_n / one.bearing_loads[i].major_n, 1, 1e-9) << i;
    EXPECT_NEAR(two.bearing_loads[i].x_phase_deg, one.bearing_loads[i].x_phase_deg, 1e-7) << i;
    EXPECT_NEAR(two.bearing_loads[i].y_amplitude_n / one.bearing_loads[i].y_amplitude_n, 1, 1e-9) << i;
  }
}

// On bearings stiffer in x than in y the orbit is an ellipse whose axes are
// the responses of the rotor on isotropic kxx and on kyy supports (no
// gyroscopic moments, no damping: the planes do not couple), and a probe along
// x reads the first, along y the second.
TEST(UnbalanceResponse, AnisotropicBearingsGiveTheEllipseOfTheirTwoDirections) {
  model::Model m = examples::TwoDiskRotor(20, 0, 0, false);
  auto& fe = *m.rotor.As<model::FiniteElementRotor>();
  model::Model in_x = m, in_y = m;
  in_x.rotor.As<model::FiniteElementRotor>()->bearings = {{0.0, 2e6, 0}, {0.56, 2e6, 0}};
  in_y.rotor.As<model::FiniteElementRotor>()->bearings = {{0.0, 5e5, 0}, {0.56, 5e5, 0}};
  fe.bearings = {{0.0}, {0.56}};
  for (auto& b : fe.bearings) b.kxx = 2e6, b.kyy = 5e5;
  UnbalanceConfig c;
  c.speeds_rpm = {900, 4100};
  c.unbalances = {{0.24, 1e-5, 0}};
  c.probes = {{0.3013, 0}, {0.3013, 90}};
  const auto r = EvaluateUnbalance(c, m), x = EvaluateUnbalance(c, in_x), y = EvaluateUnbalance(c, in_y);
  for (size_t s = 0; s < 2; ++s) {
    EXPECT_NEAR(r.response[2 * s].amplitude_m / x.response[2 * s].amplitude_m, 1, 1e-9) << s;
    EXPECT_NEAR(r.response[2 * s + 1].amplitude_m / y.response[2 * s + 1].amplitude_m, 1, 1e-9) << s;
    EXPECT_NEAR(r.response[2 * s].major_m,
                std::max(x.response[2 * s].amplitude_m, y.response[2 * s + 1].amplitude_m), 1e-9 * r.response[2 * s].major_m);
    EXPECT_NEAR(r.response[2 * s].minor_m,
                std::min(x.response[2 * s].amplitude_m, y.response[2 * s + 1].amplitude_m), 1e-9 * r.response[2 * s].major_m);
  }
}

TEST(UnbalanceResponse, ALocationOffTheRotorOrOnAJeffcottIsRefused) {
  UnbalanceConfig c;
  c.speeds_rpm = {1000};
  c.unbalances = {{0.7, 1e-5, 0}};
  c.probes = {{0.2, 0}};
  EXPECT_THROW(EvaluateUnbalance(c, examples::TwoDiskRotor(10)), std::invalid_argument);
  c.unbalances = {{0.2, 1e-5, 0}};
  EXPECT_THROW(EvaluateUnbalance(c, examples::Jeffcott(1, 1, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace studyrun::analytic
