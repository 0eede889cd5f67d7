// The whip frequency with the gyroscopic moments at the running speed
// (analytic/whip_at_speed.h): the root of the running speed's
// g = Im S + mu Re S, checked against a direct solve of the modal matrices.
#include <cmath>
#include <complex>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "engine/analytic/whip_at_speed.h"
#include "engine/model/modal_rotor.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"

namespace studyrun::analytic {
namespace {

// The paper's simple shaft as finite elements with a 300 kg disk of polar
// inertia 300 kg m^2 at the contact, 2 m from a support, where mode 1 tilts.
const char* kGyroShaft = R"(study: gyro
model:
  rotor:
    type: finite_element
    beam: euler_bernoulli
    material: {density: 7833, youngs_modulus: 2.068e11, poisson_ratio: 0.3}
    sections:
      - {length: 12.04, diameter: 0.1778, elements: 24}
    disks:
      - {location: 2.0, mass: 300, polar_inertia: 300, diametral_inertia: 150}
    bearings:
      - {location: 0, stiffness: 1.0e12}
      - {location: 12.04, stiffness: 1.0e12}
    modes: 3
    damping_ratio: 0.005
    gyroscopic: true
    contact_location: 2.0
    radius: 0.0889
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25}
analyses:
  analytic: {max_frequency_hz: 50}
)";

model::Model GyroShaft(bool gyroscopic = true) {
  std::string text = kGyroShaft;
  if (!gyroscopic) text.replace(text.find("gyroscopic: true"), 16, "gyroscopic: false");
  const study::Study s = study::ParseStudy(text, "gyro.yaml");
  const study::Plan plan(s);
  model::CaseValues v;
  plan.CaseInto(0, v);
  return model::BuildModel(v.model);
}

// g = Im S + mu Re S at backward precession hz with the rotor spinning at
// omega, from the modal matrices: A = Lambda - W^2 - j W D - omega W G.
double DirectG(const model::Model& m, const model::ModalRotor& r, double hz, double omega) {
  const auto n = static_cast<Eigen::Index>(r.modes.size());
  const double w = 2 * M_PI * hz;
  Eigen::MatrixXcd a(n, n);
  Eigen::VectorXcd phi(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto ui = static_cast<size_t>(i);
    phi(i) = r.modes[ui].shape_at_contact;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto uj = static_cast<size_t>(j);
      a(i, j) = std::complex<double>(-omega * w * r.Gyroscopic(ui, uj), -w * r.Damping(ui, uj));
    }
    a(i, i) += std::pow(r.modes[ui].natural_frequency, 2) - w * w;
  }
  const std::complex<double> alpha = phi.transpose() * a.partialPivLu().solve(phi);
  // The point-mass stator 139 kg, 3.361e6 N/m, 216 N s/m at -w, Eq. (7).
  const std::complex<double> beta = 1.0 / std::complex<double>(3.361e6 - 139 * w * w, -216 * w);
  const std::complex<double> s = alpha + beta;
  return s.imag() + m.contact.friction * s.real();
}

TEST(WhipAtSpeed, IsARootOfTheRunningSpeedsFrictionBalance) {
  const model::Model m = GyroShaft();
  const model::ModalRotor rotor = model::MakeModalRotor(m.rotor);
  ASSERT_FALSE(rotor.gyroscopic.empty());
  AnalyticConfig config;
  config.max_frequency_hz = 50;
  const AnalyticCaseResult a = EvaluateAnalytic(config, m, rotor);
  ASSERT_TRUE(a.whirl.whip_hz);
  double previous = *a.whirl.whip_hz;
  for (double rpm : {300.0, 600.0, 1500.0, 3000.0}) {
    const auto hz = WhipAtSpeedHz(a, config, m, rotor, rpm);
    ASSERT_TRUE(hz) << rpm;
    const double omega = rpm * 2 * M_PI / 60;
    // g changes sign across it: the band's upper edge (g <= 0 inside, below).
    EXPECT_LE(DirectG(m, rotor, *hz * (1 - 1e-7), omega), 0) << rpm;
    EXPECT_GT(DirectG(m, rotor, *hz * (1 + 1e-7), omega), 0) << rpm;
    // The backward mode softens as the speed rises: the whip falls.
    EXPECT_LT(*hz, previous) << rpm;
    previous = *hz;
  }
}

TEST(WhipAtSpeed, IsTheRollingWhipAtTheOnsetAndWithoutGyroscopics) {
  const model::Model m = GyroShaft();
  const model::ModalRotor rotor = model::MakeModalRotor(m.rotor);
  AnalyticConfig config;
  config.max_frequency_hz = 50;
  const AnalyticCaseResult a = EvaluateAnalytic(config, m, rotor);
  ASSERT_TRUE(a.onset_rpm);
  // At the onset the running speed is the rolling speed of the whip itself.
  EXPECT_NEAR(*WhipAtSpeedHz(a, config, m, rotor, *a.onset_rpm), *a.whirl.whip_hz, 1e-9 * *a.whirl.whip_hz);
  const model::Model plain = GyroShaft(false);
  const model::ModalRotor still = model::MakeModalRotor(plain.rotor);
  const AnalyticCaseResult b = EvaluateAnalytic(config, plain, still);
  EXPECT_EQ(*WhipAtSpeedHz(b, config, plain, still, 3000), *b.whirl.whip_hz);
}

}  // namespace
}  // namespace studyrun::analytic
