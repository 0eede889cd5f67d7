// studies/compressor.yaml runs on the two-plane model and gives the README's
// reading of it: its critical speeds forward and backward, the log decrement
// at the design speed, the conical second mode and the elliptical orbits at
// the journals.
#include <filesystem>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::QueryCount;
using testing::QueryReal;

TEST(CompressorStudy, GivesTheReadmeReading) {
  const std::string dir = testing::TempDir("compressor");
  const auto r = testing::RunStudyrun(fmt::format("run '{}/studies/compressor.yaml' --db c.db --quiet", STUDYRUN_SOURCE_DIR), dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string db = dir + "/c.db";
  auto critical = [&](const char* whirl, int k) {
    return QueryReal(db, fmt::format("SELECT speed_rpm FROM critical_speeds WHERE whirl = '{}' AND k = {}", whirl, k));
  };
  EXPECT_NEAR(critical("forward", 1), 6951.4, 1.0);
  EXPECT_NEAR(critical("backward", 1), 7032.3, 1.0);
  EXPECT_NEAR(critical("backward", 2), 13791.0, 1.0);
  EXPECT_NEAR(critical("forward", 2), 14209.8, 1.0);
  EXPECT_NEAR(QueryReal(db, "SELECT log_decrement FROM modes WHERE speed_rpm = 12000 AND whirl = 'forward' AND k = 1"), 0.403,
              0.001);
  // The conical second mode: the journals move, out of phase; mid-span barely.
  EXPECT_LT(QueryReal(db, "SELECT x_amplitude FROM mode_shapes WHERE speed_rpm = 12000 AND whirl = 'forward' AND k = 2 "
                          "AND abs(z - 0.55) < 1e-9"),
            0.2);
  // Tilting pads stiffer in x than in y: the orbit at each journal is an ellipse.
  EXPECT_GT(QueryReal(db, "SELECT major_m / minor_m FROM unbalance_response WHERE speed_rpm = 12000 AND probe = 1"), 1.05);
  EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM bearing_loads WHERE speed_rpm = 12000"), 2);
  std::filesystem::remove_all(dir);
}

// plan says what the machine is before anything runs: the two-plane model's
// frequencies at rest (not the one-plane mean-stiffness ones) and the modal
// and response analyses each case runs.
TEST(CompressorStudy, PlanShowsTheTwoPlaneFrequenciesAndTheAnalyses) {
  const std::string dir = testing::TempDir("compressor-plan");
  const auto r = testing::RunStudyrun(fmt::format("plan '{}/studies/compressor.yaml'", STUDYRUN_SOURCE_DIR), dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("two-plane model"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("116.4, 122, 234.9"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("each case also runs: modal (31 speeds, 6 modes per whirl direction, shapes), unbalance (291 speeds x 4 probes)"),
            std::string::npos)
      << r.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace studyrun
