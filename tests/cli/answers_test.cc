// Answers that mean what they say (issue 23): a new user's small studies in
// which each analytic and transient column used to mislead, now checked
// against what the model really does.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

class Answers : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("answers"); }
  void TearDown() override { fs::remove_all(dir_); }
  int64_t Count(const std::string& db, const std::string& sql) { return testing::QueryCount(dir_ + "/" + db, sql); }
  double Real(const std::string& db, const std::string& sql) { return testing::QueryReal(dir_ + "/" + db, sql); }
  std::string dir_;
};

// The paper's simple shaft cut to one mode: its whip lies at 8.30 Hz, below
// the pinned rotor-stator frequency 8.39 Hz; its first band needs mu > 0.0097,
// and above the stator's 24.7 Hz Re S < 0 for good, mu* falling.
std::string OneModeShaft(const std::string& study, const std::string& analytic) {
  return "study: " + study + R"(
model:
  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, youngs_modulus: 2.068e11, modes: 1,
          damping_ratio: 0.005, contact_location: 6.02, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25}
analyses:
  analytic: )" + analytic + R"(
sweep:
  grid:
    model.contact.friction: [0.008, 0.25]
)";
}

TEST_F(Answers, WhipSearchSaysNoneWithItsReasonWhereNoSweepEndCanHelp) {
  // To 50 Hz at mu = 0.008: a band above the stator runs to the sweep's end
  // (clipped), which the old rule read as "look higher". The jump is inside
  // the sweep and mu is below the first band's threshold: none, and no note.
  WriteFile(dir_ + "/a.yaml", OneModeShaft("a", "{max_frequency_hz: 50}"));
  const auto r = RunStudyrun("run a.yaml --db a.db", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Count("a.db", "SELECT count(*) FROM analytic a JOIN cases c USING (case_id) WHERE c.contact_friction = 0.008"
                          " AND a.whip_search = 'none' AND a.whip_search_reason = 'below_threshold' AND a.whip_hz IS NULL"
                          " AND a.suggested_max_frequency_hz IS NULL AND a.friction_threshold > 0.008"
                          " AND EXISTS (SELECT 1 FROM whirl_ranges w WHERE w.case_id = a.case_id AND w.clipped = 1)"),
            1);
  EXPECT_EQ(r.output.find("beyond_sweep"), std::string::npos) << r.output;
  // Raising the sweep end as the old note advised changes nothing.
  WriteFile(dir_ + "/b.yaml", OneModeShaft("a", "{max_frequency_hz: 5000}"));
  ASSERT_EQ(RunStudyrun("run b.yaml --db b.db --quiet", dir_).exit_code, 0);
  EXPECT_EQ(Count("b.db", "SELECT count(*) FROM analytic a JOIN cases c USING (case_id) WHERE c.contact_friction = 0.008"
                          " AND a.whip_search = 'none' AND a.whip_search_reason = 'below_threshold' AND a.whip_hz IS NULL"),
            1);
}

TEST_F(Answers, BeyondSweepOnlyWhereTheSuggestedSweepEndFindsTheWhip) {
  // To 5 Hz the pinned frequency (8.39 Hz) lies above the sweep.
  WriteFile(dir_ + "/s.yaml", OneModeShaft("s", "{max_frequency_hz: 5}"));
  const auto r = RunStudyrun("run s.yaml --db s.db", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // mu = 0.25: beyond the sweep, with 1.25 x 8.3949 rounded up to 3 digits.
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM analytic a JOIN cases c USING (case_id) WHERE c.contact_friction = 0.25"
                          " AND a.whip_search = 'beyond_sweep' AND a.whip_search_reason = 'jump_above_sweep'"
                          " AND a.suggested_max_frequency_hz = 10.5 AND a.whip_hz IS NULL"),
            1);
  // mu = 0.008: a larger sweep finds the jump but no band under it: none.
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM analytic a JOIN cases c USING (case_id) WHERE c.contact_friction = 0.008"
                          " AND a.whip_search = 'none' AND a.whip_search_reason = 'below_threshold'"),
            1);
  EXPECT_NE(r.output.find("note: 1 case has a whip above the analytic sweep"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("to 10.5 Hz"), std::string::npos) << r.output;
  // Following the advice changes the answer: the whip is found, the one the
  // derived sweep finds (the bands below a frequency do not depend on the end).
  WriteFile(dir_ + "/t.yaml", OneModeShaft("s", "{max_frequency_hz: 10.5}"));
  const auto t = RunStudyrun("run t.yaml --db t.db", dir_);
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_EQ(t.output.find("note:"), std::string::npos) << t.output;
  WriteFile(dir_ + "/d.yaml", OneModeShaft("s", "{}"));
  ASSERT_EQ(RunStudyrun("run d.yaml --db d.db --quiet", dir_).exit_code, 0);
  const std::string whip = "SELECT whip_hz FROM analytic a JOIN cases c USING (case_id) WHERE c.contact_friction = 0.25"
                           " AND a.whip_search = 'found'";
  EXPECT_NEAR(Real("t.db", whip), 8.2989, 1e-4);
  EXPECT_NEAR(Real("t.db", whip), Real("d.db", whip), 1e-9);
}

