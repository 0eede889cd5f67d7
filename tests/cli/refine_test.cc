// sweep.refine on a Jeffcott rotor with a point-mass stator over 30-360 rpm,
// the first whirl band (75.8-249 rpm analytic) inside: both boundaries (no
// contact -> rolling whirl, whirl -> whip) to 0.5 % of the range (1.65 rpm).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

std::string Study(int max_runs) {
  return "study: refine\n" + testing::PaperJeffcottModelYaml() + fmt::format(R"(analyses:
  analytic: {{max_frequency_hz: 20}}
  transient:
    speeds_rpm: {{linspace: [30, 360, 5]}}
    duration_s: 10
    initial: {{from: analytic}}
sweep:
  refine:
    axis: analyses.transient.speeds_rpm
    tolerance: 1.65
    max_runs: {}
)",
                                                                                  max_runs);
}

struct Boundaries {
  std::string text;  // every boundary's bracket and regimes, exactly
  int64_t runs = 0, open = 0;
};

Boundaries Read(const std::string& db) {
  Boundaries b;
  const auto r = testing::RunStudyrun(
      "query '" + db + "' \"SELECT below_value, above_value, regime_below, regime_above FROM regime_boundaries\" --csv", ".");
  b.text = r.output;
  b.runs = testing::QueryCount(db, "SELECT count(*) FROM transient");
  b.open = testing::QueryCount(db, "SELECT count(*) FROM regime_boundaries WHERE within_tolerance = 0");
  return b;
}

TEST(Refine, FindsBothBoundariesToHalfAPercentInUnderThirtyRuns) {
  const std::string dir = testing::TempDir("refine");
  testing::WriteFile(dir + "/s.yaml", Study(40));
  const auto r = testing::RunStudyrun("run s.yaml --db s.db", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("each bracketed within 1.65"), std::string::npos) << r.output;
  const std::string db = dir + "/s.db";
  const Boundaries b = Read(db);
  EXPECT_LE(b.runs, 30);  // a uniform grid at 1.65 rpm over 330 rpm needs 201
  EXPECT_EQ(b.open, 0);
  EXPECT_EQ(testing::QueryCount(db, "SELECT count(*) FROM regime_boundaries"), 2) << b.text;
  // The first: where rolling whirl starts, at the analytic band's lower edge (tried first, inside the bracket).
  EXPECT_EQ(testing::QueryCount(db, "SELECT count(*) FROM regime_boundaries WHERE regime_below = 'no_contact' AND "
                                    "regime_above = 'backward_whirl' AND analytic_value BETWEEN below_value AND above_value"),
            1)
      << b.text;
  // The second: whirl -> whip, observed above the analytic onset (the transient keeps rolling past it).
  EXPECT_EQ(testing::QueryCount(db, "SELECT count(*) FROM regime_boundaries WHERE regime_below = 'backward_whirl' AND "
                                    "regime_above = 'backward_whip' AND above_value - below_value <= 1.65"),
            1)
      << b.text;
  const auto status = testing::RunStudyrun("status s.db", dir);
  EXPECT_NE(status.output.find("2 within tolerance, 0 wider"), std::string::npos) << status.output;
  std::filesystem::remove_all(dir);
}

TEST(Refine, AnExhaustedBudgetSaysSoAndARaisedOneResumesToTheSameBoundariesWhateverTheJobs) {
  const std::string dir = testing::TempDir("refine-budget");
  testing::WriteFile(dir + "/a.yaml", Study(40));
  ASSERT_EQ(testing::RunStudyrun("run a.yaml --db a.db --jobs 1 --quiet", dir).exit_code, 0);
  const Boundaries whole = Read(dir + "/a.db");
  // Stopped by the budget after 4 added runs (as a killed refinement stops after a round) ...
  testing::WriteFile(dir + "/b.yaml", Study(4));
  const auto r = testing::RunStudyrun("run b.yaml --db b.db --jobs 2", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("max_runs = 4 spent"), std::string::npos) << r.output;
  EXPECT_GT(testing::QueryCount(dir + "/b.db", "SELECT count(*) FROM regime_boundaries WHERE within_tolerance = 0"), 0);
  EXPECT_EQ(testing::QueryCount(dir + "/b.db", "SELECT max(budget_exhausted) FROM regime_boundaries"), 1);
  EXPECT_NE(testing::RunStudyrun("status b.db", dir).output.find("the budget max_runs ran out"), std::string::npos);
  // ... then resumed with the full budget on two threads: the same boundaries, bit for bit.
  testing::WriteFile(dir + "/b.yaml", Study(40));
  ASSERT_EQ(testing::RunStudyrun("run b.yaml --db b.db --jobs 2 --quiet", dir).exit_code, 0);
  const Boundaries resumed = Read(dir + "/b.db");
  EXPECT_EQ(resumed.text, whole.text);
  EXPECT_EQ(resumed.runs, whole.runs);
  std::filesystem::remove_all(dir);
}

