// Issue 23 item 10: far above the onset the paper's simple shaft has more
// than one answer, and a study that sweeps the start keeps both. At 3000 rpm
// (20 x the 75.8-233 rpm first band) the seven-mode shaft with the paper's very
// stiff contact (k_L = 1e9 N/m) is started twice: on the analytic whip orbit
// (`from: analytic`) it whips at the analytic whip frequency, 7.78 Hz; from the
// default start (just touching, kicked backward at -7.78 Hz) it rolls in the
// third analytic band, at -96.15 Hz (an independent Boost.Odeint integration
// of the same model from the same start gives -96.148 Hz, issue 23).
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

namespace fs = std::filesystem;

const char* kSimpleShaftAt3000Rpm = R"(study: simple-shaft-attractors
model:
  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, youngs_modulus: 2.068e11, modes: 7,
          damping_ratio: 0.005, contact_location: 6.02, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, law: linear, stiffness: 1.0e9, damping: 0, friction_direction: slip}
analyses:
  analytic: {max_frequency_hz: 120}
  transient:
    speeds_rpm: [3000]
    duration_s: 4
    settle_fraction: 0.5
    initial: {eccentricity: 1.0005, precession_hz: -7.78}
sweep:
  grid:
    analyses.transient.initial.from: [analytic, default]
)";

class SimpleShaftAttractors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir("attractors");
    testing::WriteFile(dir_ + "/s.yaml", kSimpleShaftAt3000Rpm);
  }
  void TearDown() override { fs::remove_all(dir_); }
  double Real(const std::string& db, const std::string& sql) { return testing::QueryReal(dir_ + "/" + db, sql); }
  int64_t Count(const std::string& db, const std::string& sql) { return testing::QueryCount(dir_ + "/" + db, sql); }
  std::string dir_;
};

TEST_F(SimpleShaftAttractors, At3000RpmTheAnalyticStartWhipsAndTheDefaultStartRollsInTheThirdBand) {
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --quiet --jobs 2", dir_).exit_code, 0);
  ASSERT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE speed_rpm = 3000"), 2);
  EXPECT_EQ(Count("s.db", "SELECT count(DISTINCT hash) FROM cases"), 2);
  const std::string analytic = " FROM whirl_whip_map WHERE transient_initial_from = 'analytic'";
  const std::string fallback = " FROM whirl_whip_map WHERE transient_initial_from = 'default'";

  // From the whip orbit: whip at the analytic whip frequency (7.7766 Hz, Table 1's 7.765), sliding.
  EXPECT_EQ(Count("s.db", "SELECT count(*)" + analytic + " AND observed_regime = 'backward_whip'"), 1);
  const double whip = Real("s.db", "SELECT whip_hz" + analytic);
  EXPECT_NEAR(whip, 7.7766, 1e-3);
  EXPECT_NEAR(-Real("s.db", "SELECT precession_hz" + analytic), whip, 0.005 * whip);
  EXPECT_NEAR(-Real("s.db", "SELECT dominant_hz" + analytic), whip, 0.005 * whip);
  EXPECT_GT(Real("s.db", "SELECT slip_ratio" + analytic), 0.5);

  // From the default start: rolling without slip in the third band, not whip.
  EXPECT_EQ(Count("s.db", "SELECT count(*)" + fallback + " AND observed_regime = 'backward_whirl'"), 1);
  const double rolling = -Real("s.db", "SELECT precession_hz" + fallback);
  EXPECT_NEAR(rolling, 96.148, 0.05);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_ranges w JOIN cases c USING (case_id) WHERE "
                          "c.transient_initial_from = 'default' AND w.k = 3 AND " +
                              std::to_string(rolling) + " BETWEEN w.low_hz AND w.high_hz"),
            1);
  EXPECT_LT(Real("s.db", "SELECT slip_ratio" + fallback), 1e-3);
  // Rolling kinematics on the compliant contact: the contact point does not
  // slip, so the precession is Omega r / (C_r + N/k_L) with the run's own mean
  // normal force (1.78 MN: 1.8 mm of penetration, 4 % of C_r).
  const double normal = Real("s.db", "SELECT mean_normal_force_n" + fallback);
  EXPECT_NEAR(normal, 1.78e6, 0.02 * 1.78e6);
  EXPECT_NEAR(rolling, 50.0 * 0.0889 / (0.04445 + normal / 1.0e9), 5e-4 * rolling);
  // Both stay where the linear contact law means something (penetration 15 % and 5 % of C_r).
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE contact_law_valid = 1"), 2);
  // The analytic model expects whip at this speed for both: the default start's
  // run is the other attractor, and the map keeps it beside the whip.
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE expected_regime = 'backward_whip'"), 2);

  // The same answers on one thread, to the bit.
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db one.db --quiet --jobs 1", dir_).exit_code, 0);
  for (const std::string& start : {analytic, fallback})
    EXPECT_EQ(Real("one.db", "SELECT precession_hz" + start), Real("s.db", "SELECT precession_hz" + start));
}

}  // namespace
}  // namespace studyrun
