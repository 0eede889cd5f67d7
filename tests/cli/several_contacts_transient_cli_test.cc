// The transient with several contacts through a study (issue 22): the
// transient_contacts view (every contact of every run, contact 1 =
// model.contacts[0]) beside the run's overall transient row, shards merging
// to the same rows, `contacts: [one]` storing the shorthand's numbers bit for
// bit, and what the transient refuses with several contacts.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

class SeveralContactsCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("contacts-cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  int64_t Count(const std::string& db, const std::string& sql) { return testing::QueryCount(dir_ + "/" + db, sql); }
  // Every row of a query as text (numbers as their exact quote()).
  std::string Rows(const std::string& db, const std::string& sql) {
    const auto r = testing::RunShell("sqlite3 " + db + " \"" + sql + "\"", dir_);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  }
  std::string dir_;
};

const char* kRotor = R"(model:
  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, youngs_modulus: 2.068e11, modes: 5,
          damping_ratio: 0.005%s}
)";
const char* kContact1 = "{location: 3.01, radius: 0.0889, clearance: 0.04445, friction: 0.25, stiffness: 1.0e9, "
                        "stator: {mass: 139, stiffness: 3.361e6, damping: 216}}";
const char* kTransient = R"(analyses:
  transient:
    speeds_rpm: [180, 360]
    duration_s: 4
    settle_fraction: 0.5
    initial: {eccentricity: 1.0005, precession_hz: -5, impact_velocity: 0.3}
)";

std::string Study(const std::string& name, const std::string& rotor_extra, const std::string& rest,
                  const std::string& sweep = "") {
  std::string rotor = kRotor;
  rotor.replace(rotor.find("%s"), 2, rotor_extra);
  return "study: " + name + "\n" + rotor + rest + kTransient + sweep;
}

std::string TwoContacts(const std::string& second) {
  return Study("two", "", std::string("  contacts:\n    - ") + kContact1 + "\n    - " + second + "\n");
}

// Everything a transient row stores but its wall time.
const char* kTransientRows =
    "SELECT speed_rpm, status, quote(precession_hz), regime, quote(slip_ratio), quote(contact_fraction),"
    " quote(mean_eccentricity), quote(peak_normal_force_n), quote(mean_normal_force_n), quote(spectrum_backward_hz),"
    " steps, rejected_steps, observed_regime FROM transient ORDER BY speed_rpm";
const char* kContactRows =
    "SELECT speed_rpm, contact, quote(precession_hz), regime, quote(contact_fraction), quote(mean_normal_force_n),"
    " quote(peak_normal_force_n), quote(slip_ratio), quote(mean_eccentricity) FROM transient_contacts"
    " ORDER BY speed_rpm, contact";

