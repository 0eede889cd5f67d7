// The shipped studies of the paper's two test rigs (studies/yu2002-rig.yaml,
// studies/bartha2000-rig.yaml) run and give the README's Table 1 figures:
// each against the paper where the README says they agree, and each
// transient against the study's own analytic answer.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::QueryReal;

class RigStudy : public ::testing::Test {
 protected:
  std::string Run(const std::string& study) {
    dir_ = testing::TempDir("rig");
    const auto r = testing::RunStudyrun(
        fmt::format("run '{}/studies/{}.yaml' --db rig.db", STUDYRUN_SOURCE_DIR, study), dir_);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir_ + "/rig.db";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_;
};

double Whip(const std::string& db, double b, int modes) {
  return QueryReal(db, fmt::format("SELECT whip_hz FROM cases JOIN whip USING (case_id) WHERE rotor_modes = {} "
                                   "AND abs(rotor_contact_location - {}) < 1e-9",
                                   modes, b));
}

TEST_F(RigStudy, YuEtAlReproducesItsTable1Row) {
  const std::string db = Run("yu2002-rig");
  // Calibrated: the stator stiffness makes n = 1 at b = 0.366 m whip at 40 Hz.
  EXPECT_NEAR(Whip(db, 0.366, 1), 40, 0.1);
  // Predictions, within the README's differences from the paper's 42 and 38 Hz.
  EXPECT_NEAR(Whip(db, 0.28, 1), 42, 0.07 * 42);
  EXPECT_NEAR(Whip(db, 0.366, 7), 38, 0.04 * 38);
  EXPECT_GT(Whip(db, 0.28, 1), Whip(db, 0.366, 1));  // mid-span contact: stiffer, faster whip
  EXPECT_LT(Whip(db, 0.366, 7), Whip(db, 0.366, 1));  // higher modes bring the whip down
  // The transient whips at the analytic whip frequency of its own case (1 %).
  const double runs = QueryReal(db, "SELECT count(*) FROM whirl_whip_map WHERE regime = 'backward_whip' "
                                    "AND abs(-precession_hz - whip_hz) < 0.01 * whip_hz");
  EXPECT_EQ(runs, 6);
}

TEST_F(RigStudy, BarthaReproducesItsTable1Rows) {
  const std::string db = Run("bartha2000-rig");
  const double one = QueryReal(db, "SELECT whip_hz FROM cases JOIN whip USING (case_id) WHERE rotor_modes = 1");
  const double seven = QueryReal(db, "SELECT min(whip_hz) FROM cases JOIN whip USING (case_id) WHERE rotor_modes = 7");
  EXPECT_NEAR(one, 1600, 0.15 * 1600);
  EXPECT_NEAR(seven, 653, 0.07 * 653);
  EXPECT_LT(seven, 0.5 * one);  // the paper's point: the seven-mode whip is far below the one-mode whip
  // Very stiff contact, constant speed: the dominant precession is the analytic whip (2 %) at every speed.
  EXPECT_EQ(QueryReal(db, "SELECT count(*) FROM whirl_whip_map WHERE rotor_modes = 7 AND rotor_polar_inertia = 0 "
                          "AND abs(-dominant_hz - whip_hz) < 0.02 * whip_hz"),
            4);
  // The free rotor whips below the stiff-contact frequency while it is still fast
  // (the Hertz contact softens the stator, as in the paper's 492-614 Hz).
  const double free_whip = QueryReal(db, "SELECT avg(-t.precession_hz) FROM precession_track t JOIN cases c USING (case_id) "
                                         "WHERE c.rotor_polar_inertia > 0 AND t.i = 1");
  EXPECT_GT(free_whip, 400);
  EXPECT_LT(free_whip, seven);
}

// studies/bartha2000-rig-calibrated.yaml: the shaft's diameter and the disk's
// mass fitted by scripts/calibrate-bartha to two of the paper's figures (the
// seven-mode band starts at 50 Hz, the one-mode whip is 1600 Hz). The test pins
// the fit (the shipped, rounded values reproduce both to 0.2 %) and reports
// the out-of-sample predictions against the paper's 653 Hz and 78 rpm.
TEST_F(RigStudy, BarthaCalibratedReproducesItsFittedFiguresAndPredictsTheRest) {
  const std::string db = Run("bartha2000-rig-calibrated");
  const double start = QueryReal(db, "SELECT min(low_hz) FROM whirl_ranges JOIN cases USING (case_id) "
                                     "WHERE rotor_modes = 7 AND rotor_polar_inertia = 0");
  const double one = QueryReal(db, "SELECT whip_hz FROM cases JOIN whip USING (case_id) WHERE rotor_modes = 1");
  EXPECT_NEAR(start, 50, 0.002 * 50);   // fitted
  EXPECT_NEAR(one, 1600, 0.002 * 1600);  // fitted
  const double seven = QueryReal(db, "SELECT whip_hz FROM cases JOIN whip USING (case_id) WHERE rotor_modes = 7 "
                                     "AND rotor_polar_inertia = 0");
  const double onset = QueryReal(db, "SELECT onset_rpm FROM cases JOIN whip USING (case_id) WHERE rotor_modes = 7 "
                                     "AND rotor_polar_inertia = 0");
  RecordProperty("predicted_whip_7_modes_hz", fmt::format("{:.2f}", seven));
  RecordProperty("predicted_onset_rpm", fmt::format("{:.2f}", onset));
  std::printf("Bartha calibrated: band start %.2f Hz, whip n=1 %.2f Hz (fitted); predicted whip n=7 %.2f Hz "
              "(paper 653), onset %.2f rpm (paper 78)\n", start, one, seven, onset);
  // Out of sample, the fitted rotor whips lower than the assumption-only one
  // (609.8 Hz) and far below the paper's 653 Hz: the paper's three figures do
  // not fit a uniform steel shaft with a mid-span disk (README, Table 1).
  EXPECT_NEAR(seven, 418.3, 0.01 * 418.3);
  EXPECT_LT(seven, 0.75 * 653);
  // The onset follows the whip: Omega = omega_whip C_r / r (r/C_r = 500), in rpm.
  EXPECT_NEAR(onset, seven / 500 * 60, 1e-6 * onset);
  // Started on the whip orbit, the very stiff contact at constant speed whips
  // at the analytic frequency (1 %) at both speeds.
  EXPECT_EQ(QueryReal(db, "SELECT count(*) FROM whirl_whip_map WHERE rotor_modes = 7 AND rotor_polar_inertia = 0 "
                          "AND observed_regime = 'backward_whip' AND abs(-dominant_hz - whip_hz) < 0.01 * whip_hz"),
            2);
}

}  // namespace
}  // namespace studyrun
