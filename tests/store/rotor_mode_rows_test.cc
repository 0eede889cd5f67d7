// The modes a case used (rotor_modes), stored as three references into
// rotor_mode_lists (schema step 8): a list is written once however many
// cases share it, every number reads back exactly, a rolled-back list is
// written again, two texts under one content address are refused, and a
// study that sweeps the stator and the friction stores one rotor, in one run
// and across merged shards, with the modes of the closed form.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "engine/store/rotor_mode_rows.h"
#include "engine/store/schema.h"
#include "engine/store/sqlite.h"
#include "tests/test_support.h"

namespace studyrun::store {
namespace {

using results::RotorModeRow;

class RotorModeLists : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = studyrun::testing::TempDir("rotor-mode-lists");
    db_ = std::make_unique<Database>(dir_ + "/t.db", Database::Mode::kReadWriteCreate);
    EnsureSchema(*db_);
  }
  void TearDown() override {
    db_.reset();
    std::filesystem::remove_all(dir_);
  }
  int64_t Count(const std::string& sql) { return db_->QueryInt(sql); }
  // all_rotor_modes of one case, in k order.
  std::vector<RotorModeRow> Read(int64_t case_id) {
    Statement s(*db_, "SELECT k, frequency_hz, damping_ratio, shape_at_contact FROM all_rotor_modes WHERE case_id = ?"
                      " ORDER BY k");
    s.Bind(1, case_id);
    std::vector<RotorModeRow> out;
    while (s.Step()) {
      EXPECT_EQ(s.Int(0), static_cast<int64_t>(out.size()) + 1);
      out.push_back({s.Double(1), s.Double(2), s.Double(3)});
    }
    return out;
  }
  static void ExpectSameBits(const std::vector<RotorModeRow>& a, const std::vector<RotorModeRow>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(std::memcmp(&a[k].frequency_hz, &b[k].frequency_hz, sizeof(double)), 0) << k << ": " << a[k].frequency_hz;
      EXPECT_EQ(std::memcmp(&a[k].damping_ratio, &b[k].damping_ratio, sizeof(double)), 0) << k << ": " << a[k].damping_ratio;
      EXPECT_EQ(std::memcmp(&a[k].shape_at_contact, &b[k].shape_at_contact, sizeof(double)), 0)
          << k << ": " << a[k].shape_at_contact;
    }
  }
  std::string dir_;
  std::unique_ptr<Database> db_;
};

const std::vector<RotorModeRow> kModes = {{2.474855646349935, 0.005, 0.0038020835679123057},
                                          {9.89942258539974, 0.005, 0.007539543358693174},
                                          {22.273700817149418, 0.005, 0.011148854001518172}};

TEST_F(RotorModeLists, TwoCasesThatShareARotorStoreItsListsOnceAndBothReadThem) {
  {
    Transaction txn(*db_);
    RotorModeWriter writer(*db_);
    writer.Write(1, kModes);
    writer.Write(2, kModes);
    txn.Commit();
  }
  EXPECT_EQ(Count("SELECT count(*) FROM rotor_mode_lists"), 3);  // frequencies, damping ratios, shapes
  EXPECT_EQ(Count("SELECT count(*) FROM case_rotor_modes"), 2);
  EXPECT_EQ(Count("SELECT count(DISTINCT frequency_list || ',' || damping_ratio_list || ',' || shape_at_contact_list)"
                  " FROM case_rotor_modes"),
            1);
  ExpectSameBits(Read(1), kModes);
  ExpectSameBits(Read(2), kModes);
}

TEST_F(RotorModeLists, AnotherContactLocationSharesTheFrequenciesAndDampingRatios) {
  auto moved = kModes;
  for (auto& m : moved) m.shape_at_contact *= 0.5;
  auto damped = kModes;
  for (auto& m : damped) m.damping_ratio = 0.02;
  {
    Transaction txn(*db_);
    RotorModeWriter writer(*db_);
    writer.Write(1, kModes);
    writer.Write(2, moved);
    writer.Write(3, damped);
    txn.Commit();
  }
  EXPECT_EQ(Count("SELECT count(*) FROM rotor_mode_lists"), 5);
  EXPECT_EQ(Count("SELECT count(DISTINCT frequency_list) FROM case_rotor_modes"), 1);
  ExpectSameBits(Read(2), moved);
  ExpectSameBits(Read(3), damped);
}

