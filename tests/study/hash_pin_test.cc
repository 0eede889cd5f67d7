// Case hashes do not move: every study the project ships (studies/, their
// bench studies, and the copy of the first-release study the tests pin) is
// planned and hashed, and its hashes are compared with the ones recorded from
// 244eeee (tests/fixtures/hashes/case-hashes.txt). A hash identifies a case in
// every existing database: a changed hash re-runs the case on resume and
// splits a merged study in two. tests/fixtures/hashes/swept-settings.yaml adds
// what no shipped study does: swept analysis settings.
//
// The fixture holds, per study, its case count, its first and last hash and
// the SHA-256 of all its hashes (one per line, in plan order), so a 100,000
// case study costs one line. To record it again (only when a hash change is
// intended and the model version is bumped): STUDYRUN_RECORD_HASHES=1.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/common/sha256.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"

namespace studyrun::study {
namespace {

const char* kFixture = STUDYRUN_SOURCE_DIR "/tests/fixtures/hashes/case-hashes.txt";

// Every shipped study, by path below the source directory.
const std::vector<std::string>& ShippedStudies() {
  static const std::vector<std::string> studies = {
      "studies/bartha2000-rig-calibrated.yaml",
      "studies/bartha2000-rig.yaml",
      "studies/childs2007-simple-shaft-rundown.yaml",
      "studies/childs2007-simple-shaft-transient.yaml",
      "studies/childs2007-simple-shaft.yaml",
      "studies/design-space-map.yaml",
      "studies/fe-simple-shaft.yaml",
      "studies/jeffcott-refine.yaml",
      "studies/two-disk-rotor.yaml",
      "studies/two-disk-unbalance.yaml",  // issue 21 (recorded when added)
      "studies/compressor.yaml",          // issue 21 (recorded when added)
      "studies/compressor-seal-rub.yaml", // issue 22 (recorded when added)
      "studies/whip-onset-sensitivity.yaml",
      "studies/yu2002-rig.yaml",
      "studies/bench/analytic-100k.yaml",
      "studies/bench/fe-analytic-10k.yaml",
      "studies/bench/transient-1000.yaml",
      "tests/fixtures/first-release/childs2007-simple-shaft-transient.yaml",
      "tests/fixtures/hashes/swept-settings.yaml",  // swept analysis settings (recorded with 244eeee's binary)
  };
  return studies;
}

// "<count> <first> <last> <sha256 of all>" of one study's plan.
std::string HashLine(const std::string& path) {
  const Study s = ReadStudyFile(std::string(STUDYRUN_SOURCE_DIR) + "/" + path);
  const Plan plan(s);
  Sha256 all;
  std::string first, last;
  model::CaseValues values;
  for (size_t i = 0; i < plan.size(); ++i) {
    plan.CaseInto(i, values);
    last = plan.Hash(values);
    if (i == 0) first = last;
    all.Update(last + "\n");
  }
  return std::to_string(plan.size()) + " " + first + " " + last + " " + all.HexDigest();
}

std::map<std::string, std::string> RecordedLines() {
  std::map<std::string, std::string> lines;
  std::ifstream in(kFixture);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t space = line.find(' ');
    lines[line.substr(0, space)] = line.substr(space + 1);
  }
  return lines;
}

TEST(CaseHashes, EveryShippedStudyHashesAsRecordedFrom244eeee) {
  if (std::getenv("STUDYRUN_RECORD_HASHES")) {
    std::ofstream out(kFixture);
    out << "# study  cases  first-hash  last-hash  sha256-of-all-hashes (recorded from 244eeee; see hash_pin_test.cc)\n";
    for (const auto& path : ShippedStudies()) out << path << " " << HashLine(path) << "\n";
    GTEST_SKIP() << "recorded " << kFixture;
  }
  const auto recorded = RecordedLines();
  ASSERT_EQ(recorded.size(), ShippedStudies().size()) << kFixture;
  for (const auto& path : ShippedStudies()) {
    const auto it = recorded.find(path);
    ASSERT_NE(it, recorded.end()) << path << " has no recorded hashes";
    EXPECT_EQ(HashLine(path), it->second) << path;
  }
}

TEST(CaseHashes, EveryShippedStudyIsPinned) {
  // A study added to studies/ must be added to the list above (and recorded).
  std::vector<std::string> listed;
  const std::string command = std::string("cd ") + STUDYRUN_SOURCE_DIR + " && ls studies/*.yaml studies/bench/*.yaml";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) {
    std::string line(buffer);
    if (!line.empty() && line.back() == '\n') line.pop_back();
    listed.push_back(line);
  }
  pclose(pipe);
  ASSERT_FALSE(listed.empty());
  for (const auto& path : listed)
    EXPECT_NE(std::find(ShippedStudies().begin(), ShippedStudies().end(), path), ShippedStudies().end())
        << path << " is not pinned in hash_pin_test.cc";
}

}  // namespace
}  // namespace studyrun::study
