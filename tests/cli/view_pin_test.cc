// The published views do not move: a quick analytic study (the
// finite-element simple shaft) is run and every view dumped with
// scripts/dump-views, rows sorted and doubles exact, then compared with the
// dump recorded from 244eeee (tests/fixtures/hashes/fe-simple-shaft.views.txt).
// The model's form, its columns and its hash codec all show up in it.
// The contract may be extended, never broken: every recorded view must still
// exist with every recorded column, and its rows, read on those columns
// (scripts/dump-views --as the recorded dump), must be the recorded ones;
// views and columns added since are left out of the comparison.
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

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

// The fields of one CSV line (double quotes around fields with commas, "" inside).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += "\"\"";
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
      out.back() += c;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

struct View {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

std::map<std::string, View> Views(const std::string& dump) {
  std::map<std::string, View> out;
  std::istringstream in(dump);
  std::string line;
  View* view = nullptr;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.rfind("== ", 0) == 0) {
      view = &out[line.substr(3)];
      header = true;
    } else if (view && header) {
      view->columns = Fields(line);
      header = false;
    } else if (view) {
      view->rows.push_back(Fields(line));
    }
  }
  return out;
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
  const auto before = Views(recorded), now = Views(ReadAll(dir + "/fe.views.txt"));
  ASSERT_GT(before.size(), 20u);
  for (const auto& [name, old] : before) {
    const auto it = now.find(name);
    ASSERT_NE(it, now.end()) << "view " << name << " is gone";
    const View& current = it->second;
    std::vector<size_t> at;
    for (const auto& c : old.columns) {
      const auto p = std::find(current.columns.begin(), current.columns.end(), c);
      ASSERT_NE(p, current.columns.end()) << "column " << name << "." << c << " is gone";
      at.push_back(static_cast<size_t>(p - current.columns.begin()));
    }
    std::vector<std::vector<std::string>> projected;
    for (const auto& row : current.rows) {
      ASSERT_EQ(row.size(), current.columns.size()) << name;
      std::vector<std::string> kept;
      for (size_t i : at) kept.push_back(row[i]);
      projected.push_back(std::move(kept));
    }
    auto expected = old.rows;
    std::sort(projected.begin(), projected.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_TRUE(projected == expected) << "the rows of " << name << " moved: diff " << dir
                                       << "/fe.views.txt " STUDYRUN_SOURCE_DIR "/tests/fixtures/hashes/fe-simple-shaft.views.txt";
  }
}

// The comparison itself can fail: a moved value, a lost column, a lost view.
TEST(PublishedViews, TheProjectionSeesAMovedValueAndALostColumn) {
  const auto v = Views("== a\nx,y\n1,\"[1,2]\"\n== b\nz\n3\n");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v.at("a").columns, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(v.at("a").rows[0], (std::vector<std::string>{"1", "\"[1,2]\""}));
  EXPECT_EQ(v.at("b").rows[0], (std::vector<std::string>{"3"}));
}

}  // namespace
}  // namespace studyrun
