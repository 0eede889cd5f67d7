// What a new user trips over (issue 12): each place where the answer was
// there but hard to trust, or where a default silently missed the physics.
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "engine/store/sqlite.h"
#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

class NewUser : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("new-user"); }
  void TearDown() override { fs::remove_all(dir_); }
  int64_t Count(const std::string& db, const std::string& sql) { return testing::QueryCount(dir_ + "/" + db, sql); }
  std::set<std::string> Columns(const std::string& db, const std::string& view) {
    store::Database d(dir_ + "/" + db, store::Database::Mode::kReadOnly);
    store::Statement s(d, "SELECT name FROM pragma_table_info('" + view + "')");
    std::set<std::string> out;
    while (s.Step()) out.insert(s.Text(0));
    return out;
  }
  std::string dir_;
};

const std::string kTransientOnly =
    "analyses:\n  transient:\n    speeds_rpm: [50, 180]\n    duration_s: 3\n"
    "    initial: {eccentricity: 0.5, precession_hz: 0}\n";

TEST_F(NewUser, ARunWithoutContactHasNoPrecessionOrSlipAndNoAnalyticPredictionIsNull) {
  WriteFile(dir_ + "/t.yaml", "study: t\n" + testing::SimpleShaftModelYaml() + kTransientOnly);
  const auto r = RunStudyrun("run t.yaml --db t.db", dir_);
  ASSERT_LE(r.exit_code, 1) << r.output;
  ASSERT_GE(Count("t.db", "SELECT count(*) FROM transient WHERE regime = 'no_contact'"), 1);
  // The decaying free vibration of a no-contact run is not a precession.
  EXPECT_EQ(Count("t.db", "SELECT count(*) FROM transient WHERE regime = 'no_contact' AND"
                          " (precession_hz IS NOT NULL OR slip_ratio IS NOT NULL)"),
            0);

  // A transient-only study has no analytic prediction: NULL, not 'none'.
  EXPECT_EQ(Count("t.db", "SELECT count(*) FROM whirl_whip_map WHERE predicted_regime IS NOT NULL"), 0);
}

TEST_F(NewUser, WhirlWhipMapHasEveryColumnOfTransient) {
  WriteFile(dir_ + "/t.yaml", "study: t\n" + testing::SimpleShaftModelYaml() + kTransientOnly);
  ASSERT_LE(RunStudyrun("run t.yaml --db t.db --quiet", dir_).exit_code, 1);
  const auto map = Columns("t.db", "whirl_whip_map");
  for (const auto& column : Columns("t.db", "transient")) {
    const std::string named = column == "status" ? "run_status" : column == "error" ? "run_error" : column;
    EXPECT_TRUE(map.count(named)) << "whirl_whip_map lacks " << named;
  }
}

TEST_F(NewUser, ImplausibleValuesAreWarnedNeverRefused) {
  std::string model = testing::SimpleShaftModelYaml();
  auto set = [&](const std::string& key, const std::string& value) {
    const size_t at = model.find("    " + key + ":");
    ASSERT_NE(at, std::string::npos) << key;
    model.replace(at, model.find('\n', at) - at, "    " + key + ": " + value);
  };
  set("clearance", "0.2");       // 0.2 mm typed as metres
  set("damping_ratio", "0.5");   // valid (< 1), but rotor modes are rarely damped that much
  model += "    stiffness: 1.0e5\n";  // contact softer than the 3.361e6 N/m stator
  WriteFile(dir_ + "/w.yaml", "study: w\n" + model +
                                  "analyses:\n  analytic: {max_frequency_hz: 1}\n  transient:\n    speeds_rpm: [360]\n");
  const auto r = RunStudyrun("plan w.yaml", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* words : {"model.contact.clearance = 0.2 m is 225 % of model.rotor.radius",
                            "model.contact.stiffness = 100000 N/m is below model.stator.stiffness",
                            "model.rotor.damping_ratio 0.5 is above 0.3", "beyond analyses.analytic.max_frequency_hz = 1 Hz"})
    EXPECT_NE(r.output.find(words), std::string::npos) << words << "\n" << r.output;
}

