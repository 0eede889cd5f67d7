// studyrun query and pragmas (issue 19 item 16): the pragmas that only read
// answer, `PRAGMA journal_mode` included (SQLite counts it as a write even
// in its query form); every pragma that would change the file stays refused
// before it runs, and the file is left as it was.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

using testing::RunStudyrun;
namespace fs = std::filesystem;

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST(QueryPragma, ReadOnlyPragmasAnswerAndWritingOnesAreRefused) {
  const std::string dir = testing::TempDir("query-pragma");
  testing::WriteFile(dir + "/s.yaml", "study: pragmas\n" + testing::PaperJeffcottModelYaml() +
                                          "analyses:\n  analytic: {max_frequency_hz: 20}\n"
                                          "sweep:\n  grid:\n    model.contact.friction: [0.1, 0.2]\n");
  ASSERT_EQ(RunStudyrun("run s.yaml --db p.db --quiet", dir).exit_code, 0);
  const std::string db = dir + "/p.db";
  const std::string before = Bytes(db);
  const std::string version = RunStudyrun("query p.db 'PRAGMA user_version' --csv", dir).output;
  for (const char* reads : {"PRAGMA journal_mode", "pragma main.JOURNAL_MODE ;", "PRAGMA user_version",
                            "PRAGMA table_info(runs)", "PRAGMA integrity_check"}) {
    const auto r = RunStudyrun(std::string("query p.db '") + reads + "' --csv", dir);
    EXPECT_EQ(r.exit_code, 0) << reads << ": " << r.output;
  }
  EXPECT_EQ(RunStudyrun("query p.db 'PRAGMA journal_mode' --csv", dir).output, "journal_mode\nwal\n");
  for (const char* writes : {"PRAGMA journal_mode = DELETE", "PRAGMA journal_mode(delete)", "PRAGMA main.journal_mode=off",
                             "PRAGMA wal_checkpoint(TRUNCATE)", "PRAGMA incremental_vacuum", "PRAGMA user_version = 3",
                             "PRAGMA journal_mode; PRAGMA journal_mode = delete"}) {
    const auto r = RunStudyrun(std::string("query p.db '") + writes + "'", dir);
    EXPECT_EQ(r.exit_code, 2) << writes << ": " << r.output;
    EXPECT_TRUE(r.output.find("query is read-only: the statement would write") != std::string::npos ||
                r.output.find("more than one SQL statement") != std::string::npos)
        << writes << ": " << r.output;
  }
  EXPECT_EQ(RunStudyrun("query p.db 'PRAGMA journal_mode' --csv", dir).output, "journal_mode\nwal\n");
  EXPECT_EQ(RunStudyrun("query p.db 'PRAGMA user_version' --csv", dir).output, version);
  EXPECT_EQ(Bytes(db), before);
  EXPECT_FALSE(fs::exists(db + "-wal"));
  EXPECT_FALSE(fs::exists(db + "-shm"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace studyrun