TEST_F(RotorModeLists, EveryDoubleReadsBackExactly) {
  const std::vector<RotorModeRow> odd = {{1.0 / 3.0, std::numeric_limits<double>::denorm_min(), -1e-300},
                                         {7833.0, 0.1 + 0.2, std::numeric_limits<double>::max()},
                                         {std::nextafter(1.0, 2.0), 1e-17, -2.5e17}};
  {
    Transaction txn(*db_);
    RotorModeWriter writer(*db_);
    writer.Write(7, odd);
    txn.Commit();
  }
  ExpectSameBits(Read(7), odd);
  EXPECT_EQ(RotorModeListText({0.5, 7833.0, 1.0 / 3.0}), "[0.5,7833,0.3333333333333333]");
}

TEST_F(RotorModeLists, ARolledBackListIsWrittenAgainAndAnEarlierRunsListsAreReused) {
  RotorModeWriter writer(*db_);
  {
    Transaction txn(*db_);
    writer.Write(1, kModes);
  }  // rolled back: the lists it inserted are gone
  writer.Reset();
  {
    Transaction txn(*db_);
    writer.Write(2, kModes);
    txn.Commit();
  }
  ExpectSameBits(Read(2), kModes);
  EXPECT_EQ(Count("SELECT count(*) FROM all_rotor_modes WHERE case_id = 1"), 0);
  RotorModeWriter resumed(*db_);  // a later run into the same database
  {
    Transaction txn(*db_);
    resumed.Write(3, kModes);
    txn.Commit();
  }
  EXPECT_EQ(Count("SELECT count(*) FROM rotor_mode_lists"), 3);
  ExpectSameBits(Read(3), kModes);
}

TEST_F(RotorModeLists, ACaseWrittenAgainReplacesItsModesAndAnOlderSetRowAlike) {
  // A case stored by a studyrun before step 8 (rotor_mode_sets), run again.
  db_->Exec("INSERT INTO rotor_mode_sets (case_id, modes) VALUES (4, '[[1.5,0.01,0.25]]')");
  ASSERT_EQ(Read(4).size(), 1u);
  EXPECT_EQ(Read(4)[0].frequency_hz, 1.5);
  Transaction txn(*db_);
  RotorModeWriter writer(*db_);
  writer.Clear(4);
  writer.Write(4, kModes);
  txn.Commit();
  ExpectSameBits(Read(4), kModes);
}

TEST_F(RotorModeLists, ATextUnderAnotherListsHashIsRefused) {
  const std::string text = RotorModeListText({kModes[0].frequency_hz, kModes[1].frequency_hz, kModes[2].frequency_hz});
  Statement put(*db_, "INSERT INTO rotor_mode_lists (hash, list) VALUES (?, '[1,2,3]')");
  put.Bind(1, RotorModeListHash(text)).Run();
  Transaction txn(*db_);
  RotorModeWriter writer(*db_);
  try {
    writer.Write(1, kModes);
    FAIL() << "a second text under one hash was accepted";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("share the hash"), std::string::npos) << e.what();
  }
}

// A study of 3 contact locations x 2 stator stiffnesses x 2 frictions: one
// rotor's frequencies and damping ratios, one shape list per location.
class RotorModeStorage : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = studyrun::testing::TempDir("rotor-mode-storage"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Views(const std::string& db) {
    const auto r = studyrun::testing::RunShell("'" STUDYRUN_SOURCE_DIR "/scripts/dump-views' " + db, dir_);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  }
  std::string dir_;
};

