#include "tests/test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "engine/store/sqlite.h"

namespace studyrun::testing {

int64_t QueryCount(const std::string& database, const std::string& sql) {
  store::Database db(database, store::Database::Mode::kReadOnly);
  return db.QueryInt(sql);
}

double QueryReal(const std::string& database, const std::string& sql) {
  store::Database db(database, store::Database::Mode::kReadOnly);
  store::Statement s(db, sql);
  return s.Step() ? s.Double(0) : std::nan("");
}

std::string TempDir(const std::string& tag) {
  static std::mt19937_64 rng(std::random_device{}());
  auto dir = std::filesystem::temp_directory_path() / ("studyrun-" + tag + "-" + std::to_string(rng() % 1000000000));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

CommandResult RunStudyrun(const std::string& args, const std::string& cwd) {
  return RunShell("\"$STUDYRUN\" " + args, cwd);
}

CommandResult RunShell(const std::string& line, const std::string& cwd) {
  const std::string command = "cd '" + cwd + "' && STUDYRUN='" STUDYRUN_BINARY "' && { " + line + "\n} 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string SimpleShaftModelYaml() {
  return R"(model:
  rotor:
    type: uniform_beam
    length: 12.04
    diameter: 0.1778
    density: 7833
    youngs_modulus: 2.068e11
    modes: 7
    damping_ratio: 0.005
    contact_location: 6.02
    radius: 0.0889
  stator:
    mass: 139
    stiffness: 3.361e6
    damping: 216
  contact:
    clearance: 0.04445
    friction: 0.25
)";
}

std::string PaperJeffcottModelYaml() {
  return R"(model:
  rotor: {type: jeffcott, mass: 1171, stiffness: 2.832e5, damping: 182, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e9}
)";
}

}  // namespace studyrun::testing
