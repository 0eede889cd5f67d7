// The analytic analysis of several contacts through the command line and
// the database: the views contact_families, contact_bands, contact_whip and
// contact_rolling hold what the engine computed; unequal r/C_r says so and
// keeps each contact's single analysis; `contacts: [one]` is the shorthand's
// case with its single_1 rows; shards merge to the single run's rows.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "engine/analytic/contact_families.h"
#include "engine/model/modal_rotor.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"
#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::QueryCount;
using testing::QueryReal;
using testing::RunShell;
using testing::RunStudyrun;
using testing::WriteFile;
namespace fs = std::filesystem;

const std::string kRotor =
    "  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, youngs_modulus: 2.068e11, modes: 7, "
    "damping_ratio: 0.005}\n";
const std::string kContact = "radius: 0.0889, clearance: 0.04445, friction: 0.25, stator: {mass: 139, stiffness: 3.361e6, damping: 216}";

// Two contacts on the simple shaft, the second's clearance swept: equal
// r/C_r (case 1), then unequal (case 2).
std::string TwoContactStudy() {
  return "study: seals\nmodel:\n" + kRotor + "  contacts:\n    - {location: 3.01, " + kContact +
         "}\n    - {location: 7.6, " + kContact +
         "}\nanalyses:\n  analytic: {max_frequency_hz: 50, curve_points: 4}\nsweep:\n  grid:\n    model.contacts[1].clearance: [0.04445, 0.03]\n";
}

class ContactFamiliesCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TempDir("contact-families"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Views(const std::string& db) {
    const auto r = RunShell("'" STUDYRUN_SOURCE_DIR "/scripts/dump-views' " + db, dir_);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  }
  std::string dir_;
};

TEST_F(ContactFamiliesCli, TheViewsHoldTheFamiliesTheEngineComputes) {
  WriteFile(dir_ + "/s.yaml", TwoContactStudy());
  const auto run = RunStudyrun("run s.yaml --db s.db --quiet", dir_);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string db = dir_ + "/s.db";
  // Case 1, equal r/C_r: both simultaneous families and both singles.
  EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_families WHERE case_id = 1"), 4);
  EXPECT_EQ(QueryCount(db, "SELECT simultaneous FROM contact_rolling WHERE case_id = 1"), 1);
  EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_rolling WHERE case_id = 1 AND reason IS NULL"), 1);
  // The stored rows are the engine's, to the bit.
  const study::Study s = study::ParseStudy(TwoContactStudy(), "s.yaml");
  const study::Plan plan(s);
  const model::Model m = model::BuildModel(plan.Case(0).model);
  const analytic::ContactFamilies f = analytic::EvaluateContactFamilies(*s.analytic, m, model::MakeModalRotor(m.rotor));
  ASSERT_EQ(f.families.size(), 3u);
  for (const auto& family : f.families) {
    const std::string where = "WHERE case_id = 1 AND family = '" + family.name + "'";
    EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_bands " + where), static_cast<int64_t>(family.bands.size()))
        << family.name;
    for (size_t k = 0; k < family.bands.size(); ++k) {
      const std::string band = where + " AND k = " + std::to_string(k + 1);
      EXPECT_EQ(QueryReal(db, "SELECT low_hz FROM contact_bands " + band), family.bands[k].low_hz) << family.name;
      EXPECT_EQ(QueryReal(db, "SELECT high_hz FROM contact_bands " + band), family.bands[k].high_hz) << family.name;
    }
    if (family.whip_hz) {
      EXPECT_EQ(QueryReal(db, "SELECT whip_hz FROM contact_whip " + where), *family.whip_hz) << family.name;
      EXPECT_EQ(QueryReal(db, "SELECT onset_rpm FROM contact_whip " + where), *family.onset_rpm) << family.name;
    } else {
      EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_whip " + where), 0) << family.name;
    }
  }
  // single_1 is the case's analytic row, band for band.
  EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_bands b JOIN whirl_ranges w ON w.case_id = b.case_id AND w.k = b.k"
                           " AND w.low_hz = b.low_hz AND w.high_hz = b.high_hz WHERE b.family = 'single_1'"),
            QueryCount(db, "SELECT count(*) FROM whirl_ranges"));
  EXPECT_EQ(QueryReal(db, "SELECT whip_hz FROM contact_whip WHERE case_id = 1 AND family = 'single_1'"),
            QueryReal(db, "SELECT whip_hz FROM whip WHERE case_id = 1"));
  // The curves: the matrix (3 entries per frequency), each contact's mu* per
  // family, single_1's the case's friction_curve.
  EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_receptance WHERE case_id = 1"), 12);
  EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_friction_curve WHERE case_id = 1 AND family = 'in_phase'"), 8);
  EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_friction_curve c JOIN friction_curve f ON f.case_id = c.case_id"
                           " AND f.i = c.i AND f.re_s_m_per_n = c.re_s_m_per_n WHERE c.family = 'single_1' AND c.contact = 1"),
            QueryCount(db, "SELECT count(*) FROM friction_curve"));
  EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_friction_curve WHERE family = 'single_2' AND contact = 2"), 8);
  // Which seal whips first: one query over every family.
  EXPECT_GT(QueryCount(db, "SELECT count(DISTINCT family) FROM contact_whip WHERE case_id = 1"), 2);
}