TEST_F(Answers, TheFirstBandAndTheAnyBandThresholdsMeanWhatTheySay) {
  // mu = 0.008 at 50 Hz: below the first band's threshold (no whip), yet a
  // band exists, above the stator; the any-band threshold says so.
  WriteFile(dir_ + "/a.yaml", OneModeShaft("a", "{max_frequency_hz: 50}"));
  ASSERT_EQ(RunStudyrun("run a.yaml --db a.db --quiet", dir_).exit_code, 0);
  const std::string at = " FROM analytic a JOIN cases c USING (case_id) WHERE c.contact_friction = 0.008";
  EXPECT_GT(Real("a.db", "SELECT first_band_friction_threshold" + at), 0.008);
  EXPECT_EQ(Real("a.db", "SELECT first_band_friction_threshold" + at), Real("a.db", "SELECT friction_threshold" + at));
  EXPECT_LT(Real("a.db", "SELECT any_band_friction_threshold" + at), 0.008);
  EXPECT_GT(Real("a.db", "SELECT any_band_friction_threshold_hz" + at), 24.7);  // above the stator's frequency
  EXPECT_EQ(Count("a.db", "SELECT band_count" + at), 1);
  // Wherever mu exceeds the any-band threshold a band exists, and only there.
  EXPECT_EQ(Count("a.db", "SELECT count(*) FROM analytic a JOIN cases c USING (case_id)"
                          " WHERE (c.contact_friction > a.any_band_friction_threshold) <> (a.band_count > 0)"),
            0);
}

// A Jeffcott rotor at 50 Hz on a 5 kg stator: its whip belongs to its one
// mode; a stator tuned within 10 % of it is flagged.
std::string JeffcottOnStator(const std::string& stiffnesses) {
  return R"(study: m
model:
  rotor: {type: jeffcott, mass: 10, stiffness: 986960, damping: 20, radius: 0.05}
  stator: {mass: 5, stiffness: 1.974e6, damping: 50}
  contact: {clearance: 0.0005, friction: 0.6}
analyses:
  analytic: {}
sweep:
  grid:
    model.stator.stiffness: )" + stiffnesses + "\n";
}

TEST_F(Answers, TheWhipNamesItsRotorModeAndFlagsACoincidence) {
  // Stators at 54 Hz (within 10 % of the rotor's 50 Hz) and 100 Hz.
  WriteFile(dir_ + "/m.yaml", JeffcottOnStator("[575580, 1.974e6]"));
  ASSERT_EQ(RunStudyrun("run m.yaml --db m.db --quiet", dir_).exit_code, 0);
  for (const double ks : {575580.0, 1.974e6}) {
    const std::string at = " FROM whip w JOIN cases c USING (case_id) WHERE c.stator_stiffness = " + std::to_string(ks);
    // One mode: it is the whip's, and its pinned frequency is sqrt((k + k_s) / (m + m_s)).
    EXPECT_EQ(Count("m.db", "SELECT whip_mode_k" + at), 1);
    EXPECT_NEAR(Real("m.db", "SELECT whip_mode_hz" + at), 50.0, 1e-3);
    EXPECT_NEAR(Real("m.db", "SELECT whip_mode_pinned_hz" + at), std::sqrt((986960 + ks) / 15.0) / (2 * M_PI), 1e-9);
    EXPECT_NEAR(Real("m.db", "SELECT whip_mode_share" + at), 1.0, 1e-12);
    // The undamped pinned frequency is the jump of mu* to within the damping.
    EXPECT_NEAR(Real("m.db", "SELECT sign_change_hz" + at), Real("m.db", "SELECT whip_mode_pinned_hz" + at), 0.01 * 50);
  }
  EXPECT_EQ(Count("m.db", "SELECT count(*) FROM whip w JOIN cases c USING (case_id) WHERE c.stator_stiffness = 575580"
                          " AND w.coincidence = 1 AND w.coincidence_reason = 'stator_near_mode'"),
            1);
  EXPECT_EQ(Count("m.db", "SELECT count(*) FROM whip w JOIN cases c USING (case_id) WHERE c.stator_stiffness = 1.974e6"
                          " AND w.coincidence = 0 AND w.coincidence_reason IS NULL"),
            1);
}

