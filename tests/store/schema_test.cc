#include "engine/store/schema.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "engine/model/parameters.h"
#include "engine/transient/run_result.h"
#include "engine/store/sqlite.h"
#include "tests/test_support.h"

namespace studyrun::store {
namespace {

std::vector<std::string> Columns(Database& db, const std::string& view) {
  Statement s(db, "PRAGMA table_info(" + view + ")");
  std::vector<std::string> out;
  while (s.Step()) out.push_back(s.Text(1));
  return out;
}

bool Has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

TEST(Schema, CasesViewHasOneColumnPerModelParameter) {
  const std::string dir = studyrun::testing::TempDir("schema");
  Database db(dir + "/t.db", Database::Mode::kReadWriteCreate);
  EnsureSchema(db);
  const auto cases = Columns(db, "cases");
  for (const auto& spec : model::ModelParameters()) EXPECT_TRUE(Has(cases, model::ColumnName(spec))) << spec.path;
  for (const char* c : {"case_id", "study", "status", "error"}) EXPECT_TRUE(Has(cases, c));
  std::filesystem::remove_all(dir);
}

TEST(Schema, ContractViewsExistWithTheirColumns) {
  const std::string dir = studyrun::testing::TempDir("schema");
  Database db(dir + "/t.db", Database::Mode::kReadWriteCreate);
  EnsureSchema(db);
  const std::map<std::string, std::vector<std::string>> contract = {
      {"whirl_ranges", {"case_id", "k", "low_hz", "high_hz", "low_rpm", "high_rpm"}},
      {"whip", {"case_id", "whip_hz", "onset_rpm"}},
      {"transient", {"case_id", "speed_rpm", "status", "error", "precession_hz", "regime", "slip_ratio", "contact_fraction",
                     "mean_eccentricity", "peak_normal_force_n"}},
      {"whirl_whip_map", {"case_id", "rotor_modes", "speed_rpm", "precession_hz", "regime", "whip_hz", "predicted_regime"}},
  };
  for (const auto& [view, columns] : contract) {
    const auto have = Columns(db, view);
    for (const auto& c : columns) EXPECT_TRUE(Has(have, c)) << view << "." << c;
  }
  EXPECT_EQ(db.QueryInt("PRAGMA user_version"), kSchemaVersion);
  std::filesystem::remove_all(dir);
}

TEST(Schema, IsIdempotentAndRefusesANewerDatabase) {
  const std::string dir = studyrun::testing::TempDir("schema");
  {
    Database db(dir + "/t.db", Database::Mode::kReadWriteCreate);
    EnsureSchema(db);
    EnsureSchema(db);
    db.Exec("PRAGMA user_version = 99");
    EXPECT_THROW(EnsureSchema(db), std::runtime_error);
  }
  std::filesystem::remove_all(dir);
}

TEST(ReadOnlyConnection, RefusesWrites) {
  const std::string dir = studyrun::testing::TempDir("readonly");
  {
    Database db(dir + "/t.db", Database::Mode::kReadWriteCreate);
    EnsureSchema(db);
  }
  Database ro(dir + "/t.db", Database::Mode::kReadOnly);
  EXPECT_THROW(ro.Exec("DELETE FROM study_cases"), std::runtime_error);
  EXPECT_THROW(ro.Exec("CREATE TABLE evil (x)"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace studyrun::store

namespace studyrun::store {
namespace {

TEST(Schema, RegistryTablesHoldEveryParameterAndEveryRegime) {
  const std::string dir = studyrun::testing::TempDir("schema");
  Database db(dir + "/t.db", Database::Mode::kReadWriteCreate);
  EnsureSchema(db);
  WriteRegistries(db);
  WriteRegistries(db);  // refreshed, not appended
  EXPECT_EQ(db.QueryInt("SELECT count(*) FROM parameters"), static_cast<int64_t>(model::ModelParameters().size()));
  EXPECT_EQ(db.QueryInt("SELECT count(*) FROM parameters WHERE path = 'model.rotor.mass' AND column_name = 'rotor_mass'"
                        " AND unit = 'kg' AND rule = '> 0' AND applies_to = 'jeffcott' AND default_value IS NULL"),
            1);
  EXPECT_EQ(db.QueryInt("SELECT count(*) FROM parameters WHERE path = 'model.contact.stiffness' AND default_value = '1000000000'"), 1);
  EXPECT_EQ(db.QueryInt("SELECT count(*) FROM regimes"), static_cast<int64_t>(transient::Regimes().size()));
  // Every regime name the schema's views use is one of the engine's.
  const std::string sql = ResultsSchemaSql();
  for (const char* name : {"backward_whip", "backward_whirl"}) {
    EXPECT_NE(sql.find(std::string("'") + name + "'"), std::string::npos);
    Statement s(db, "SELECT count(*) FROM regimes WHERE name = ?");
    s.Bind(1, std::string_view(name));
    ASSERT_TRUE(s.Step());
    EXPECT_EQ(s.Int(0), 1) << name;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace studyrun::store
