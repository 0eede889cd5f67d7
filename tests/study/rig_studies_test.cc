// The shipped studies of the paper's two test rigs (studies/yu2002-rig.yaml,
// studies/bartha2000-rig.yaml) run and give the README's Table 1 figures:
// each against the paper where the README says they agree, and each
// transient against the study's own analytic answer.
#include <cmath>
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

}  // namespace
}  // namespace studyrun
