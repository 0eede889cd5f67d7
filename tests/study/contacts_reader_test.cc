// model.contacts (contract section "Several contacts"): the first entry is
// the one-contact shorthand bit for bit; later entries are records with their
// own place, law and stator, swept by index; bad entries are refused at the key.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "engine/model/modal_rotor.h"
#include "engine/model/rotor_stations.h"
#include "engine/model/model.h"
#include "engine/study/diagnostics.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"

namespace studyrun::study {
namespace {

const char* kBeam =
    "study: c\n"
    "model:\n"
    "  rotor: {type: uniform_beam, length: 1.0, diameter: 0.02, density: 7800, youngs_modulus: 2.0e11, modes: 4, "
    "damping_ratio: 0.01%s}\n";
const char* kFirst = "{location: 0.3, radius: 0.01, clearance: 2.0e-4, friction: 0.3, law: hunt_crossley, stator: {mass: 1.0, stiffness: 1.0e5, damping: 20}}";

std::string Beam(const std::string& extra = "") {
  std::string s = kBeam;
  s.replace(s.find("%s"), 2, extra);
  return s;
}

// A study of `text` with an analysis (a study names one).
Study Parse(const std::string& text) { return ParseStudy(text + "analyses:\n  analytic: {max_frequency_hz: 100}\n", "c.yaml"); }

std::string HashOf(const std::string& text) {
  const Study s = Parse(text);
  const Plan plan(s);
  return plan.Hash(plan.Case(0));
}

TEST(Contacts, OneEntryIsTheShorthandBitForBit) {
  const std::string shorthand =
      Beam(", contact_location: 0.3") + "";
  const std::string a = Beam(", contact_location: 0.3, radius: 0.01") +
                        "  stator: {mass: 1.0, stiffness: 1.0e5, damping: 20}\n"
                        "  contact: {clearance: 2.0e-4, friction: 0.3, law: hunt_crossley}\n";
  const std::string b = Beam() + "  contacts:\n    - " + kFirst + "\n";
  EXPECT_EQ(HashOf(a), HashOf(b));
  const Study sa = Parse(a), sb = Parse(b);
  EXPECT_EQ(sa.base, sb.base);
}

TEST(Contacts, LaterEntriesAreTypedSitesWithShapesAtEachContact) {
  const std::string text = Beam() + "  contacts:\n    - " + kFirst +
                           "\n    - {location: 0.7, radius: 0.02, clearance: 3.0e-4, friction: 0.1, stator: {type: seal, "
                           "mass: 2.0, stiffness: 2.0e5}}\n";
  const Study s = Parse(text);
  const Plan plan(s);
  const model::Model m = model::BuildModel(plan.Case(0).model);
  const auto sites = model::ContactSites(m);
  ASSERT_EQ(sites.size(), 2u);
  EXPECT_DOUBLE_EQ(sites[0].location, 0.3);
  EXPECT_EQ(sites[0].contact.law, model::ContactLaw::kHuntCrossley);
  EXPECT_DOUBLE_EQ(sites[1].location, 0.7);
  EXPECT_DOUBLE_EQ(sites[1].radius, 0.02);
  EXPECT_DOUBLE_EQ(sites[1].contact.clearance, 3.0e-4);
  EXPECT_EQ(sites[1].contact.law, model::ContactLaw::kLinear);
  ASSERT_NE(sites[1].stator.As<model::SealStator>(), nullptr);
  EXPECT_DOUBLE_EQ(sites[1].stator.As<model::SealStator>()->mass, 2.0);
  // Pinned-pinned beam, Eq. (20): Phi_i(z) = sqrt(2 / (rho A L)) sin(i pi z / L).
  const model::ModalRotor rotor = model::MakeModalRotor(m.rotor);
  ASSERT_EQ(rotor.contacts(), 2u);
  for (size_t i = 0; i < rotor.modes.size(); ++i) {
    const double ratio = std::sin((i + 1) * M_PI * 0.7) / std::sin((i + 1) * M_PI * 0.3);
    EXPECT_NEAR(rotor.ShapeAt(1, i), ratio * rotor.ShapeAt(0, i), 1e-12 * std::abs(rotor.ShapeAt(0, i)) + 1e-15);
  }
  const model::ModalRotor seen = model::AtContact(rotor, 1);
  EXPECT_EQ(seen.contacts(), 1u);
  EXPECT_DOUBLE_EQ(seen.modes[2].shape_at_contact, rotor.ShapeAt(1, 2));
  // Another contact changes the case (its hash) but not the first contact's columns.
  EXPECT_NE(HashOf(text), HashOf(Beam() + "  contacts:\n    - " + kFirst + "\n"));
}

TEST(Contacts, AFieldOfALaterContactIsASweepAxis) {
  const std::string text = Beam() + "  contacts:\n    - " + kFirst +
                           "\n    - {location: 0.7, radius: 0.02, clearance: 3.0e-4, friction: 0.1, stator: {stiffness: 2.0e5}}\n"
                           "sweep:\n  grid:\n    model.contacts[1].clearance: [1.0e-4, 2.0e-4]\n"
                           "    model.contacts[1].stator.stiffness: [1.0e5, 4.0e5]\n    model.contacts[0].friction: [0.2, 0.4]\n";
  const Study s = Parse(text);
  const Plan plan(s);
  ASSERT_EQ(plan.size(), 8u);
  const model::Model m = model::BuildModel(plan.Case(7).model);
  EXPECT_DOUBLE_EQ(m.more_contacts[0].clearance, 2.0e-4);
  EXPECT_DOUBLE_EQ(m.more_contacts[0].stator_stiffness, 4.0e5);
  EXPECT_DOUBLE_EQ(m.contact.friction, 0.4);
  EXPECT_EQ(plan.swept()[0]->path, "contacts[1].clearance");
}

// A finite-element rotor's mesh has a node at every contact, and the modal
// rotor's shape there is the mode's displacement at that node (the full
// model's ShapeAt, which reads the mesh's own interpolation, exact at a node).
TEST(Contacts, AFiniteElementRotorHasItsShapesAtEveryContact) {
  model::Model m;
  model::FiniteElementRotor fe;
  fe.density = 7810;
  fe.youngs_modulus = 2.11e11;
  fe.shear_modulus = 8.12e10;
  fe.sections = {{0.56, 0.01, 0, 7}};
  fe.disks = {{0.24, 0.8, 6.52e-4, 3.53e-4}};
  fe.bearings = {{0.0, 2.0e6, 40}, {0.56, 2.0e6, 40}};
  fe.modes = 4;
  fe.damping_ratio = {0.01};
  fe.contact_location = fe.imbalance_location = 0.366;
  fe.more_contact_locations = {0.1234};  // between the section's nodes (0.08 apart)
  m.rotor.kind = fe;
  const model::ModalRotor rotor = model::MakeModalRotor(m.rotor);
  ASSERT_EQ(rotor.contacts(), 2u);
  const model::FullModalModel full = model::MakeFullModalModel(m.rotor, 4);
  const Eigen::RowVectorXd at = full.ShapeAt(0.1234);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(rotor.ShapeAt(1, i), at(static_cast<Eigen::Index>(i)), 1e-12 * at.cwiseAbs().maxCoeff()) << i;
  EXPECT_NE(std::find(full.nodes.begin(), full.nodes.end(), 0.1234), full.nodes.end());
}

std::string Refusal(const std::string& text) {
  try {
    const Study s = Parse(text);
    const Plan plan(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Contacts, BadEntriesAreRefusedAtTheirKey) {
  const std::string two = Beam() + "  contacts:\n    - " + kFirst + "\n    - ";
  EXPECT_NE(Refusal(two + "{location: 0.7, radius: 0.02, clearance: 3.0e-4, friction: 0.1, stator: {type: modal, modes: []}}\n")
                .find("c.yaml:6:"),
            std::string::npos);
  EXPECT_NE(Refusal(two + "{location: 0.7, radius: 0.02, clearance: 3.0e-4, friction: 0.1}\n").find("model.contacts[1].stator.stiffness: is required"),
            std::string::npos);
  EXPECT_NE(Refusal(two + "{location: 0.3, radius: 0.02, clearance: 3.0e-4, friction: 0.1, stator: {stiffness: 1.0e5}}\n")
                .find("another contact sits at 0.3 m"),
            std::string::npos);
  EXPECT_NE(Refusal(two + "{location: 1.7, radius: 0.02, clearance: 3.0e-4, friction: 0.1, stator: {stiffness: 1.0e5}}\n")
                .find("must lie on the rotor"),
            std::string::npos);
  EXPECT_NE(Refusal(two + "{location: 0.7, radius: 0.02, clearance: -3.0e-4, friction: 0.1, stator: {stiffness: 1.0e5}}\n")
                .find("model.contacts[1].clearance: must be > 0"),
            std::string::npos);
  EXPECT_NE(Refusal(two + "{location: 0.7, radius: 0.02, clearance: 3.0e-4, friction: 0.1, stator: {type: seal, stiffness: 1.0e5}}\n")
                .find("a seal ring has its mass"),
            std::string::npos);
  EXPECT_NE(Refusal(Beam(", contact_location: 0.5") + "  contacts:\n    - " + kFirst + "\n").find("model.rotor.contact_location: with model.contacts"),
            std::string::npos);
  EXPECT_NE(Refusal(Beam() + "  contacts:\n    - " + kFirst + "\n  contact: {clearance: 1.0e-4}\n").find("not both"),
            std::string::npos);
  const std::string jeffcott =
      "study: j\nmodel:\n  rotor: {type: jeffcott, mass: 1.0, stiffness: 1.0e5}\n  contacts:\n"
      "    - {radius: 0.01, clearance: 1.0e-4, friction: 0.2, stator: {mass: 1.0, stiffness: 1.0e5}}\n"
      "    - {location: 0.0, radius: 0.01, clearance: 1.0e-4, friction: 0.2, stator: {mass: 1.0, stiffness: 1.0e5}}\n";
  EXPECT_NE(Refusal(jeffcott).find("a Jeffcott rotor is one point"), std::string::npos);
  EXPECT_NE(Refusal(Beam() + "  contacts:\n    - " + kFirst + "\nsweep:\n  grid:\n    model.contacts[2].clearance: [1.0e-4]\n")
                .find("index 2 does not exist"),
            std::string::npos);
}

}  // namespace
}  // namespace studyrun::study
