// The modal description every rotor reduces to: Jeffcott's one mode, and the
// pinned-pinned beam's mass-normalised sine modes of Eq. (20).
#include "engine/model/modal_rotor.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun::model {
namespace {

TEST(ModalRotor, JeffcottIsOneModeOfItsMassStiffnessAndDamping) {
  const Model m = testing::SimpleJeffcott();
  const auto& j = studyrun::testing::Jeffcott(m.rotor);
  const auto modes = MakeModalRotor(m.rotor).modes;
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_DOUBLE_EQ(modes[0].natural_frequency, std::sqrt(j.stiffness / j.mass));
  EXPECT_DOUBLE_EQ(modes[0].shape_at_contact, 1 / std::sqrt(j.mass));
  EXPECT_DOUBLE_EQ(modes[0].damping_ratio, j.damping / (2 * std::sqrt(j.stiffness * j.mass)));
}

TEST(ModalRotor, BeamModesAreMassOrthonormalAndGrowAsTheSquareOfTheirIndex) {
  // int_0^L rho A Phi_i Phi_j dz = delta_ij, by the midpoint rule over the
  // mode shapes sampled through the contact location.
  Model m = testing::SimpleShaft(5, 6.02);
  const auto& b = studyrun::testing::Beam(m.rotor);
  const double rho_a = b.density * SectionArea(b);
  const int n = 4000;
  double gram[5][5] = {};
  for (int k = 0; k < n; ++k) {
    studyrun::testing::Beam(m.rotor).contact_location = b.length * (k + 0.5) / n;
    const auto modes = MakeModalRotor(m.rotor).modes;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j)
        gram[i][j] += rho_a * modes[static_cast<size_t>(i)].shape_at_contact * modes[static_cast<size_t>(j)].shape_at_contact *
                      b.length / n;
  }
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) EXPECT_NEAR(gram[i][j], i == j ? 1.0 : 0.0, 1e-6) << i << "," << j;
  const auto modes = MakeModalRotor(m.rotor).modes;
  for (size_t i = 0; i < modes.size(); ++i)
    EXPECT_NEAR(modes[i].natural_frequency / modes[0].natural_frequency, double((i + 1) * (i + 1)), 1e-12);
  // The first: sqrt(EI / rho A) (pi / L)^2.
  EXPECT_DOUBLE_EQ(modes[0].natural_frequency,
                   std::sqrt(b.youngs_modulus * SectionInertia(b) / rho_a) * std::pow(M_PI / b.length, 2));
}

TEST(ModalRotor, AContactOnAModesNodeGivesThatModeNoShape) {
  const auto modes = MakeModalRotor(testing::SimpleShaft(4, 6.02).rotor).modes;  // mid-span
  EXPECT_NEAR(modes[1].shape_at_contact, 0, 1e-15);
  EXPECT_NEAR(modes[3].shape_at_contact, 0, 1e-15);
  EXPECT_GT(std::abs(modes[0].shape_at_contact), 0);
}

}  // namespace
}  // namespace studyrun::model
