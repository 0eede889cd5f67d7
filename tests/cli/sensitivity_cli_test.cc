// studyrun sensitivity on a Jeffcott rotor with a point-mass stator: the whip
// frequency sqrt((k_r + k_s)/(m_r + m_s)) does not depend on friction above its
// threshold, nor (to first order) on damping; the stator stiffness drives it.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/test_support.h"

namespace studyrun {
namespace {

const std::string kStudy = "study: jeffcott-sensitivity\n" + testing::PaperJeffcottModelYaml() + R"(analyses:
  analytic: {max_frequency_hz: 30}
sweep:
  sample:
    method: saltelli
    count: 256
    seed: 3
    axes:
      model.contact.friction: {range: [0.3, 0.5]}
      model.stator.stiffness: {range: [2.0e6, 5.0e6]}
      model.rotor.damping: {range: [100, 300]}
)";

TEST(SensitivityCommand, FrictionAboveItsThresholdDoesNotDriveTheWhipFrequency) {
  const std::string dir = testing::TempDir("sensitivity");
  testing::WriteFile(dir + "/s.yaml", kStudy);
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --quiet", dir).exit_code, 0);
  const auto r = testing::RunStudyrun("sensitivity s.db --output whip.whip_hz", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("model.contact.friction"), std::string::npos) << r.output;
  const std::string db = dir + "/s.db";
  auto index = [&](const char* column, const char* parameter) {
    return testing::QueryReal(db, std::string("SELECT ") + column + " FROM sensitivity WHERE output = 'whip.whip_hz' AND "
                                  "parameter = '" + parameter + "'");
  };
  EXPECT_LT(index("total", "model.contact.friction"), 0.01);
  EXPECT_LT(index("total", "model.rotor.damping"), 0.01);
  EXPECT_GT(index("total", "model.stator.stiffness"), 0.95);
  EXPECT_GT(index("first_order", "model.stator.stiffness"), 0.9);
  // Rerunning replaces the rows of that output.
  ASSERT_EQ(testing::RunStudyrun("sensitivity s.db --output whip_hz", dir).exit_code, 0);
  EXPECT_EQ(testing::QueryCount(db, "SELECT count(*) FROM sensitivity"), 3);
  std::filesystem::remove_all(dir);
}

TEST(SensitivityCommand, RefusesWhatItCannotRead) {
  const std::string dir = testing::TempDir("sensitivity-bad");
  std::string sobol = kStudy;
  sobol.replace(sobol.find("saltelli"), 8, "sobol");
  testing::WriteFile(dir + "/s.yaml", sobol);
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --quiet", dir).exit_code, 0);
  auto r = testing::RunStudyrun("sensitivity s.db --output whip_hz", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("method: saltelli"), std::string::npos) << r.output;
  r = testing::RunStudyrun("sensitivity missing.db --output whip_hz", dir);
  EXPECT_EQ(r.exit_code, 2);
  r = testing::RunStudyrun("sensitivity s.db --output 'whip_hz; DROP TABLE runs'", dir);
  EXPECT_EQ(r.exit_code, 2);
  std::filesystem::remove_all(dir);
}

TEST(SensitivityCommand, AViewOrColumnItCannotReadIsAnOptionErrorNamingTheChoices) {
  // Issue 19 item 16: --by sqlite_master was an SQL error (exit 3).
  const std::string dir = testing::TempDir("sensitivity-options");
  std::string study = kStudy;
  study.replace(study.find("count: 256"), 10, "count: 16");
  testing::WriteFile(dir + "/s.yaml", study);
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --quiet", dir).exit_code, 0);
  for (const char* by : {"sqlite_master", "runs", "all_whip", "current_cases", "nothing"}) {
    const auto r = testing::RunStudyrun(std::string("sensitivity s.db --output rootpage --by ") + by, dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    // The views in name order (issue 21's bearing_loads, critical_speeds, ... among them).
    EXPECT_NE(r.output.find(std::string("error: --by ") + by + ": not a view of case results; one of analytic, "),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(", cases, "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(", whip, whip_at_speed, whirl_ranges, whirl_whip_map\n"), std::string::npos) << r.output;
  }
  auto r = testing::RunStudyrun("sensitivity s.db --output whip.nope", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("view whip has no column nope; its columns: case_id, whip_hz, onset_rpm"), std::string::npos)
      << r.output;
  // A view of several rows per case, or a column of words, has no one number per design point.
  r = testing::RunStudyrun("sensitivity s.db --output whirl_ranges.low_hz", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("view whirl_ranges has several rows per case"), std::string::npos) << r.output;
  r = testing::RunStudyrun("sensitivity s.db --output cases.stator_type", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("cases.stator_type holds text ('point_mass'), not a number"), std::string::npos) << r.output;
  EXPECT_EQ(testing::QueryCount(dir + "/s.db", "SELECT count(*) FROM sensitivity"), 0);
  std::filesystem::remove_all(dir);
}

TEST(SensitivityCommand, ADatabaseOfTwoStudiesNamesTheOneItReadsAndStudyPicksAnother) {
  // Issue 19 item 16: it read the latest run's study without saying so.
  const std::string dir = testing::TempDir("sensitivity-two");
  std::string first = kStudy, second = kStudy;
  first.replace(first.find("count: 256"), 10, "count: 32");
  second.replace(second.find("count: 256"), 10, "count: 16");
  second.replace(0, second.find('\n'), "study: second");
  testing::WriteFile(dir + "/a.yaml", first);
  testing::WriteFile(dir + "/b.yaml", second);
  ASSERT_EQ(testing::RunStudyrun("run a.yaml --db s.db --quiet", dir).exit_code, 0);
  ASSERT_EQ(testing::RunStudyrun("run b.yaml --db s.db --quiet --add-study", dir).exit_code, 0);
  auto r = testing::RunStudyrun("sensitivity s.db --output whip_hz", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("note: s.db holds 2 studies (second, jeffcott-sensitivity); reading second, the latest run's: "
                          "--study NAME reads another"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("over 16 base rows of 16"), std::string::npos) << r.output;
  r = testing::RunStudyrun("sensitivity s.db --output whip_hz --study jeffcott-sensitivity", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("over 32 base rows of 32"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("note:"), std::string::npos) << r.output;
  r = testing::RunStudyrun("sensitivity s.db --output whip_hz --study third", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--study third: s.db holds no run of it; its studies: second, jeffcott-sensitivity"),
            std::string::npos)
      << r.output;
  std::filesystem::remove_all(dir);
}

TEST(SensitivityCommand, ReadsATransientColumnAtOneSpeed) {
  // Whip at 400 rpm precesses at the pinned rotor-stator frequency: the stator
  // stiffness drives it, friction above its threshold does not.
  const std::string dir = testing::TempDir("sensitivity-transient");
  std::string study = kStudy;
  const std::string analyses = "  analytic: {max_frequency_hz: 30}\n";
  study.insert(study.find(analyses) + analyses.size(),
               "  transient: {speeds_rpm: [400], duration_s: 4, initial: {from: analytic}}\n");
  study.replace(study.find("count: 256"), 10, "count: 8");
  testing::WriteFile(dir + "/s.yaml", study);
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --quiet", dir).exit_code, 0);
  auto r = testing::RunStudyrun("sensitivity s.db --output transient.precession_hz", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("give --speed RPM, one of 400"), std::string::npos) << r.output;
  r = testing::RunStudyrun("sensitivity s.db --output transient.precession_hz --speed 123", dir);
  EXPECT_EQ(r.exit_code, 2);
  r = testing::RunStudyrun("sensitivity s.db --output precession_hz --by transient --speed 400", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string db = dir + "/s.db";
  EXPECT_GT(testing::QueryReal(db, "SELECT total FROM sensitivity WHERE output = 'transient.precession_hz' AND "
                                   "parameter = 'model.stator.stiffness'"),
            0.9);
  EXPECT_LT(testing::QueryReal(db, "SELECT total FROM sensitivity WHERE output = 'transient.precession_hz' AND "
                                   "parameter = 'model.contact.friction'"),
            0.05);
  EXPECT_EQ(testing::QueryReal(db, "SELECT max(speed_rpm) FROM sensitivity"), 400);
  std::filesystem::remove_all(dir);
}

TEST(SensitivityCommand, IsRefusedWhileARunWritesTheDatabase) {
  // One writer per database: sensitivity writes its table, so it takes the run's lock.
  const std::string dir = testing::TempDir("sensitivity-lock");
  std::string slow = kStudy;
  const std::string analyses = "  analytic: {max_frequency_hz: 30}\n";
  slow.insert(slow.find(analyses) + analyses.size(), "  transient: {speeds_rpm: [150], duration_s: 400}\n");
  testing::WriteFile(dir + "/s.yaml", slow);
  const auto r = testing::RunShell(
      "\"$STUDYRUN\" run s.yaml --db s.db --quiet --jobs 1 & pid=$!; "
      "for i in $(seq 300); do [ -f s.db ] && break; sleep 0.05; done; sleep 0.5; "
      "\"$STUDYRUN\" sensitivity s.db --output whip_hz; echo \"exit $?\"; kill $pid; wait $pid",
      dir);
  EXPECT_NE(r.output.find("exit 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("another studyrun run is writing"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace studyrun

namespace studyrun {
namespace {

// Friction across its threshold (about 0.0097 at c = 182 N s/m): part of the
// design has no whip, so whip.onset_rpm is missing there.
const std::string kAcrossThreshold = "study: across\n" + testing::PaperJeffcottModelYaml() + R"(analyses:
  analytic: {max_frequency_hz: 30}
sweep:
  sample:
    method: saltelli
    count: 256
    seed: 5
    axes:
      model.contact.friction: {range: [0.002, 0.03]}
      model.stator.stiffness: {range: [2.0e6, 5.0e6]}
)";

TEST(SensitivityCommand, SaysHowManyRowsItDroppedAndOffersAnOutputDefinedEverywhere) {
  const std::string dir = testing::TempDir("sensitivity-dropped");
  testing::WriteFile(dir + "/s.yaml", kAcrossThreshold);
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --quiet", dir).exit_code, 0);
  const std::string db = dir + "/s.db";
  const auto r = testing::RunStudyrun("sensitivity s.db --output whip.onset_rpm", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const int64_t used = testing::QueryCount(db, "SELECT DISTINCT rows FROM sensitivity WHERE output = 'whip.onset_rpm'");
  const int64_t dropped = testing::QueryCount(db, "SELECT DISTINCT dropped_rows FROM sensitivity WHERE output = 'whip.onset_rpm'");
  EXPECT_GT(dropped, 0);
  EXPECT_EQ(used + dropped, 256);
  EXPECT_NE(r.output.find(std::to_string(dropped) + " of 256 base rows dropped for whip.onset_rpm"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--output analytic.whip_found"), std::string::npos) << r.output;
  // The indicator is defined everywhere: every row used, none dropped, and
  // friction, which alone crosses the threshold, drives it.
  const auto f = testing::RunStudyrun("sensitivity s.db --output analytic.whip_found", dir);
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_EQ(f.output.find("dropped"), std::string::npos) << f.output;
  EXPECT_EQ(testing::QueryCount(db, "SELECT count(*) FROM sensitivity WHERE output = 'analytic.whip_found'"
                                    " AND rows = 256 AND dropped_rows = 0"),
            2);
  EXPECT_GT(testing::QueryReal(db, "SELECT total FROM sensitivity WHERE output = 'analytic.whip_found'"
                                   " AND parameter = 'model.contact.friction'"),
            0.9);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace studyrun
