// studyrun report: the thin command in engine/cli that checks the database
// as the other commands do and runs scripts/report. The page itself is
// checked in a real browser by the `report` ctest (tests/report).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/test_support.h"

namespace studyrun {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ReportCommand, RefusesAMissingDatabaseAndOneThatIsNotStudyruns) {
  const std::string dir = testing::TempDir("report-refuse");
  auto r = testing::RunStudyrun("report missing.db", dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no database missing.db"), std::string::npos) << r.output;
  testing::WriteFile(dir + "/text.db", "not a database\n");
  r = testing::RunStudyrun("report text.db", dir);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("text.db"), std::string::npos) << r.output;
  // Another program's SQLite file: refused, and left as it was.
  ASSERT_EQ(testing::RunShell("sqlite3 other.db 'CREATE TABLE t (x); INSERT INTO t VALUES (1)'", dir).exit_code, 0);
  const std::string before = Read(dir + "/other.db");
  r = testing::RunStudyrun("report other.db --out pages", dir);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_EQ(Read(dir + "/other.db"), before);
  EXPECT_FALSE(std::filesystem::exists(dir + "/pages"));  // nothing written
  r = testing::RunStudyrun("report", dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(ReportCommand, WritesOnePageNamedAfterTheStudyAndSaysWhere) {
  const std::string dir = testing::TempDir("report-page");
  testing::WriteFile(dir + "/s.yaml", "study: report-page\n" + testing::SimpleShaftModelYaml() +
                                          "analyses:\n  analytic: {max_frequency_hz: 30, curve_points: 200}\n"
                                          "sweep:\n  grid:\n    model.rotor.contact_location: [6.02, 3.01]\n");
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --quiet", dir).exit_code, 0);
  const auto r = testing::RunStudyrun("report s.db --out pages", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page_path = dir + "/pages/report-page-report.html";
  EXPECT_NE(r.output.find("pages/report-page-report.html"), std::string::npos) << r.output;
  const std::string page = Read(page_path);
  // Self-contained: plotly.js inline, no script or style loaded from anywhere.
  EXPECT_NE(page.find("plotly.js v"), std::string::npos);
  // (plotly.js itself holds "<link" and URLs in strings: the browser test checks what is requested.)
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link rel"), std::string::npos);
  // The sections whose views have rows, and not the others.
  EXPECT_NE(page.find("id=\"friction-curves\""), std::string::npos);
  EXPECT_NE(page.find("id=\"analytic-map\""), std::string::npos);
  EXPECT_EQ(page.find("id=\"regime-map\""), std::string::npos);
  EXPECT_EQ(page.find("id=\"campbell\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ReportCommand, SaysSoWhenItsScriptsAreNotThere) {
  const std::string dir = testing::TempDir("report-scripts");
  testing::WriteFile(dir + "/s.yaml", "study: report-scripts\n" + testing::SimpleShaftModelYaml() +
                                          "analyses:\n  analytic: {max_frequency_hz: 30}\n");
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --quiet", dir).exit_code, 0);
  const auto r = testing::RunShell("STUDYRUN_SCRIPTS_DIR=/nonexistent \"$STUDYRUN\" report s.db", dir);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("STUDYRUN_SCRIPTS_DIR"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace studyrun
