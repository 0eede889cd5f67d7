// Reading and writing apart (issue 20): the command line holds no SQL of its
// own. What the commands read goes through store::ResultReader, what they
// write through store::ResultStore; `query` runs the user's statement
// through store::PrepareReadOnlyStatement. A statement prepared or executed
// in engine/cli fails this test with its file and line.
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>

namespace studyrun {
namespace {

TEST(CliHoldsNoSql, NoCommandPreparesOrExecutesAStatementOfItsOwn) {
  // A connection or statement of its own, or SQL run through one.
  const std::regex own_sql(
      R"((\bQueryInt|\bExec|PrepareSingleStatement|\bstore::Statement\s+\w+|\bstore::Database\s+\w+|make_unique<store::(Database|Statement)>)\s*[({])");
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(STUDYRUN_SOURCE_DIR "/engine/cli")) {
    if (entry.path().extension() != ".cc" && entry.path().extension() != ".h") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      EXPECT_FALSE(std::regex_search(line, own_sql)) << entry.path().string() << ":" << n << ": " << line;
  }
  EXPECT_GE(files, 4u);
}

}  // namespace
}  // namespace studyrun
