// A rotor on anisotropic, cross-coupled bearings and a seal end to end: the
// modal analysis runs on the two-plane model and fills `modes` (with the
// whirl of each mode's orbits), the seal has its column, a bearing's eight
// coefficients are in its record's text, the analytic analysis on such
// supports stores its anisotropy_coupling, and a rub analysis on a support
// tabulated against speed is refused before anything is written.
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

class TwoPlaneCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("two-plane-cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  int64_t Count(const std::string& sql) { return testing::QueryCount(dir_ + "/s.db", sql); }
  std::string dir_;
};

// Friswell et al. (2010), example 5.9.2 (6 elements), with cross-coupling and
// a seal at mid-span.
const char* kStudy = R"(study: two-plane-cli
model:
  rotor:
    type: finite_element
    material: {density: 7810, youngs_modulus: 2.11e11, shear_modulus: 8.12e10}
    sections: [{length: 1.5, diameter: 0.05, elements: 6}]
    disks:   # from their geometry, of the shaft's steel
      - {location: 0.5, width: 0.07, inner_diameter: 0.05, outer_diameter: 0.28}
      - {location: 1.0, width: 0.07, inner_diameter: 0.05, outer_diameter: 0.35}
    bearings:
      - {location: 0, kxx: 1.0e6, kyy: 8.0e5, cxx: 200, cyy: 200}
      - {location: 1.5, kxx: 1.0e6, kxy: 2.0e5, kyx: -2.0e5, kyy: 8.0e5, cxx: 200, cyy: 200}
    seals:
      - {location: 0.75, kxx: 1.0e5, kxy: 3.0e4, kyx: -3.0e4, kyy: 1.0e5, cxx: 50, cyy: 50}
    modes: 4
    gyroscopic: true
    contact_location: 0.5
    radius: 0.025
  stator: {mass: 0.5, stiffness: 1.2e5, damping: 20}
  contact: {clearance: 0.0002, friction: 0.3}
analyses:
  modal: {speeds_rpm: [0, 4000, 8000], modes: 3}
)";

TEST_F(TwoPlaneCli, ModalAnalysisOfAnAnisotropicRotorFillsModes) {
  WriteFile(dir_ + "/s.yaml", kStudy);
  const auto r = RunStudyrun("run s.yaml --db s.db", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Count("SELECT count(*) FROM cases WHERE status = 'done'"), 1);
  // Spinning, the lowest pair is a backward and a forward mode (elliptic
  // orbits, one each way); the skew cross-coupling (kxy = -kyx > 0) feeds
  // the forward whirl and damps the backward one (Friswell Sec. 5.6.2).
  EXPECT_EQ(Count("SELECT count(*) FROM modes WHERE speed_rpm = 4000 AND k = 1 AND whirl IN ('forward', 'backward')"), 2);
  EXPECT_EQ(Count("SELECT count(*) FROM modes WHERE speed_rpm = 4000 AND whirl = 'backward' AND k = 1 AND frequency_hz < "
                  "(SELECT frequency_hz FROM modes WHERE speed_rpm = 4000 AND whirl = 'forward' AND k = 1)"),
            1);
  EXPECT_EQ(Count("SELECT count(*) FROM modes WHERE speed_rpm = 4000 AND whirl = 'backward' AND k = 1 AND damping_ratio > "
                  "(SELECT damping_ratio FROM modes WHERE speed_rpm = 4000 AND whirl = 'forward' AND k = 1)"),
            1);
  EXPECT_GE(Count("SELECT count(*) FROM modes"), 3 * 2 * 3 - 3);
  EXPECT_EQ(Count("SELECT count(*) FROM cases WHERE json_extract(rotor_bearings, '$[1].kxy') = 2.0e5 AND "
                  "json_extract(rotor_seals, '$[0].kxy') = 3.0e4"),
            1);
}

TEST_F(TwoPlaneCli, TheAnalyticAnalysisOnAnisotropicSupportsStoresItsCoupling) {
  // Constant anisotropic, cross-coupled supports: the directional analysis
  // runs (issue 22) and says how far its circular orbit holds.
  WriteFile(dir_ + "/s.yaml", std::string(kStudy) + "  analytic: {max_frequency_hz: 100}\n");
  const auto r = RunStudyrun("run s.yaml --db s.db", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Count("SELECT count(*) FROM analytic WHERE anisotropy_coupling > 0 AND anisotropy_coupling < 10"), 1);
}

TEST_F(TwoPlaneCli, ARubAnalysisOnATabulatedSupportIsRefusedAndWritesNothing) {
  std::string study = std::string(kStudy) + "  analytic: {max_frequency_hz: 100}\n";
  const std::string constant = "- {location: 0, kxx: 1.0e6, kyy: 8.0e5, cxx: 200, cyy: 200}";
  study.replace(study.find(constant), constant.size(),
                "- {location: 0, speeds_rpm: [0, 9000], kxx: [1.0e6, 1.0e6], kyy: [8.0e5, 8.0e5], cxx: 200, cyy: 200}");
  WriteFile(dir_ + "/s.yaml", study);
  const auto r = RunStudyrun("run s.yaml --db s.db", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml:10:5: model.rotor.bearings: entry 1 is tabulated against speed"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ + "/s.db"));
}

TEST_F(TwoPlaneCli, BearingTablesAgainstSpeedAreInterpolatedAtEachModalSpeed) {
  // The second bearing as a table whose 4000 rpm row is the constants above:
  // at 4000 rpm the modes are the constant study's; at 8000 rpm (held beyond
  // the table's 6000) they are the 6000 rpm row's, stiffer than at 4000.
  std::string study = kStudy;
  const std::string constant = "- {location: 1.5, kxx: 1.0e6, kxy: 2.0e5, kyx: -2.0e5, kyy: 8.0e5, cxx: 200, cyy: 200}";
  const std::string table =
      "- {location: 1.5, speeds_rpm: [0, 4000, 6000], kxx: [0.8e6, 1.0e6, 1.6e6], kxy: [1.0e5, 2.0e5, 3.0e5], kyx: "
      "[-1.0e5, -2.0e5, -3.0e5], kyy: [0.6e6, 8.0e5, 1.4e6], cxx: 200, cyy: 200, extrapolate: hold}";
  study.replace(study.find(constant), constant.size(), table);
  WriteFile(dir_ + "/s.yaml", kStudy);
  ASSERT_EQ(RunStudyrun("run s.yaml --db c.db", dir_).exit_code, 0);
  WriteFile(dir_ + "/s.yaml", study);
  const auto r = RunStudyrun("run s.yaml --db s.db", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string modes = "SELECT frequency_hz FROM modes WHERE speed_rpm = 4000 AND whirl = 'forward' AND k = 2";
  EXPECT_NEAR(testing::QueryReal(dir_ + "/s.db", modes) / testing::QueryReal(dir_ + "/c.db", modes), 1, 1e-9);
  EXPECT_GT(testing::QueryReal(dir_ + "/s.db", "SELECT frequency_hz FROM modes WHERE speed_rpm = 8000 AND whirl = 'forward' AND k = 2"),
            testing::QueryReal(dir_ + "/c.db", "SELECT frequency_hz FROM modes WHERE speed_rpm = 8000 AND whirl = 'forward' AND k = 2"));
  // The table is stored as its rows (one record each, with its speed).
  EXPECT_EQ(Count("SELECT json_array_length(rotor_bearings) FROM cases"), 4);
  EXPECT_EQ(Count("SELECT json_extract(rotor_bearings, '$[3].speed_rpm') FROM cases"), 6000);
}

}  // namespace
}  // namespace studyrun