TEST_F(ContactFamiliesCli, UnequalRadiusToClearanceSaysSoAndKeepsEachContactsAnalysis) {
  WriteFile(dir_ + "/s.yaml", TwoContactStudy());
  ASSERT_EQ(RunStudyrun("run s.yaml --db s.db --quiet", dir_).exit_code, 0);
  const std::string db = dir_ + "/s.db";
  EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_rolling WHERE case_id = 2 AND simultaneous = 0"
                           " AND reason = 'unequal_radius_to_clearance'"),
            1);
  EXPECT_NEAR(QueryReal(db, "SELECT ratio_spread FROM contact_rolling WHERE case_id = 2"), 0.04445 / 0.03 - 1, 1e-12);
  for (const char* view : {"contact_families", "contact_bands", "contact_whip"})
    EXPECT_EQ(QueryCount(db, std::string("SELECT count(*) FROM ") + view +
                                 " WHERE case_id = 2 AND family IN ('in_phase', 'anti_phase')"),
              0)
        << view;
  EXPECT_EQ(QueryCount(db, "SELECT count(*) FROM contact_families WHERE case_id = 2 AND family IN ('single_1', 'single_2')"), 2);
  // The clearance changes the second contact's rolling speeds only.
  EXPECT_EQ(QueryReal(db, "SELECT whip_hz FROM contact_whip WHERE case_id = 2 AND family = 'single_2'"),
            QueryReal(db, "SELECT whip_hz FROM contact_whip WHERE case_id = 1 AND family = 'single_2'"));
  EXPECT_NEAR(QueryReal(db, "SELECT onset_rpm FROM contact_whip WHERE case_id = 2 AND family = 'single_2'"),
              QueryReal(db, "SELECT whip_hz FROM contact_whip WHERE case_id = 2 AND family = 'single_2'") * 60 * 0.03 / 0.0889,
              1e-9);
}

TEST_F(ContactFamiliesCli, OneContactListedIsTheShorthandWithItsSingleOneRows) {
  WriteFile(dir_ + "/a.yaml", "study: one\n" + testing::SimpleShaftModelYaml() + "analyses:\n  analytic: {max_frequency_hz: 50}\n");
  WriteFile(dir_ + "/b.yaml", "study: one\nmodel:\n" +
                                  kRotor + "  contacts:\n    - {location: 6.02, " + kContact + "}\n" +
                                  "analyses:\n  analytic: {max_frequency_hz: 50}\n");
  ASSERT_EQ(RunStudyrun("run a.yaml --db a.db --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("run b.yaml --db b.db --quiet", dir_).exit_code, 0);
  const std::string a = dir_ + "/a.db", b = dir_ + "/b.db";
  // The same case, the same rows: single_1 is its analytic result, no family of several.
  EXPECT_EQ(QueryCount(a, "SELECT count(*) FROM contact_rolling"), 0);
  EXPECT_EQ(QueryCount(a, "SELECT count(*) FROM contact_families WHERE family <> 'single_1'"), 0);
  EXPECT_GT(QueryCount(a, "SELECT count(*) FROM contact_bands WHERE family = 'single_1'"), 0);
  EXPECT_EQ(QueryReal(a, "SELECT whip_hz FROM contact_whip WHERE family = 'single_1'"), QueryReal(a, "SELECT whip_hz FROM whip"));
  const std::string va = Views("a.db"), vb = Views("b.db");
  for (const std::string view : {"contact_bands", "contact_whip", "contact_families"}) {
    auto section = [&](const std::string& dump) {
      const size_t at = dump.find("== " + view + "\n");
      return at == std::string::npos ? std::string() : dump.substr(at, dump.find("== ", at + 3) - at);
    };
    EXPECT_EQ(section(va), section(vb)) << view;
    EXPECT_NE(section(va).find("single_1"), std::string::npos) << view;
  }
}

TEST_F(ContactFamiliesCli, ShardsOnOneThreadMergeToTheTwoThreadRunsRows) {
  std::string text = TwoContactStudy();
  text.replace(text.find("[0.04445, 0.03]"), 15, "[0.04445, 0.03, 0.02, 0.01]");
  text += "    model.contacts[1].location: [5.0, 7.6, 9.03]\n";
  WriteFile(dir_ + "/s.yaml", text);
  // Two threads for the whole run, one for each shard: the rows depend on neither.
  ASSERT_EQ(RunStudyrun("run s.yaml --db whole.db --jobs 2 --quiet", dir_).exit_code, 0);
  for (const char* k : {"2", "1", "3"})
    ASSERT_EQ(RunStudyrun(std::string("run s.yaml --shard ") + k + "/3 --jobs 1 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge m.db seals-shard-3-of-3.db seals-shard-1-of-3.db seals-shard-2-of-3.db", dir_).exit_code, 0);
  const std::string whole = Views("whole.db");
  EXPECT_NE(whole.find("in_phase"), std::string::npos);
  EXPECT_NE(whole.find("unequal_radius_to_clearance"), std::string::npos);
  EXPECT_EQ(Views("m.db"), whole);
}

}  // namespace
}  // namespace studyrun