TEST_F(NewUser, ProgressCountsTransientRunsAndPlanCountsThem) {
  // On a terminal (script(1) gives one), the progress line of a transient
  // study counts its runs with a rate that has decimals.
  WriteFile(dir_ + "/p.yaml", "study: p\n" + testing::SimpleShaftModelYaml() +
                                  "analyses:\n  transient:\n    speeds_rpm: [100, 150, 200]\n    duration_s: 3\n"
                                  "sweep:\n  grid:\n    model.contact.friction: [0.2, 0.25]\n");
  const auto r = testing::RunShell("script -qec \"'$STUDYRUN' run p.yaml --db p.db\" /dev/null", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2/2 cases (6/6 runs)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" runs/s"), std::string::npos) << r.output;
  const auto plan = RunStudyrun("plan p.yaml", dir_);
  EXPECT_NE(plan.output.find("transient at 3 speeds x 3 s (6 runs)"), std::string::npos) << plan.output;
  // A speed profile is one run per case.
  WriteFile(dir_ + "/d.yaml", "study: d\n" + testing::SimpleShaftModelYaml() +
                                  "analyses:\n  transient:\n    speed_profile: {from_rpm: 300, to_rpm: 100}\n    duration_s: 20\n");
  EXPECT_NE(RunStudyrun("plan d.yaml", dir_).output.find("1 run per case from 300 to 100 rpm over 20 s (1 run)"),
            std::string::npos);
}

TEST_F(NewUser, MoreJobsThanCoresIsAllowedAndSaid) {
  WriteFile(dir_ + "/j.yaml", "study: j\n" + testing::SimpleShaftModelYaml() + "analyses:\n  analytic: {}\n");
  const auto r = RunStudyrun("run j.yaml --db j.db --jobs 8", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("on 8 jobs (more than the"), std::string::npos) << r.output;
}

TEST_F(NewUser, AnotherStudyIntoADatabaseIsRefusedUnlessAsked) {
  WriteFile(dir_ + "/a.yaml", "study: a\n" + testing::SimpleShaftModelYaml() + "analyses:\n  analytic: {}\n");
  WriteFile(dir_ + "/b.yaml", "study: b\n" + testing::SimpleShaftModelYaml() + "analyses:\n  analytic: {}\n");
  ASSERT_EQ(RunStudyrun("run a.yaml --db x.db --quiet", dir_).exit_code, 0);
  const auto r = RunStudyrun("run b.yaml --db x.db", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("x.db holds the study a and this file is study b"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--add-study"), std::string::npos) << r.output;
  EXPECT_EQ(Count("x.db", "SELECT count(*) FROM runs"), 1);  // nothing written
  EXPECT_EQ(RunStudyrun("run b.yaml --db x.db --add-study --quiet", dir_).exit_code, 0);
  EXPECT_EQ(Count("x.db", "SELECT count(DISTINCT study) FROM study_cases"), 2);
  EXPECT_EQ(RunStudyrun("run a.yaml --db x.db --quiet", dir_).exit_code, 0);  // a study it holds: resumes
}

TEST_F(NewUser, ColumnsSayTheirUnitUnderAnAliasAndPlanNamesTheDatabase) {
  WriteFile(dir_ + "/u.yaml", "study: units\n" + testing::SimpleShaftModelYaml() + "analyses:\n  analytic: {}\n");
  ASSERT_EQ(RunStudyrun("run u.yaml --quiet", dir_).exit_code, 0);
  EXPECT_EQ(Count("units.db", "SELECT count(*) FROM cases WHERE contact_clearance_m = contact_clearance AND"
                              " stator_stiffness_n_per_m = stator_stiffness AND rotor_density_kg_per_m3 = rotor_density AND"
                              " rotor_youngs_modulus_pa = rotor_youngs_modulus"),
            1);
  EXPECT_EQ(Count("units.db", "SELECT count(*) FROM whirl_whip_map WHERE contact_clearance_m IS NULL"), 0);
  const auto plan = RunStudyrun("plan u.yaml", dir_);
  EXPECT_NE(plan.output.find("-> units.db"), std::string::npos) << plan.output;
}

// A Jeffcott rotor whose first natural frequency is 50 Hz: the old default
// sweep (to 50 Hz) found nothing and said nothing.
const std::string kFiftyHertzJeffcott = R"(model:
  rotor: {type: jeffcott, mass: 10, stiffness: 986960, damping: 20, radius: 0.05}
  stator: {mass: 5, stiffness: 2.0e6, damping: 50}
  contact: {clearance: 0.0005, friction: 0.3}
)";

TEST_F(NewUser, TheDefaultSweepCoversTheSystemAndAMissedWhipIsSaid) {
  WriteFile(dir_ + "/d.yaml", "study: d\n" + kFiftyHertzJeffcott + "analyses:\n  analytic: {}\n");
  const auto r = RunStudyrun("run d.yaml", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Derived: 1.25 x the highest of rotor (50 Hz), stator (100.7 Hz) and
  // pinned rotor-stator (70.9 Hz) frequencies. The whip lies above 50 Hz.
  EXPECT_EQ(Count("d.db", "SELECT count(*) FROM analytic WHERE abs(max_frequency_hz - 1.25 * sqrt(2.0e6 / 5) / (2 * pi()))"
                          " < 1e-9 AND whip_search = 'found' AND whip_hz > 50"),
            1);
  EXPECT_EQ(r.output.find("beyond_sweep"), std::string::npos) << r.output;
  // The old default, given explicitly: no whip inside, and the run says so.
  WriteFile(dir_ + "/e.yaml", "study: e\n" + kFiftyHertzJeffcott + "analyses:\n  analytic: {max_frequency_hz: 50}\n");
  const auto e = RunStudyrun("run e.yaml", dir_);
  EXPECT_EQ(Count("e.db", "SELECT count(*) FROM analytic WHERE whip_hz IS NULL AND whip_search = 'beyond_sweep'"), 1);
  EXPECT_NE(e.output.find("1 case has a whip above the analytic sweep"), std::string::npos) << e.output;
  EXPECT_NE(RunStudyrun("plan d.yaml", dir_).output.find("analytic sweep of case 1 to 125.8 Hz (derived"), std::string::npos);
}

TEST_F(NewUser, ViewsShowTheCurrentPlanAndKeepTheHistory) {
  const std::string model = testing::SimpleShaftModelYaml();
  const std::string grid = "sweep:\n  grid:\n    model.rotor.modes: [1, 3, 7]\n";
  WriteFile(dir_ + "/s.yaml", "study: s\n" + model + "analyses:\n  analytic: {max_frequency_hz: 50}\n" + grid);
  ASSERT_EQ(RunStudyrun("run s.yaml --quiet", dir_).exit_code, 0);
  // One analysis setting changed: three new cases with the same model parameters.
  WriteFile(dir_ + "/s.yaml", "study: s\n" + model + "analyses:\n  analytic: {max_frequency_hz: 40}\n" + grid);
  ASSERT_EQ(RunStudyrun("run s.yaml --quiet", dir_).exit_code, 0);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM all_cases"), 6);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM cases"), 3);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM analytic WHERE max_frequency_hz = 40"), 3);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM analytic"), 3);  // no duplicate per model point
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM all_analytic"), 6);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whip w JOIN cases c USING (case_id)"), 3);
  const auto status = RunStudyrun("status s.db", dir_);
  EXPECT_NE(status.output.find("done 3\nfailed 0\npending 0\ndatabase s.db\nsuperseded 3"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("superseded"), std::string::npos);
  EXPECT_NE(status.output.find("current"), std::string::npos) << status.output;
  // Back to the first file: its cases are current again, nothing is rerun.
  WriteFile(dir_ + "/s.yaml", "study: s\n" + model + "analyses:\n  analytic: {max_frequency_hz: 50}\n" + grid);
  const auto back = RunStudyrun("run s.yaml", dir_);
  EXPECT_NE(back.output.find("3 already done, 0 run"), std::string::npos) << back.output;
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM analytic WHERE max_frequency_hz = 50"), 3);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM cases"), 3);
}

