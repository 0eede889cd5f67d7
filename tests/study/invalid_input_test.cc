// One fixture per class of invalid input (tests/fixtures/invalid/*.yaml). The
// first line of each says what must be reported:
//   # expect: <message part>[|<another part>...]@<line>:<column>
// Every part must appear in the report; the first part's diagnostic must sit
// at that line and column. The CLI must exit 2 and write nothing.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/run/preflight.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"
#include "tests/test_support.h"

namespace studyrun::study {
namespace {

namespace fs = std::filesystem;

struct Expectation {
  std::vector<std::string> parts;
  int line = 0, column = 0;
};

Expectation ReadExpectation(const fs::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string prefix = "# expect: ";
  EXPECT_EQ(first.rfind(prefix, 0), 0u) << file;
  std::string spec = first.substr(prefix.size());
  Expectation e;
  const auto at = spec.rfind('@');
  std::string where = spec.substr(at + 1);
  spec = spec.substr(0, at);
  if (!where.empty()) std::sscanf(where.c_str(), "%d:%d", &e.line, &e.column);
  size_t start = 0;
  for (size_t bar; (bar = spec.find('|', start)) != std::string::npos; start = bar + 1) e.parts.push_back(spec.substr(start, bar - start));
  e.parts.push_back(spec.substr(start));
  return e;
}

std::vector<fs::path> Fixtures() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(STUDYRUN_SOURCE_DIR "/tests/fixtures/invalid")) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

class InvalidStudy : public ::testing::TestWithParam<fs::path> {};

TEST_P(InvalidStudy, IsRefusedWithFileLineColumnKeyAndRule) {
  const fs::path file = GetParam();
  const Expectation e = ReadExpectation(file);
  try {
    const Study s = ReadStudyFile(file.string());
    const Plan plan(s);
    run::Preflight(plan);  // what needs the cases' physics (the transient's limits)
    FAIL() << file << " was accepted";
  } catch (const InputError& error) {
    const std::string report = error.what();
    for (const auto& part : e.parts) EXPECT_NE(report.find(part), std::string::npos) << "missing '" << part << "' in\n" << report;
    if (e.line > 0) {
      bool located = false;
      for (const auto& d : error.diagnostics())
        if (Format(d).find(e.parts.front()) != std::string::npos) {
          EXPECT_EQ(d.mark.line, e.line) << Format(d);
          EXPECT_EQ(d.mark.column, e.column) << Format(d);
          EXPECT_EQ(d.file, file.string());
          located = true;
        }
      EXPECT_TRUE(located) << report;
    }
    EXPECT_EQ(error.diagnostics().size(), e.parts.size()) << report;
  }
}

TEST_P(InvalidStudy, CommandLineExitsTwoAndWritesNothing) {
  const std::string dir = studyrun::testing::TempDir("invalid");
  const auto r = studyrun::testing::RunStudyrun("run '" + GetParam().string() + "' --db out.db", dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().filename().string()), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir)) << "something was written";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, InvalidStudy, ::testing::ValuesIn(Fixtures()),
                         [](const ::testing::TestParamInfo<fs::path>& param_info) {
                           std::string name = param_info.param.stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace studyrun::study
