// A finite-element study end to end: the views it fills (rotor_modes for
// every case, modes for the modal analysis, a column per swept record field),
// through shards and merge, and the hashes of earlier studies unchanged by
// the parameters this rotor type added.
#include <filesystem>

#include <gtest/gtest.h>

#include "engine/study/plan.h"
#include "engine/study/study_reader.h"
#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

class FiniteElementCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("fe-cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  int64_t Count(const std::string& db, const std::string& sql) { return testing::QueryCount(dir_ + "/" + db, sql); }
  std::string dir_;
};

const char* kStudy = R"(study: fe-cli
model:
  rotor:
    type: finite_element
    material: {density: 7810, youngs_modulus: 2.11e11, poisson_ratio: 0.3}
    sections: [{length: 0.56, diameter: 0.01, elements: 10}]
    disks: [{location: 0.28, mass: 0.8, polar_inertia: 6.52e-4, diametral_inertia: 3.53e-4}]
    bearings: [{location: 0, stiffness: 2.0e6, damping: 40}, {location: 0.56, stiffness: 2.0e6}]
    modes: 3
    damping_ratio: 0.01
    gyroscopic: true
    contact_location: 0.366
    radius: 0.005
  stator: {mass: 0.5, stiffness: 1.2e5, damping: 20}
  contact: {clearance: 0.000376, friction: 0.3}
analyses:
  modal: {speeds_rpm: [0, 3000, 6000], modes: 3}
  analytic: {max_frequency_hz: 400}
sweep:
  grid:
    model.rotor.disks[0].mass: [0.8, 1.2, 1.6]
    model.rotor.bearings[1].stiffness: [1.0e6, 2.0e6]
)";

TEST_F(FiniteElementCli, FillsRotorModesModesAndRecordColumnsAndMergesThem) {
  WriteFile(dir_ + "/s.yaml", kStudy);
  const auto r = RunStudyrun("run s.yaml --db whole.db", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Count("whole.db", "SELECT count(*) FROM cases WHERE status = 'done'"), 6);
  EXPECT_EQ(Count("whole.db", "SELECT count(*) FROM rotor_modes"), 6 * 3);
  EXPECT_EQ(Count("whole.db", "SELECT count(*) FROM modes"), 6 * 3 * 3 * 2);  // cases x speeds x modes x directions
  // A column per swept field, equal to the field of the stored list.
  EXPECT_EQ(Count("whole.db", "SELECT count(*) FROM cases WHERE rotor_disks_0_mass = json_extract(rotor_disks, '$[0].mass')"
                              " AND rotor_bearings_1_stiffness IN (1.0e6, 2.0e6)"),
            6);
  // A heavier disk lowers the first natural frequency.
  EXPECT_EQ(Count("whole.db",
                  "SELECT (SELECT frequency_hz FROM rotor_modes m JOIN cases c USING (case_id) WHERE k = 1 AND"
                  " rotor_disks_0_mass = 1.6 AND rotor_bearings_1_stiffness = 2.0e6) <"
                  " (SELECT frequency_hz FROM rotor_modes m JOIN cases c USING (case_id) WHERE k = 1 AND"
                  " rotor_disks_0_mass = 0.8 AND rotor_bearings_1_stiffness = 2.0e6)"),
            1);
  // Forward above backward at speed for the gyroscopically split modes.
  EXPECT_EQ(Count("whole.db", "SELECT count(*) FROM modes f JOIN modes b USING (case_id, speed_rpm, k) WHERE"
                              " f.whirl = 'forward' AND b.whirl = 'backward' AND f.speed_rpm = 6000 AND k = 2 AND"
                              " f.frequency_hz > b.frequency_hz"),
            6);
  // Shards and merge carry all of it.
  ASSERT_EQ(RunStudyrun("run s.yaml --shard 1/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("run s.yaml --shard 2/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge m.db fe-cli-shard-2-of-2.db fe-cli-shard-1-of-2.db", dir_).exit_code, 0);
  for (const char* view : {"rotor_modes", "modes"})
    EXPECT_EQ(Count("m.db", std::string("SELECT count(*) FROM ") + view), Count("whole.db", std::string("SELECT count(*) FROM ") + view))
        << view;
  EXPECT_EQ(Count("m.db", "SELECT count(DISTINCT rotor_disks_0_mass) FROM cases"), 3);
  // Resume: nothing to do.
  const auto again = RunStudyrun("run s.yaml --db whole.db", dir_);
  EXPECT_NE(again.output.find("6 already done, 0 run"), std::string::npos) << again.output;
}

TEST(FiniteElementHashes, EarlierStudiesKeepTheirCaseHashes) {
  // The hashes the first release gave the shipped simple-shaft studies
  // (studyrun 314806c): the parameters added since enter a hash only when set.
  const study::Study s = study::ReadStudyFile(STUDYRUN_SOURCE_DIR "/studies/childs2007-simple-shaft.yaml");
  const study::Plan plan(s);
  EXPECT_EQ(plan.Hash(plan.Case(0)), "5d3364012a38d899c1a7cb287998013d");
  EXPECT_EQ(plan.Hash(plan.Case(3)), "7018be18f3be74666cb7019d25d02097");
  const study::Study t =
      study::ReadStudyFile(STUDYRUN_SOURCE_DIR "/tests/fixtures/first-release/childs2007-simple-shaft-transient.yaml");
  const study::Plan transient(t);
  EXPECT_EQ(transient.Hash(transient.Case(0)), "fa454746033b1bd049c9d26a052d0993");
}

TEST_F(FiniteElementCli, AnImpossibleYoungsModulusFailsTheCaseNamingItNotTheBearings) {
  // Issue 19, item 16: E = 1e300 Pa overflowed the Timoshenko element and the
  // case failed with "the rotor can move as a rigid body ... support it on
  // bearings", and `plan` aborted (an uncaught exception).
  // (With poisson_ratio, G = E / 2.6 keeps phi finite: that rotor is a rigid
  // body on its bearings, solved as one; a given shear modulus overflows phi.)
  std::string study = kStudy;
  const std::string given = "youngs_modulus: 2.11e11, poisson_ratio: 0.3";
  study.replace(study.find(given), given.size(), "youngs_modulus: 1.0e300, shear_modulus: 8.12e10");
  WriteFile(dir_ + "/s.yaml", study);
  const auto plan = RunStudyrun("plan s.yaml", dir_);
  EXPECT_EQ(plan.exit_code, 0) << plan.output;
  EXPECT_NE(plan.output.find("warning: case 1 will fail: model.rotor.material.youngs_modulus: E = 1e+300 Pa overflows"),
            std::string::npos)
      << plan.output;
  const auto run = RunStudyrun("run s.yaml --db e.db --quiet", dir_);
  EXPECT_EQ(Count("e.db", "SELECT count(*) FROM cases WHERE status = 'failed' AND error LIKE "
                          "'model.rotor.material.youngs_modulus: E = 1e+300 Pa overflows%' AND error NOT LIKE '%bearings%'"),
            6)
      << run.output;
}

}  // namespace
}  // namespace studyrun
