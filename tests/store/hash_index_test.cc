// The (study, hash) index of study_cases: a study new to the database
// registers without it (it is random: every slice rewrote its pages), and it
// is there again when the run finishes, when the store closes without
// finishing, and when a store opens a database a killed run left without it;
// a study the database holds already keeps it for its look-ups.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/model/parameters.h"
#include "engine/store/result_store.h"
#include "engine/store/sqlite.h"
#include "tests/test_support.h"

namespace studyrun::store {
namespace {

class HashIndex : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = studyrun::testing::TempDir("hash-index"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path() const { return dir_ + "/t.db"; }
  bool HasIndex() {
    Database db(Path(), Database::Mode::kReadOnly);
    return db.QueryInt("SELECT count(*) FROM sqlite_master WHERE type = 'index' AND name = 'study_cases_by_hash'") == 1;
  }
  // Registers `n` cases of study "s" (hashes h0, h1, ...) in a run of its own.
  static int64_t RegisterCases(ResultStore& store, size_t n, size_t& already_done, std::vector<results::PendingCase>& pending) {
    const int64_t run = store.BeginRun({"s", "s.yaml", "study: s\n", 1, n});
    std::vector<results::PlannedCase> cases;
    for (size_t i = 0; i < n; ++i) cases.push_back({i, "h" + std::to_string(i)});
    const auto values = [](size_t) {
      model::CaseValues v;
      v.model.resize(model::ModelParameters().size());
      return v;
    };
    store.Register("s", cases, values, run, pending, already_done);
    return run;
  }
  std::string dir_;
};

TEST_F(HashIndex, AFreshStudyRegistersWithoutItAndItsFinishBuildsIt) {
  ResultStore store(Path());
  EXPECT_TRUE(HasIndex());
  size_t done = 0;
  std::vector<results::PendingCase> pending;
  const int64_t run = RegisterCases(store, 5, done, pending);
  EXPECT_EQ(pending.size(), 5u);
  EXPECT_FALSE(HasIndex());
  store.FinishRun(run, 0, 0, false);
  EXPECT_TRUE(HasIndex());
  // The index is the schema's own, and unique.
  Database db(Path(), Database::Mode::kReadOnly);
  EXPECT_EQ(db.QueryInt("SELECT count(*) FROM sqlite_master WHERE name = 'study_cases_by_hash' AND sql ="
                        " 'CREATE UNIQUE INDEX study_cases_by_hash ON study_cases (study, hash)'"),
            1);
}

TEST_F(HashIndex, AStoreClosedUnfinishedOrAKilledRunsDatabaseGetsItBack) {
  {
    ResultStore store(Path());
    size_t done = 0;
    std::vector<results::PendingCase> pending;
    RegisterCases(store, 3, done, pending);
    EXPECT_FALSE(HasIndex());
  }  // closed without FinishRun (a run that failed)
  EXPECT_TRUE(HasIndex());
  {
    Database db(Path(), Database::Mode::kReadWriteCreate);  // what a kill -9 during registration leaves
    db.Exec("DROP INDEX study_cases_by_hash");
  }
  EXPECT_FALSE(HasIndex());
  ResultStore store(Path());
  EXPECT_TRUE(HasIndex());
}

TEST_F(HashIndex, AStudyTheDatabaseHoldsKeepsItAndFindsItsCasesThroughIt) {
  ResultStore store(Path());
  size_t done = 0;
  std::vector<results::PendingCase> pending;
  store.FinishRun(RegisterCases(store, 4, done, pending), 0, 0, false);
  pending.clear();
  const int64_t run = RegisterCases(store, 6, done, pending);  // the same 4 (pending) and 2 new
  EXPECT_TRUE(HasIndex());
  ASSERT_EQ(pending.size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(pending[i].case_id, static_cast<int64_t>(i) + 1);
    EXPECT_EQ(pending[i].seen_before, i < 4) << i;
  }
  store.FinishRun(run, 0, 0, false);
  EXPECT_TRUE(HasIndex());
}

}  // namespace
}  // namespace studyrun::store
