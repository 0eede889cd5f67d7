// The published views do not move: a quick analytic study (the
// finite-element simple shaft) is run and every view dumped with
// scripts/dump-views, rows sorted and doubles exact, then compared with the
// dump recorded from 244eeee (tests/fixtures/hashes/fe-simple-shaft.views.txt).
// The model's form, its columns and its hash codec all show up in it. The
// dump is taken `--as` the recorded one: its views and columns, in its order,
// since a published view may gain columns and views (the contract: extend,
// never break) but never lose or change one.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PublishedViews, FiniteElementSimpleShaftDumpsAsRecordedFrom244eeee) {
  const std::string dir = testing::TempDir("view-pin");
  const auto run = testing::RunStudyrun(
      "run " STUDYRUN_SOURCE_DIR "/studies/fe-simple-shaft.yaml --db " + dir + "/fe.db --jobs 1", dir);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto dump = testing::RunShell(
      "STUDYRUN=\"$STUDYRUN\" " STUDYRUN_SOURCE_DIR "/scripts/dump-views fe.db --as " STUDYRUN_SOURCE_DIR
      "/tests/fixtures/hashes/fe-simple-shaft.views.txt > fe.views.txt",
      dir);
  ASSERT_EQ(dump.exit_code, 0) << dump.output;
  const std::string recorded = ReadAll(STUDYRUN_SOURCE_DIR "/tests/fixtures/hashes/fe-simple-shaft.views.txt");
  ASSERT_FALSE(recorded.empty());
  EXPECT_TRUE(ReadAll(dir + "/fe.views.txt") == recorded)
      << "diff " << dir << "/fe.views.txt " STUDYRUN_SOURCE_DIR "/tests/fixtures/hashes/fe-simple-shaft.views.txt";
}

}  // namespace
}  // namespace studyrun