// Black's Jeffcott rotor of the paper with a stiff contact (tests/test_support.h's values).
const std::string kPaperJeffcott = R"(model:
  rotor: {type: jeffcott, mass: 1171, stiffness: 2.832e5, damping: 182, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e9}
analyses:
  analytic: {max_frequency_hz: 50}
)";

TEST_F(NewUser, AnAnalyticStartFindsWhirlAndWhipWhereTheDefaultStartFindsNothing) {
  // The default start (|Z_r| = 1.0005 C_r, no precession) stays out of
  // contact at every speed; the analytic start rolls inside the band (76-249
  // rpm) at Omega = omega r / (C_r + delta) and whips above it at 8.298 Hz.
  const std::string speeds = "  transient:\n    speeds_rpm: [100, 200, 300, 400]\n    duration_s: 10\n";
  WriteFile(dir_ + "/d.yaml", "study: d\n" + kPaperJeffcott + speeds);
  const auto d = RunStudyrun("run d.yaml", dir_);
  EXPECT_EQ(Count("d.db", "SELECT count(*) FROM transient WHERE regime = 'no_contact'"), 4);
  EXPECT_NE(d.output.find("none of the 4 transient runs reached contact"), std::string::npos) << d.output;
  EXPECT_NE(d.output.find("initial: {from: analytic}"), std::string::npos) << d.output;
  WriteFile(dir_ + "/a.yaml", "study: a\n" + kPaperJeffcott + speeds + "    initial: {from: analytic}\n");
  const auto a = RunStudyrun("run a.yaml", dir_);
  EXPECT_EQ(a.output.find("reached contact"), std::string::npos) << a.output;
  EXPECT_EQ(Count("a.db", "SELECT count(*) FROM whirl_whip_map WHERE regime = predicted_regime"), 4);
  EXPECT_EQ(Count("a.db", "SELECT count(*) FROM whirl_whip_map WHERE regime = 'backward_whirl' AND"
                          " abs(-precession_hz - speed_rpm / 60.0 * rotor_radius / (contact_clearance * mean_eccentricity))"
                          " < 0.003 * abs(precession_hz)"),
            2);
  EXPECT_EQ(Count("a.db", "SELECT count(*) FROM whirl_whip_map WHERE regime = 'backward_whip' AND"
                          " abs(-precession_hz - whip_hz) < 0.01 * whip_hz"),
            2);
}