TEST_F(RotorModeStorage, AStatorAndFrictionSweepStoresOneRotorInARunAndInMergedShards) {
  using studyrun::testing::QueryCount;
  using studyrun::testing::QueryReal;
  using studyrun::testing::RunStudyrun;
  studyrun::testing::WriteFile(
      dir_ + "/s.yaml",
      "study: shared-rotor\n" + studyrun::testing::SimpleShaftModelYaml() +
          "analyses:\n  analytic:\n    max_frequency_hz: 50\nsweep:\n  grid:\n"
          "    model.rotor.contact_location: [2, 4, 6.02]\n    model.stator.stiffness: [3.361e6, 5e6]\n"
          "    model.contact.friction: [0.2, 0.3]\n");
  ASSERT_EQ(RunStudyrun("run s.yaml --db whole.db --quiet", dir_).exit_code, 0);
  const std::string whole = dir_ + "/whole.db";
  EXPECT_EQ(QueryCount(whole, "SELECT count(*) FROM rotor_modes"), 12 * 7);
  EXPECT_EQ(QueryCount(whole, "SELECT count(*) FROM rotor_mode_lists"), 2 + 3);
  EXPECT_EQ(QueryCount(whole, "SELECT count(*) FROM rotor_mode_sets"), 0);
  // Pinned-pinned Euler beam, Eqs. (18)-(20): omega_k = (k pi / L)^2 sqrt(E I / (rho A)),
  // Phi_k(b) = sqrt(2 / (rho A L)) sin(k pi b / L).
  const double pi = std::acos(-1.0), L = 12.04, d = 0.1778, rho = 7833, E = 2.068e11;
  const double A = pi * d * d / 4, I = pi * d * d * d * d / 64;
  for (int k = 1; k <= 7; ++k) {
    const double f = std::pow(k * pi / L, 2) * std::sqrt(E * I / (rho * A)) / (2 * pi);
    const double shape = std::sqrt(2 / (rho * A * L)) * std::sin(k * pi * 4 / L);
    const std::string where = " FROM rotor_modes m JOIN cases c USING (case_id) WHERE c.rotor_contact_location = 4"
                              " AND m.k = " + std::to_string(k);
    EXPECT_NEAR(QueryReal(whole, "SELECT max(frequency_hz)" + where), f, 1e-9 * f) << k;
    EXPECT_NEAR(QueryReal(whole, "SELECT min(frequency_hz)" + where), f, 1e-9 * f) << k;
    EXPECT_NEAR(QueryReal(whole, "SELECT max(shape_at_contact)" + where), shape, 1e-9 * std::abs(shape) + 1e-15) << k;
    EXPECT_EQ(QueryReal(whole, "SELECT max(damping_ratio)" + where), 0.005) << k;
  }
  // Shards number their lists each its own way (shard 2 meets another location first): merge matches them by content.
  for (const char* k : {"2", "1"})
    ASSERT_EQ(RunStudyrun(std::string("run s.yaml --shard ") + k + "/2 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(RunStudyrun("merge merged.db shared-rotor-shard-2-of-2.db shared-rotor-shard-1-of-2.db", dir_).exit_code, 0);
  EXPECT_EQ(QueryCount(dir_ + "/merged.db", "SELECT count(*) FROM rotor_mode_lists"), 2 + 3);
  EXPECT_EQ(Views(whole), Views(dir_ + "/merged.db"));
  // Merging a shard again adds no list.
  ASSERT_EQ(RunStudyrun("merge merged.db shared-rotor-shard-1-of-2.db", dir_).exit_code, 0);
  EXPECT_EQ(QueryCount(dir_ + "/merged.db", "SELECT count(*) FROM rotor_mode_lists"), 2 + 3);
  EXPECT_EQ(Views(whole), Views(dir_ + "/merged.db"));
}

TEST_F(RotorModeStorage, MergeRefusesTwoListsUnderOneHashAndWritesNothing) {
  using studyrun::testing::RunShell;
  using studyrun::testing::RunStudyrun;
  studyrun::testing::WriteFile(dir_ + "/s.yaml", "study: clash\n" + studyrun::testing::SimpleShaftModelYaml() +
                                                     "analyses:\n  analytic:\n    max_frequency_hz: 50\nsweep:\n  grid:\n"
                                                     "    model.contact.friction: [0.2, 0.3]\n");
  for (const char* k : {"1", "2"})
    ASSERT_EQ(RunStudyrun(std::string("run s.yaml --shard ") + k + "/2 --quiet", dir_).exit_code, 0);
  // Shard 2's frequency list altered under its hash (what a collision would look like).
  ASSERT_EQ(RunShell("sqlite3 clash-shard-2-of-2.db \"UPDATE rotor_mode_lists SET list = '[1,2,3]' WHERE list_id ="
                     " (SELECT frequency_list FROM case_rotor_modes)\"",
                     dir_)
                .exit_code,
            0);
  const auto r = RunStudyrun("merge merged.db clash-shard-1-of-2.db clash-shard-2-of-2.db", dir_);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("two lists of rotor modes share the hash"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/merged.db"));
}

}  // namespace
}  // namespace studyrun::store