TEST(Refine, KilledInTheMiddleAndRerunGivesTheSameBoundaries) {
  // Longer runs (200 s of simulated time, about 1 s each), so that a kill -9
  // lands inside the refinement's rounds.
  std::string text = Study(40);
  text.replace(text.find("duration_s: 10"), 14, "duration_s: 200");
  const std::string dir = testing::TempDir("refine-kill");
  testing::WriteFile(dir + "/s.yaml", text);
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db whole.db --quiet", dir).exit_code, 0);
  // Killed once the refinement has stored a round (more runs than the plan's 5), polled with
  // `studyrun query` beside the writer, so that the kill lands in the rounds however loaded the machine.
  const auto killed = testing::RunShell(
      "\"$STUDYRUN\" run s.yaml --db cut.db --quiet & pid=$!; "
      "for i in $(seq 600); do n=$(\"$STUDYRUN\" query cut.db 'SELECT count(*) FROM transient_runs' --csv 2>/dev/null | tail -1); "
      "[ \"${n:-0}\" -gt 6 ] 2>/dev/null && break; sleep 0.1; done; kill -9 $pid; wait $pid; echo killed",
      dir);
  const int64_t before = testing::QueryCount(dir + "/cut.db", "SELECT count(*) FROM transient");
  EXPECT_GT(before, 5) << "the kill came before the refinement began";
  EXPECT_LT(before, Read(dir + "/whole.db").runs) << "the kill came after the refinement ended: lengthen the runs";
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db cut.db --quiet", dir).exit_code, 0);
  EXPECT_EQ(Read(dir + "/cut.db").text, Read(dir + "/whole.db").text);
  EXPECT_EQ(Read(dir + "/cut.db").runs, Read(dir + "/whole.db").runs);
  std::filesystem::remove_all(dir);
}

TEST(Refine, AlongAModelAxisBracketsTheStiffnessWhereWhipGivesWayToWhirl) {
  // At 300 rpm a soft stator whips (its onset is lower), a stiff one rolls:
  // refine model.stator.stiffness between 1e6 and 2e7 N/m to 1e5 N/m.
  const std::string dir = testing::TempDir("refine-axis");
  std::string text = Study(40);
  auto replace = [&](const std::string& from, const std::string& to) { text.replace(text.find(from), from.size(), to); };
  replace("speeds_rpm: {linspace: [30, 360, 5]}", "speeds_rpm: [300]");
  replace("sweep:\n", "sweep:\n  grid:\n    model.stator.stiffness: [1.0e6, 2.0e7]\n");
  replace("axis: analyses.transient.speeds_rpm", "axis: model.stator.stiffness");
  replace("tolerance: 1.65", "tolerance: 1.0e5");
  testing::WriteFile(dir + "/s.yaml", text);
  const auto r = testing::RunStudyrun("run s.yaml --db s.db", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 boundary found, each bracketed within 100000"), std::string::npos) << r.output;
  const std::string db = dir + "/s.db";
  EXPECT_EQ(testing::QueryCount(db, "SELECT count(*) FROM regime_boundaries WHERE axis = 'model.stator.stiffness' AND "
                                    "regime_below = 'backward_whip' AND regime_above = 'backward_whirl' AND "
                                    "within_tolerance = 1 AND speed_rpm = 300"),
            1);
  const int64_t cases = testing::QueryCount(db, "SELECT count(*) FROM cases");
  EXPECT_LE(cases, 2 + 10);  // bisection: (2e7 - 1e6) / 1e5 = 190 values a uniform grid would need
  // A rerun resumes: the rounds are re-derived from the stored runs, nothing is computed again.
  const auto again = testing::RunStudyrun("run s.yaml --db s.db", dir);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(testing::QueryCount(db, "SELECT count(*) FROM cases"), cases);
  EXPECT_EQ(testing::QueryCount(db, "SELECT count(*) FROM regime_boundaries WHERE axis = 'model.stator.stiffness'"), 1);
  std::filesystem::remove_all(dir);
}

TEST(Refine, WithoutATransientTheAnalyticRegimeLocatesTheFrictionThreshold) {
  // Along the friction factor the analytic regime goes from none (no band)
  // to backward_whip at the friction threshold, min mu* over the first band.
  const std::string dir = testing::TempDir("refine-analytic");
  testing::WriteFile(dir + "/s.yaml", "study: s\n" + testing::PaperJeffcottModelYaml() + R"(analyses:
  analytic: {max_frequency_hz: 30}
sweep:
  grid:
    model.contact.friction: [0.001, 0.1]
  refine:
    axis: model.contact.friction
    tolerance: 1.0e-4
    max_runs: 40
)");
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --quiet", dir).exit_code, 0);
  const std::string db = dir + "/s.db";
  const double threshold = testing::QueryReal(db, "SELECT min(friction_threshold) FROM analytic");
  EXPECT_EQ(testing::QueryCount(db, "SELECT count(*) FROM regime_boundaries"), 1);
  EXPECT_LE(testing::QueryReal(db, "SELECT below_value FROM regime_boundaries WHERE regime_below = 'none'"), threshold);
  EXPECT_GE(testing::QueryReal(db, "SELECT above_value FROM regime_boundaries WHERE regime_above = 'backward_whip'"), threshold);
  EXPECT_LE(testing::QueryReal(db, "SELECT width FROM regime_boundaries"), 1e-4);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace studyrun
