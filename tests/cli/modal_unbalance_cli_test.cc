// issue 21's analyses end to end: the shipped two-disk-unbalance study fills
// modes (with log_decrement), mode_shapes, critical_speeds,
// unbalance_response and bearing_loads; a Jeffcott study takes its unbalance
// and probe without a location; bad analyses.unbalance input is refused with
// file:line:col, the key and the rule, and nothing is written; the shapes
// are opt-in.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

class ModalUnbalanceCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("modal-unbalance-cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  int64_t Count(const std::string& sql) { return testing::QueryCount(dir_ + "/t.db", sql); }
  double Real(const std::string& sql) { return testing::QueryReal(dir_ + "/t.db", sql); }
  std::string dir_;
};

TEST_F(ModalUnbalanceCli, TheShippedStudyFillsEveryView) {
  const auto run = RunStudyrun("run " STUDYRUN_SOURCE_DIR "/studies/two-disk-unbalance.yaml --db t.db --jobs 1 --quiet", dir_);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(Count("SELECT count(*) FROM modes"), 49 * 8);
  EXPECT_EQ(Count("SELECT count(*) FROM modes WHERE log_decrement IS NULL OR abs(log_decrement - "
                  "6.283185307179586 * damping_ratio / sqrt(1 - damping_ratio * damping_ratio)) > 1e-9"),
            0);
  const int64_t nodes = Count("SELECT count(DISTINCT node) FROM mode_shapes");
  EXPECT_GE(nodes, 29);
  EXPECT_EQ(Count("SELECT count(*) FROM mode_shapes"), 49 * 8 * nodes);
  EXPECT_EQ(Count("SELECT count(*) FROM (SELECT max(max(x_amplitude), max(y_amplitude)) AS a FROM mode_shapes "
                  "GROUP BY speed_rpm, whirl, k) WHERE abs(a - 1) > 1e-12"),
            0);
  // Two forward crossings of 1x below 12000 rpm; the first near 1235 rpm.
  EXPECT_EQ(Count("SELECT count(*) FROM critical_speeds WHERE whirl = 'forward'"), 2);
  EXPECT_NEAR(Real("SELECT speed_rpm FROM critical_speeds WHERE k = 1"), 1234.93, 0.01);
  // 1191 speeds x 3 probes; x 2 bearings.
  EXPECT_EQ(Count("SELECT count(*) FROM unbalance_response"), 1191 * 3);
  EXPECT_EQ(Count("SELECT count(*) FROM bearing_loads"), 1191 * 2);
  // Probes 1 and 2 (0 and 90 degrees on the first disk) read one circle.
  EXPECT_EQ(Count("SELECT count(*) FROM unbalance_response a JOIN unbalance_response b USING (case_id, speed_rpm) "
                  "WHERE a.probe = 1 AND b.probe = 2 AND abs(a.amplitude_m - b.amplitude_m) > 1e-15"),
            0);
  // The response peaks within a 10 rpm step of the first critical speed.
  EXPECT_NEAR(Real("SELECT speed_rpm FROM unbalance_response WHERE probe = 1 AND speed_rpm < 3000 "
                   "ORDER BY amplitude_m DESC LIMIT 1"),
              Real("SELECT speed_rpm FROM critical_speeds WHERE k = 1"), 10);
}

// Results do not depend on --jobs: three cases on one and on two threads
// dump the same views, bit for bit.
TEST_F(ModalUnbalanceCli, ResultsDoNotDependOnTheJobs) {
  std::string text = testing::RunShell("cat " STUDYRUN_SOURCE_DIR "/studies/two-disk-unbalance.yaml", dir_).output;
  text += "sweep:\n  grid:\n    model.rotor.disks[0].mass: [0.8, 1.6, 2.4]\n";
  WriteFile(dir_ + "/s.yaml", text);
  for (const char* jobs : {"1", "2"})
    ASSERT_EQ(RunStudyrun(std::string("run s.yaml --quiet --db j") + jobs + ".db --jobs " + jobs, dir_).exit_code, 0);
  const auto diff = testing::RunShell(
      "STUDYRUN=\"$STUDYRUN\" " STUDYRUN_SOURCE_DIR "/scripts/dump-views j1.db > j1.txt && STUDYRUN=\"$STUDYRUN\" "
      STUDYRUN_SOURCE_DIR "/scripts/dump-views j2.db > j2.txt && grep -c '' j1.txt && cmp j1.txt j2.txt",
      dir_);
  EXPECT_EQ(diff.exit_code, 0) << diff.output;
  EXPECT_GT(testing::QueryCount(dir_ + "/j1.db", "SELECT count(*) FROM mode_shapes"), 0);
  EXPECT_EQ(testing::QueryCount(dir_ + "/j1.db", "SELECT count(*) FROM static_bearing_loads"), 6);
}