TEST_F(Answers, AContactNearANodeOfTheWhippingModeIsFlagged) {
  // The simple shaft rubbing 0.24 m from a support: sqrt(2) sin(pi b / L) = 0.089.
  WriteFile(dir_ + "/n.yaml", OneModeShaft("n", "{}") + "    model.rotor.contact_location: [0.24, 6.02]\n");
  ASSERT_EQ(RunStudyrun("run n.yaml --db n.db --quiet", dir_).exit_code, 0);
  EXPECT_EQ(Count("n.db", "SELECT count(*) FROM whip w JOIN cases c USING (case_id) WHERE c.rotor_contact_location = 0.24"
                          " AND w.whip_mode_k = 1 AND w.coincidence_reason = 'contact_near_node'"),
            Count("n.db", "SELECT count(*) FROM whip w JOIN cases c USING (case_id) WHERE c.rotor_contact_location = 0.24"));
  EXPECT_EQ(Count("n.db", "SELECT count(*) FROM whip w JOIN cases c USING (case_id) WHERE c.rotor_contact_location = 6.02"
                          " AND w.coincidence = 0"),
            1);
}

// Black's Jeffcott rotor (the shipped jeffcott-refine study's) with an imbalance.
std::string BlackJeffcott(const std::string& study, double friction, double imbalance) {
  return "study: " + study + R"(
model:
  rotor: {type: jeffcott, mass: 1171, stiffness: 2.832e5, damping: 182, radius: 0.0889, imbalance: )" +
         std::to_string(imbalance) + R"(}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: )" + std::to_string(friction) + R"(, stiffness: 1.0e9}
analyses:
  analytic: {max_frequency_hz: 20}
  transient:
    speeds_rpm: [60, 140, 330]
    duration_s: 10
)";
}

TEST_F(Answers, ExpectedRegimeUsesTheObservedWordsAndTheSynchronousRub) {
  // mu = 0.25, 10 kg m: the imbalance pushes the rotor onto the stator near
  // its 148 rpm critical speed, where Black's synchronous rub has a solution,
  // but 140 rpm lies inside the whirl band and the run rolls backward: the
  // band comes first. Below the band nothing is sustained: no_contact (the
  // published predicted_regime keeps its word, none).
  WriteFile(dir_ + "/j.yaml", BlackJeffcott("j", 0.25, 10));
  ASSERT_LE(RunStudyrun("run j.yaml --db j.db --quiet", dir_).exit_code, 1);
  EXPECT_EQ(Count("j.db", "SELECT count(*) FROM whirl_whip_map WHERE speed_rpm = 60 AND expected_regime = 'no_contact'"
                          " AND predicted_regime = 'none' AND observed_regime = 'no_contact'"),
            1);
  EXPECT_EQ(Count("j.db", "SELECT count(*) FROM whirl_whip_map WHERE speed_rpm = 140 AND expected_regime = 'backward_whirl'"
                          " AND observed_regime = 'backward_whirl'"),
            1);
  EXPECT_EQ(Count("j.db", "SELECT count(*) FROM whirl_whip_map WHERE speed_rpm = 330 AND expected_regime = 'backward_whip'"),
            1);
  // mu = 0.005 has no band: at 140 rpm the synchronous rub is expected, and
  // the run precesses forward at the running speed.
  WriteFile(dir_ + "/f.yaml", BlackJeffcott("f", 0.005, 10));
  ASSERT_LE(RunStudyrun("run f.yaml --db f.db --quiet", dir_).exit_code, 1);
  EXPECT_EQ(Count("f.db", "SELECT count(*) FROM whirl_whip_map WHERE speed_rpm = 140 AND expected_regime = 'forward_rub'"
                          " AND predicted_regime = 'none' AND abs(precession_hz - 140 / 60.0) < 0.01 * 140 / 60.0"),
            1);
  // Without imbalance no synchronous rub anywhere.
  WriteFile(dir_ + "/g.yaml", BlackJeffcott("g", 0.005, 0));
  ASSERT_LE(RunStudyrun("run g.yaml --db g.db --quiet", dir_).exit_code, 1);
  EXPECT_EQ(Count("g.db", "SELECT count(*) FROM whirl_whip_map WHERE expected_regime = 'forward_rub'"), 0);
  // Every word is one the observed regime uses.
  for (const char* db : {"j.db", "f.db", "g.db"})
    EXPECT_EQ(Count(db, "SELECT count(*) FROM whirl_whip_map WHERE expected_regime NOT IN (SELECT name FROM regimes)"), 0);
}

}  // namespace
}  // namespace studyrun