TEST_F(SeveralContactsCli, OneContactAsAListStoresTheShorthandsNumbersBitForBit) {
  WriteFile(dir_ + "/short.yaml",
            Study("one", ", contact_location: 3.01, radius: 0.0889",
                  "  stator: {mass: 139, stiffness: 3.361e6, damping: 216}\n"
                  "  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e9}\n"));
  WriteFile(dir_ + "/list.yaml", Study("one", "", std::string("  contacts:\n    - ") + kContact1 + "\n"));
  ASSERT_EQ(RunStudyrun("run short.yaml --db short.db --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("run list.yaml --db list.db --quiet", dir_).exit_code, 0);
  EXPECT_EQ(Rows("short.db", "SELECT hash FROM cases"), Rows("list.db", "SELECT hash FROM cases"));
  const std::string rows = Rows("short.db", kTransientRows);
  EXPECT_EQ(rows, Rows("list.db", kTransientRows));
  EXPECT_EQ(Rows("short.db", kContactRows), Rows("list.db", kContactRows));
  // A one-contact run has its one transient_contacts row: the run's own numbers.
  EXPECT_EQ(Count("short.db", "SELECT count(*) FROM transient_contacts"), 2);
  EXPECT_EQ(Count("short.db",
                  "SELECT count(*) FROM transient t JOIN transient_contacts c USING (case_id, speed_rpm) WHERE c.contact = 1"
                  " AND c.regime = t.regime AND c.precession_hz IS t.precession_hz AND c.contact_fraction = t.contact_fraction"
                  " AND c.peak_normal_force_n = t.peak_normal_force_n AND c.mean_normal_force_n = t.mean_normal_force_n"),
            2);
  EXPECT_NE(rows.find("done"), std::string::npos) << rows;
}

TEST_F(SeveralContactsCli, TwoContactsStoreEveryContactAndTheRunsMostSevereRegime) {
  // Contact 2 at 3L/4 with another radius and clearance (r / C_r 1.5 against 2)
  // and a seal stator; its clearance swept. Shards merge to the same rows.
  WriteFile(dir_ + "/two.yaml",
            TwoContacts("{location: 9.03, radius: 0.08, clearance: 0.0533, friction: 0.2, stiffness: 1.0e9, "
                        "stator: {type: seal, mass: 100, stiffness: 4.0e6, damping: 300}}") +
                "sweep:\n  grid:\n    model.contacts[1].clearance: [0.0533, 0.0711]\n");
  const auto r = RunStudyrun("run two.yaml --db whole.db", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Count("whole.db", "SELECT count(*) FROM transient WHERE status = 'done'"), 4);
  EXPECT_EQ(Count("whole.db", "SELECT count(*) FROM transient_contacts"), 8);
  EXPECT_EQ(Count("whole.db", "SELECT count(DISTINCT contact) FROM transient_contacts WHERE contact IN (1, 2)"), 2);
  // Every contact classified in the run's words, its NULLs where it never touched.
  EXPECT_EQ(Count("whole.db", "SELECT count(*) FROM transient_contacts WHERE regime IN (SELECT name FROM regimes)"
                              " AND regime <> 'failed' AND contact_fraction BETWEEN 0 AND 1"
                              " AND (precession_hz IS NULL) = (regime = 'no_contact')"),
            8);
  // The run's regime is the most severe contact's, its numbers that contact's.
  const std::string deciding =
      "(SELECT c.%s FROM transient_contacts c WHERE c.case_id = t.case_id AND c.speed_rpm = t.speed_rpm ORDER BY"
      " CASE c.regime WHEN 'backward_whip' THEN 4 WHEN 'backward_whirl' THEN 3 WHEN 'forward_rub' THEN 2"
      " WHEN 'partial_rub' THEN 1 ELSE 0 END DESC, c.contact LIMIT 1)";
  auto of = [&](const std::string& column) {
    std::string s = deciding;
    return s.replace(s.find("%s"), 2, column);
  };
  EXPECT_EQ(Count("whole.db", "SELECT count(*) FROM transient t WHERE t.regime = " + of("regime") +
                                  " AND t.peak_normal_force_n = " + of("peak_normal_force_n") +
                                  " AND t.contact_fraction = " + of("contact_fraction")),
            4);
  // The swept clearance reaches the case's second contact.
  EXPECT_EQ(Count("whole.db", "SELECT count(DISTINCT contacts_1_clearance) FROM cases"), 2);
  ASSERT_EQ(RunStudyrun("run two.yaml --shard 1/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("run two.yaml --shard 2/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge m.db two-shard-2-of-2.db two-shard-1-of-2.db", dir_).exit_code, 0);
  const std::string by_case =
      "SELECT c.contacts_1_clearance, t.speed_rpm, t.contact, quote(t.precession_hz), t.regime, quote(t.contact_fraction),"
      " quote(t.mean_normal_force_n), quote(t.peak_normal_force_n) FROM transient_contacts t JOIN cases c USING (case_id)"
      " ORDER BY 1, 2, 3";
  EXPECT_EQ(Rows("m.db", by_case), Rows("whole.db", by_case));
}

TEST_F(SeveralContactsCli, AStartOnOneContactsOrbitAndAnUnrunnableLaterContactAreRefused) {
  std::string study = TwoContacts("{location: 9.03, radius: 0.0889, clearance: 0.04445, friction: 0.25, "
                                  "stator: {stiffness: 3.361e6}}");  // massless, undamped, slip friction
  study.replace(study.find("precession_hz: -5,"), 18, "precession_hz: -5, from: analytic,");
  WriteFile(dir_ + "/bad.yaml", study);
  const auto r = RunStudyrun("plan bad.yaml", dir_);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("model.contacts[1].stator"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stator.damping > 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("analyses.transient.initial.from"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ + "/two.db"));
}

}  // namespace
}  // namespace studyrun