const char* kJeffcott = R"(study: jeffcott-unbalance
model:
  rotor: {type: jeffcott, mass: 20, stiffness: 8.0e5, damping: 400, radius: 0.05}
  stator: {mass: 10, stiffness: 1.0e6, damping: 100}
  contact: {clearance: 0.001, friction: 0.2}
analyses:
  unbalance:
    speeds_rpm: [1000, 1909.8593171027441, 3000]
    unbalances: [{magnitude: 2.0e-4}]
    probes: [{angle_deg: 0}]
)";

TEST_F(ModalUnbalanceCli, AJeffcottRotorTakesNoLocations) {
  WriteFile(dir_ + "/j.yaml", kJeffcott);
  const auto run = RunStudyrun("run j.yaml --db t.db --quiet", dir_);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // At w_n = 200 rad/s: U w_n / c = 2e-4 * 200 / 400 = 1e-4 m, lagging 90 degrees.
  EXPECT_NEAR(Real("SELECT amplitude_m FROM unbalance_response WHERE abs(speed_rpm - 1909.86) < 0.01"), 1e-4, 1e-12);
  EXPECT_NEAR(Real("SELECT phase_deg FROM unbalance_response WHERE abs(speed_rpm - 1909.86) < 0.01"), -90, 1e-6);
  EXPECT_EQ(Count("SELECT count(*) FROM bearing_loads"), 3);
  EXPECT_EQ(Count("SELECT count(*) FROM mode_shapes"), 0);
}

void ExpectRefused(const std::string& dir, const std::string& text, const std::string& needle) {
  WriteFile(dir + "/bad.yaml", text);
  const auto run = RunStudyrun("run bad.yaml --db bad.db --quiet", dir);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(needle), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir + "/bad.db")) << "something was written for\n" << text;
}

TEST_F(ModalUnbalanceCli, BadUnbalanceInputIsRefusedWithItsPlaceAndNothingIsWritten) {
  const std::string j(kJeffcott);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = j;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  ExpectRefused(dir_, replaced("[{magnitude: 2.0e-4}]", "[{location: 0.1, magnitude: 2.0e-4}]"),
                "bad.yaml:9:29: analyses.unbalance.unbalances[0].location: a Jeffcott rotor is one point: give no location");
  ExpectRefused(dir_, replaced("[{magnitude: 2.0e-4}]", "[{phase_deg: 10}]"),
                "analyses.unbalance.unbalances[0].magnitude: is required");
  ExpectRefused(dir_, replaced("[{magnitude: 2.0e-4}]", "[{magnitude: -1}]"),
                "bad.yaml:9:30: analyses.unbalance.unbalances[0].magnitude: must be > 0 (kg m)");
  ExpectRefused(dir_, replaced("[{angle_deg: 0}]", "[{angle: 0}]"), "analyses.unbalance.probes[0].angle: unknown key");
  ExpectRefused(dir_, replaced("    probes: [{angle_deg: 0}]\n", ""), "analyses.unbalance.probes: is required");
  ExpectRefused(dir_, replaced("[{magnitude: 2.0e-4}]", "[]"), "analyses.unbalance.unbalances: must be a non-empty list");
  ExpectRefused(dir_, replaced("[1000, ", "[-5, "), "analyses.unbalance.speeds_rpm: speeds must be > 0");
  // A finite-element rotor: a location must be on the rotor (without one, an
  // unbalance sits at rotor.imbalance_location and a probe at the contact).
  std::string fe = std::string(R"(study: fe-unbalance
model:
  rotor:
    type: finite_element
    material: {density: 7810, youngs_modulus: 2.11e11, poisson_ratio: 0.3}
    sections: [{length: 0.56, diameter: 0.01, elements: 10}]
    bearings: [{location: 0, stiffness: 2.0e6}, {location: 0.56, stiffness: 2.0e6}]
    modes: 3
    damping_ratio: 0.01
    contact_location: 0.366
    radius: 0.005
  stator: {mass: 0.5, stiffness: 1.2e5, damping: 20}
  contact: {clearance: 0.000376, friction: 0.3}
analyses:
  unbalance:
    speeds_rpm: [1000]
    unbalances: [{location: 0.61, magnitude: 1.0e-5}]
    probes: [{angle_deg: 0}]
)");
  ExpectRefused(dir_, fe, "bad.yaml:17:29: analyses.unbalance.unbalances[0].location: 0.61 m is off the rotor of case 1 (0 to 0.56 m)");
}

}  // namespace
}  // namespace studyrun