namespace studyrun {
namespace {

TEST_F(Answers, BarthasStiffContactRunIsABouncingWhip) {
  // The shipped study: at constant speed with a very stiff contact the rotor
  // bounces (contact fraction 0.13-0.25) while precessing backward at the
  // coupled frequency: regime partial_rub by the contract, observed backward_whip.
  const auto r = RunStudyrun("run " STUDYRUN_SOURCE_DIR "/studies/bartha2000-rig.yaml --db b.db --quiet", dir_);
  ASSERT_LE(r.exit_code, 1) << r.output;
  const std::string stiff = " FROM whirl_whip_map WHERE rotor_modes = 7 AND regime = 'partial_rub'";
  ASSERT_GT(Count("b.db", "SELECT count(*)" + stiff), 0);
  EXPECT_EQ(Count("b.db", "SELECT count(*)" + stiff + " AND observed_regime = 'backward_whip' AND contact_fraction < 0.99"
                          " AND contact_fraction >= 0.1"),
            Count("b.db", "SELECT count(*)" + stiff));
  // A run in full contact keeps its regime word.
  EXPECT_EQ(Count("b.db", "SELECT count(*) FROM whirl_whip_map WHERE contact_fraction >= 0.99 AND observed_regime <> regime"), 0);
}

}  // namespace
}  // namespace studyrun

