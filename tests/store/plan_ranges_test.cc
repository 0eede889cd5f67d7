// The current plan's case-id ranges (plan_ranges): registering a plan again,
// whole or as a shard, in any order, only ever adds to them, and they stay
// disjoint (current_cases reads one range per case: the largest lo <= id).
#include <filesystem>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/store/schema.h"
#include "engine/store/sqlite.h"
#include "tests/test_support.h"

namespace studyrun::store {
namespace {

using Ranges = std::vector<std::pair<int64_t, int64_t>>;

Ranges Stored(Database& db, const std::string& hash) {
  Statement s(db, "SELECT lo, hi FROM plan_ranges WHERE study_hash = ? ORDER BY lo");
  s.Bind(1, std::string_view(hash));
  Ranges out;
  while (s.Step()) out.emplace_back(s.Int(0), s.Int(1));
  return out;
}

class PlanRanges : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = studyrun::testing::TempDir("plan-ranges");
    db_ = std::make_unique<Database>(dir_ + "/t.db", Database::Mode::kReadWriteCreate);
    EnsureSchema(*db_);
  }
  void TearDown() override {
    db_.reset();
    std::filesystem::remove_all(dir_);
  }
  void Add(const std::string& hash, const Ranges& ranges) {
    Transaction txn(*db_);
    AddPlanRanges(*db_, hash, ranges);
    txn.Commit();
  }
  std::string dir_;
  std::unique_ptr<Database> db_;
};

TEST_F(PlanRanges, AShardOfTheWholePlanShrinksNothing) {
  Add("a", {{1, 18}});
  Add("a", CompressIds({1, 4, 7, 10, 13, 16}));  // --shard 1/3 of the same plan
  EXPECT_EQ(Stored(*db_, "a"), (Ranges{{1, 18}}));
}

TEST_F(PlanRanges, ShardsInAnyOrderJoinIntoTheWholePlan) {
  Add("a", CompressIds({2, 5, 8, 11}));
  Add("a", CompressIds({3, 6, 9, 12}));
  EXPECT_EQ(Stored(*db_, "a"), (Ranges{{2, 3}, {5, 6}, {8, 9}, {11, 12}}));
  Add("a", CompressIds({1, 4, 7, 10}));
  EXPECT_EQ(Stored(*db_, "a"), (Ranges{{1, 12}}));
}

TEST_F(PlanRanges, ARangeSpanningSeveralAbsorbsThemAndOtherTextsAreLeftAlone) {
  Add("a", {{3, 4}, {7, 9}, {12, 12}, {20, 30}});
  Add("b", {{5, 6}});
  Add("a", {{4, 12}});
  EXPECT_EQ(Stored(*db_, "a"), (Ranges{{3, 12}, {20, 30}}));
  Add("a", {{13, 19}});  // touches both neighbours
  EXPECT_EQ(Stored(*db_, "a"), (Ranges{{3, 30}}));
  Add("a", {{25, 26}, {1, 1}});  // inside one; before all
  EXPECT_EQ(Stored(*db_, "a"), (Ranges{{1, 1}, {3, 30}}));
  EXPECT_EQ(Stored(*db_, "b"), (Ranges{{5, 6}}));
}

}  // namespace
}  // namespace studyrun::store
