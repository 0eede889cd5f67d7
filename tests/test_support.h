#pragma once
// Shared fixtures: the paper's simple shaft, a Jeffcott rotor, temporary
// folders and running the studyrun binary.
#include <cstdint>
#include <string>
#include <variant>

#include "engine/model/paper_models.h"
#include "engine/transient/config.h"

namespace studyrun::testing {

/// The fields of a model's rotor or stator kind (the test asserts its kind).
inline model::JeffcottRotor& Jeffcott(model::Rotor& r) { return std::get<model::JeffcottRotor>(r.kind); }
inline const model::JeffcottRotor& Jeffcott(const model::Rotor& r) { return std::get<model::JeffcottRotor>(r.kind); }
inline model::UniformBeamRotor& Beam(model::Rotor& r) { return std::get<model::UniformBeamRotor>(r.kind); }
inline const model::UniformBeamRotor& Beam(const model::Rotor& r) { return std::get<model::UniformBeamRotor>(r.kind); }
inline model::FiniteElementRotor& Fe(model::Rotor& r) { return std::get<model::FiniteElementRotor>(r.kind); }
inline const model::FiniteElementRotor& Fe(const model::Rotor& r) { return std::get<model::FiniteElementRotor>(r.kind); }
inline model::PointMassStator& PointMass(model::Stator& s) { return std::get<model::PointMassStator>(s.kind); }
inline const model::PointMassStator& PointMass(const model::Stator& s) { return std::get<model::PointMassStator>(s.kind); }

inline model::Model SimpleShaft(int modes, double contact_location, double damping_ratio = 0.005) {
  return model::PaperSimpleShaft(modes, contact_location, damping_ratio);
}
inline model::Model SimpleJeffcott() { return model::PaperSimpleJeffcott(); }
/// Black's Jeffcott rotor with friction below min mu* (no backward whirl
/// possible) and an imbalance driving it through its critical speed (148.6 rpm).
inline model::Model ImbalancedJeffcott() {
  auto m = SimpleJeffcott();
  Jeffcott(m.rotor).damping = 910;  // zeta = 0.025: settles within the run
  m.rotor.imbalance = 5;           // kg m
  m.contact.friction = 0.005;
  return m;
}

/// A "very large k_L" (1e9 N/m): the clearance stays close to C_r.
inline model::Model StiffContact(model::Model m) {
  m.contact.stiffness = 1e9;
  return m;
}

/// Transient settings of the tests: the run's last 40 % judged (25 % above
/// 20 s, where whip has built up), starting just touching (1.0005 C_r) with
/// a backward precession kick.
inline transient::TransientConfig TransientSettings(double duration_s = 10, double precession_hz = -5) {
  transient::TransientConfig c;
  c.duration_s = duration_s;
  c.settle_fraction = duration_s > 20 ? 0.75 : 0.6;
  c.initial_eccentricity = 1.0005;
  c.initial_precession_hz = precession_hz;
  return c;
}

/// The one integer an SQL query on a database gives (read-only).
int64_t QueryCount(const std::string& database, const std::string& sql);

/// The one number an SQL query on a database gives (read-only); NaN for no row.
double QueryReal(const std::string& database, const std::string& sql);

/// A fresh empty folder under the system temp dir.
std::string TempDir(const std::string& tag);

struct CommandResult {
  int exit_code;
  std::string output;  ///< stdout + stderr
};
/// Runs build/bin/studyrun with the arguments (shell-quoted) in folder `cwd`.
CommandResult RunStudyrun(const std::string& args, const std::string& cwd);
/// Runs a shell command line in folder `cwd`; $STUDYRUN is the binary.
CommandResult RunShell(const std::string& command, const std::string& cwd);

void WriteFile(const std::string& path, const std::string& text);

/// The simple-shaft model section of a study file (YAML text, 2-space indent).
std::string SimpleShaftModelYaml();
/// The model section of the paper's Jeffcott rotor (Black's: 1171 kg,
/// 2.832e5 N/m, 182 N s/m, its 139 kg stator, mu = 0.25), as SimpleJeffcott().
std::string PaperJeffcottModelYaml();

}  // namespace studyrun::testing