namespace studyrun {
namespace {

std::string ImpactStudy(const std::string& study, const std::string& initial, double imbalance = 0) {
  return "study: " + study + R"(
model:
  rotor: {type: jeffcott, mass: 1171, stiffness: 2.832e5, damping: 182, radius: 0.0889, imbalance: )" +
         std::to_string(imbalance) + R"(}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e9}
analyses:
  analytic: {max_frequency_hz: 20}
  transient:
    speeds_rpm: [120, 200, 330]
    duration_s: 10
)" + initial;
}

TEST_F(Answers, ARadialImpactStartsARubThatTheDefaultStartNeverReaches) {
  // Black's Jeffcott rotor from the default start: it bounces off and never
  // touches again, and the note names what would touch.
  WriteFile(dir_ + "/d.yaml", ImpactStudy("d", ""));
  const auto d = RunStudyrun("run d.yaml --db d.db", dir_);
  ASSERT_EQ(d.exit_code, 0) << d.output;
  EXPECT_EQ(Count("d.db", "SELECT count(*) FROM transient WHERE regime = 'no_contact'"), 3);
  for (const char* said : {"none of the 3 transient runs reached contact", "started just touching (|Z_r(b)| = 1.0005 C_r)",
                           "impact_velocity", "from: analytic", "model.rotor.imbalance = "})
    EXPECT_NE(d.output.find(said), std::string::npos) << said << "\n" << d.output;
  EXPECT_EQ(d.output.find("raise initial.eccentricity above 1"), std::string::npos) << d.output;
  // Struck at 1 m/s into the stator the rub begins and settles where the
  // analytic model says: rolling at omega r / C_r in the band, whip above the onset.
  WriteFile(dir_ + "/i.yaml", ImpactStudy("i", "    initial: {impact_velocity: 1.0}\n"));
  const auto i = RunStudyrun("run i.yaml --db i.db", dir_);
  ASSERT_EQ(i.exit_code, 0) << i.output;
  EXPECT_EQ(i.output.find("reached contact"), std::string::npos) << i.output;
  EXPECT_EQ(Count("i.db", "SELECT count(*) FROM whirl_whip_map WHERE observed_regime = expected_regime"), 3);
  // (rolling on the contact spring's deflection: |e| = C_r + N / k_L)
  for (const double rpm : {120.0, 200.0}) {
    const std::string at = " FROM transient WHERE speed_rpm = " + std::to_string(rpm);
    const double rolling = rpm / 60 * 0.0889 / (0.04445 + Real("i.db", "SELECT mean_normal_force_n" + at) / 1.0e9);
    EXPECT_NEAR(Real("i.db", "SELECT precession_hz" + at), -rolling, 1e-3 * rolling);
  }
  EXPECT_NEAR(Real("i.db", "SELECT precession_hz FROM transient WHERE speed_rpm = 330"),
              -Real("i.db", "SELECT whip_hz FROM whip"), 0.02 * 8.3);
}

TEST_F(Answers, TheImbalanceTheNoteNamesDoesTouch) {
  WriteFile(dir_ + "/d.yaml", ImpactStudy("d", ""));
  const auto d = RunStudyrun("run d.yaml --db d.db", dir_);
  const auto at = d.output.find("touches at ");
  ASSERT_NE(at, std::string::npos) << d.output;
  const double rpm = std::stod(d.output.substr(at + 11));
  const auto from = d.output.find("model.rotor.imbalance = ", at);
  const double imbalance = std::stod(d.output.substr(from + 24));
  EXPECT_EQ(rpm, 200);  // the study's speed nearest the 148 rpm critical speed needs the least
  // Its free response at the contact is C_r: m a omega^2 / |k - m omega^2 + j c omega| (Jeffcott).
  const double w = rpm * 2 * M_PI / 60;
  EXPECT_NEAR(imbalance * w * w / std::hypot(2.832e5 - 1171 * w * w, 182 * w), 0.04445, 0.04445 * 2e-3);
  // With 1.5 times that imbalance the run at that speed touches.
  WriteFile(dir_ + "/u.yaml", ImpactStudy("u", "", 1.5 * imbalance));
  ASSERT_LE(RunStudyrun("run u.yaml --db u.db --quiet", dir_).exit_code, 1);
  EXPECT_EQ(Count("u.db", "SELECT count(*) FROM transient WHERE speed_rpm = 200 AND regime <> 'no_contact'"), 1);
}

}  // namespace
}  // namespace studyrun

namespace studyrun {
namespace {

TEST_F(Answers, WhipAtSpeedFollowsTheTransientOfAGyroscopicRotor) {
  // A 300 kg disk of polar inertia 300 kg m^2 on the simple shaft, rubbing
  // 2 m from a support: whipping, the rotor spins at the running speed and
  // the tilting mode softens, so the whip falls with speed; the rolling
  // whip (gyroscopics at Omega C_r / r) does not move.
  WriteFile(dir_ + "/g.yaml", R"(study: gyro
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
  transient:
    speeds_rpm: [600, 1500]
    duration_s: 10
    initial: {from: analytic}
)");
  ASSERT_EQ(RunStudyrun("run g.yaml --db g.db --quiet", dir_).exit_code, 0);
  EXPECT_EQ(Count("g.db", "SELECT count(*) FROM whip_at_speed WHERE transient_whip_hz IS NOT NULL"), 2);
  for (const char* rpm : {"600", "1500"}) {
    const std::string at = std::string(" FROM whip_at_speed WHERE speed_rpm = ") + rpm;
    const double at_speed = Real("g.db", "SELECT whip_hz" + at), rolling = Real("g.db", "SELECT rolling_whip_hz" + at);
    const double observed = Real("g.db", "SELECT transient_whip_hz" + at);
    EXPECT_LT(at_speed, rolling) << rpm;
    EXPECT_LT(std::abs(observed - at_speed), 0.01 * at_speed) << rpm;
    EXPECT_LT(std::abs(observed - at_speed), 0.5 * std::abs(observed - rolling)) << rpm;
    EXPECT_NEAR(Real("g.db", "SELECT difference_hz" + at), observed - at_speed, 1e-12) << rpm;
  }
  EXPECT_LT(Real("g.db", "SELECT whip_hz FROM whip_at_speed WHERE speed_rpm = 1500"),
            Real("g.db", "SELECT whip_hz FROM whip_at_speed WHERE speed_rpm = 600"));
}

}  // namespace
}  // namespace studyrun