TEST_F(NewUser, PlanSpeaksJsonForScripts) {
  WriteFile(dir_ + "/p.yaml", "study: p\n" + testing::SimpleShaftModelYaml() +
                                  "analyses:\n  analytic: {}\n  transient:\n    speeds_rpm: [100, 200]\n    duration_s: 3\n"
                                  "sweep:\n  grid:\n    model.rotor.modes: [1, 3]\n");
  const auto r = testing::RunShell("\"$STUDYRUN\" plan p.yaml --format json | python3 -c 'import json, sys; d = json.load(sys.stdin);"
                                   " print(d[\"cases\"], d[\"transient_runs\"], d[\"database\"], d[\"swept_columns\"],"
                                   " len(d[\"first_cases\"]), d[\"analyses\"])'",
                                   dir_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 4 p.db ['rotor_modes'] 2 ['analytic', 'transient']"), std::string::npos) << r.output;
}

TEST_F(NewUser, TheSeriesCanBeASampleRate) {
  // 1500 Hz keeps 20 points per period of a 75 Hz whip orbit, whatever the duration.
  const std::string transient = "analyses:\n  transient:\n    speeds_rpm: [360]\n    duration_s: 2\n";
  WriteFile(dir_ + "/r.yaml", "study: r\n" + testing::SimpleShaftModelYaml() + transient + "    series_rate_hz: 1500\n");
  ASSERT_LE(RunStudyrun("run r.yaml --quiet", dir_).exit_code, 1);
  EXPECT_EQ(Count("r.db", "SELECT count(*) FROM series"), 3000);
  EXPECT_NEAR(static_cast<double>(Count("r.db", "SELECT round(1e6 * (max(t_s) - min(t_s)) / (count(*) - 1)) FROM series")),
              1e6 / 1500, 1);
  WriteFile(dir_ + "/b.yaml", "study: b\n" + testing::SimpleShaftModelYaml() + transient +
                                  "    series_rate_hz: 1500\n    store_series: 100\n");
  const auto both = RunStudyrun("plan b.yaml", dir_);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.output.find("either store_series (points) or series_rate_hz"), std::string::npos) << both.output;
}

TEST_F(NewUser, TheTransientStartCanBeASweepAxis) {
  // The start decides what a run finds: sweep it like a model parameter.
  WriteFile(dir_ + "/s.yaml", "study: s\n" + kPaperJeffcott +
                                  "  transient:\n    speeds_rpm: [150]\n    duration_s: 10\n"
                                  "sweep:\n  grid:\n    analyses.transient.initial.eccentricity: [1.0005, 1.05]\n"
                                  "    analyses.transient.initial.precession_hz: [0, -5]\n");
  const auto r = RunStudyrun("run s.yaml", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Count("s.db", "SELECT count(DISTINCT hash) FROM cases"), 4);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM cases WHERE transient_initial_eccentricity IN (1.0005, 1.05) AND"
                          " transient_initial_precession_hz IN (0, -5)"),
            4);
  // Just touching without a kick stays out of contact; every other start whirls.
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE regime = 'no_contact' AND"
                          " transient_initial_eccentricity = 1.0005 AND transient_initial_precession_hz = 0"),
            1);
  EXPECT_EQ(Count("s.db", "SELECT count(*) FROM whirl_whip_map WHERE regime = 'backward_whirl'"), 3);
  // Shards and merge keep the columns.
  ASSERT_EQ(RunStudyrun("run s.yaml --shard 1/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("run s.yaml --shard 2/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge m.db s-shard-1-of-2.db s-shard-2-of-2.db", dir_).exit_code, 0);
  EXPECT_EQ(Count("m.db", "SELECT count(*) FROM cases WHERE transient_initial_eccentricity = 1.05"), 2);
  // Only the start settings sweep, and only with a transient analysis.
  WriteFile(dir_ + "/bad.yaml", "study: bad\n" + kPaperJeffcott +
                                    "  transient:\n    speeds_rpm: [150]\n"
                                    "sweep:\n  grid:\n    analyses.transient.duration_s: [1, 2]\n");
  const auto bad = RunStudyrun("plan bad.yaml", dir_);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("bad.yaml:12:5: analyses.transient.duration_s: not a setting that can be swept"),
            std::string::npos)
      << bad.output;
}

}  // namespace
}  // namespace studyrun