namespace studyrun {
namespace {

TEST_F(Answers, OnTheShippedSimpleShaftTheExpectedRegimeIsTheObservedOneButAtTheTransition) {
  const auto r = RunStudyrun("run " STUDYRUN_SOURCE_DIR "/studies/childs2007-simple-shaft-transient.yaml --db s.db", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map"), 20);
  // At L/4 and 360 rpm two bands start below the rolling precession (12 Hz):
  // more than one orbit to settle on, and the run says how to see both.
  const int64_t several = Count("s.db", "SELECT count(*) FROM transient t JOIN cases c USING (case_id) WHERE"
                                        " (SELECT count(*) FROM whirl_ranges w WHERE w.case_id = t.case_id AND"
                                        " w.low_hz < t.speed_rpm / 60.0 * 2) > 1");
  EXPECT_EQ(several, 1);
  EXPECT_NE(r.output.find("note: 1 transient run is at speeds where the analytic model has more than one whirl band"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("analyses.transient.initial.from: [analytic, default]"), std::string::npos) << r.output;
  // The one disagreement: rolling just above the whip onset (Fig. 11's transition).
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE observed_regime <> expected_regime"), 1);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE observed_regime <> expected_regime AND"
                          " rotor_contact_location = 6.02 AND speed_rpm = 260 AND observed_regime = 'backward_whirl'"
                          " AND speed_rpm > onset_rpm"),
            1);
  // At L/4 the 360 rpm run whips inside the second band's speeds: whip is expected there.
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE rotor_contact_location = 3.01 AND speed_rpm = 360"
                          " AND expected_regime = 'backward_whip' AND predicted_regime = 'backward_whip'"),
            1);
  // The paper's model rubs well inside its contact law's range (about 0.09 C_r at most).
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE contact_law_valid = 0"), 0);
  EXPECT_LT(Real("s.db", "SELECT max(peak_penetration_ratio) FROM whirl_whip_map"), 0.1);
}

TEST_F(Answers, ARunThatSinksDeepIntoTheStatorIsFlagged) {
  // Black's Jeffcott rotor struck into a soft linear contact (1e6 N/m) at
  // 200 rpm sinks its normal force's N / k_L, far more than a fifth of C_r.
  WriteFile(dir_ + "/p.yaml", R"(study: p
model:
  rotor: {type: jeffcott, mass: 1171, stiffness: 2.832e5, damping: 182, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e9}
analyses:
  analytic: {max_frequency_hz: 20}
  transient:
    speeds_rpm: [200]
    duration_s: 10
    initial: {impact_velocity: 1.0}
sweep:
  grid:
    model.contact.stiffness: [1.0e6, 1.0e9]
)");
  ASSERT_LE(RunStudyrun("run p.yaml --db p.db --quiet", dir_).exit_code, 1);
  const std::string soft = " FROM whirl_whip_map WHERE contact_stiffness = 1.0e6";
  EXPECT_EQ(Count("p.db", "SELECT contact_law_valid" + soft), 0);
  EXPECT_NEAR(Real("p.db", "SELECT peak_penetration_m" + soft), Real("p.db", "SELECT peak_normal_force_n" + soft) / 1.0e6,
              1e-12);
  EXPECT_EQ(Count("p.db", "SELECT contact_law_valid FROM whirl_whip_map WHERE contact_stiffness = 1.0e9"), 1);
}

}  // namespace
}  // namespace studyrun

namespace studyrun {
namespace {

const std::string kStartSwept = R"(study: starts
model:
  rotor: {type: jeffcott, mass: 1171, stiffness: 2.832e5, damping: 182, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e9}
analyses:
  analytic: {max_frequency_hz: 20}
  transient:
    speeds_rpm: [200, 330]
    duration_s: 10
sweep:
  grid:
)";

TEST_F(Answers, TheStartIsASweepAxisSoEveryAttractorReachedIsKept) {
  WriteFile(dir_ + "/s.yaml", kStartSwept + "    analyses.transient.initial.from: [analytic, default]\n");
  const auto plan = RunStudyrun("plan s.yaml", dir_);
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  EXPECT_NE(plan.output.find("analytic"), std::string::npos) << plan.output;
  ASSERT_EQ(RunStudyrun("run s.yaml --db s.db --quiet", dir_).exit_code, 0);
  // From the analytic orbits the rotor whirls and whips; from the default start it never touches.
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE transient_initial_from = 'analytic'"
                          " AND observed_regime = expected_regime"),
            2);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE transient_initial_from = 'default'"
                          " AND observed_regime = 'no_contact'"),
            2);
  EXPECT_EQ(Count("s.db", "SELECT count(DISTINCT hash) FROM cases"), 2);
  // The analytic start's case is the case of the study that fixes it there
  // (its runs start the same way): the same precession to the bit.
  std::string fixed = kStartSwept + "    model.contact.friction: [0.25]\n";
  fixed.replace(fixed.find("    duration_s: 10\n"), 19, "    duration_s: 10\n    initial: {from: analytic}\n");
  WriteFile(dir_ + "/a.yaml", fixed);
  ASSERT_EQ(RunStudyrun("run a.yaml --db a.db --quiet", dir_).exit_code, 0);
  for (const char* rpm : {"200", "330"})
    EXPECT_EQ(Real("a.db", std::string("SELECT precession_hz FROM transient WHERE speed_rpm = ") + rpm),
              Real("s.db", std::string("SELECT precession_hz FROM whirl_whip_map WHERE transient_initial_from = 'analytic'"
                                       " AND speed_rpm = ") + rpm));
}

TEST_F(Answers, AStartThatIsNoneOfTheWordsIsRefusedWhereItIsWritten) {
  WriteFile(dir_ + "/s.yaml", kStartSwept + "    analyses.transient.initial.from: [analytic, sideways]\n");
  const auto r = RunStudyrun("run s.yaml --db s.db", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml:13:49:"), std::string::npos) << r.output;  // the word itself
  EXPECT_NE(r.output.find("analyses.transient.initial.from"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("a start is default or analytic, got sideways"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ + "/s.db"));
  WriteFile(dir_ + "/t.yaml", kStartSwept + "    analyses.transient.initial.from: [default, default]\n");
  EXPECT_EQ(RunStudyrun("plan t.yaml", dir_).exit_code, 2);
}

}  // namespace
}  // namespace studyrun

namespace studyrun {
namespace {

TEST_F(Answers, ADivergedRunIsNoSignThatNothingTouched) {
  // Bearings whose cross-coupling (kxy = -kyx = 20 times their direct
  // stiffness) destabilises the rotor: the run fails (diverged), and the note
  // that nothing reached the stator, with its advice to strike it, must not
  // follow. (A start deep inside a later contact, the other way a run
  // diverged at once, is refused by plan: contacts-start-inside-a-later-contact.yaml.)
  WriteFile(dir_ + "/dv.yaml", R"(study: dv
model:
  rotor:
    type: finite_element
    material: {density: 7850, youngs_modulus: 2.0e11, poisson_ratio: 0.3}
    sections: [{length: 1.0, diameter: 0.05, elements: 10}]
    bearings:
      - {location: 0.0, kxx: 1.0e7, kyy: 1.0e7, kxy: 2.0e8, kyx: -2.0e8, cxx: 10, cyy: 10}
      - {location: 1.0, kxx: 1.0e7, kyy: 1.0e7, kxy: 2.0e8, kyx: -2.0e8, cxx: 10, cyy: 10}
    modes: 4
    damping_ratio: 0.001
  contacts:
    - {location: 0.5, radius: 0.025, clearance: 2.0e-4, friction: 0.3, stator: {mass: 2, stiffness: 1.0e6, damping: 50}}
analyses:
  transient: {speeds_rpm: [3000], duration_s: 0.5}
)");
  const auto r = RunStudyrun("run dv.yaml --db dv.db", dir_);
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(Count("dv.db", "SELECT count(*) FROM transient WHERE status = 'failed'"), 1);
  EXPECT_EQ(r.output.find("reached contact"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace studyrun
