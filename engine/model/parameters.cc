#include "engine/model/parameters.h"

#include <stdexcept>
#include <string>
#include <unordered_map>

namespace studyrun::model {

const std::vector<ParameterSpec>& ModelParameters() {
  using K = ParameterKind;
  using R = Rule;
  using A = Applies;
  static const std::vector<ParameterSpec> specs = {
      {"rotor.type", K::kWord, R::kAny, A::kAll, "", "rotor model: jeffcott (point mass) or uniform_beam (pinned-pinned Euler beam)",
       {}, false, {"jeffcott", "uniform_beam"}},
      {"rotor.mass", K::kReal, R::kPositive, A::kJeffcott, "kg", "Jeffcott rotor mass m_r", {}},
      {"rotor.stiffness", K::kReal, R::kPositive, A::kJeffcott, "N/m", "Jeffcott rotor stiffness k_r", {}},
      {"rotor.damping", K::kReal, R::kNonNegative, A::kJeffcott, "N s/m", "Jeffcott rotor damping c_r", 0.0},
      {"rotor.length", K::kReal, R::kPositive, A::kUniformBeam, "m", "beam length L", {}},
      {"rotor.diameter", K::kReal, R::kPositive, A::kUniformBeam, "m", "outer diameter", {}},
      {"rotor.inner_diameter", K::kReal, R::kNonNegative, A::kUniformBeam, "m", "inner diameter, 0 = solid", 0.0},
      {"rotor.density", K::kReal, R::kPositive, A::kUniformBeam, "kg/m^3", "density rho", {}},
      {"rotor.youngs_modulus", K::kReal, R::kPositive, A::kUniformBeam, "Pa", "Young's modulus E", {}},
      {"rotor.modes", K::kInteger, R::kPositive, A::kUniformBeam, "", "number n of bending modes kept", {}},
      {"rotor.damping_ratio", K::kRealOrList, R::kNonNegative, A::kUniformBeam, "",
       "modal damping ratio zeta_i: one value for every mode, or a list of n", 0.0},
      {"rotor.contact_location", K::kReal, R::kPositive, A::kUniformBeam, "m", "contact location b, from one end, 0 < b < L", {}},
      {"rotor.radius", K::kReal, R::kPositive, A::kAll, "m", "rotor radius r at the rub", {}},
      {"rotor.imbalance", K::kReal, R::kNonNegative, A::kAll, "kg m", "imbalance m*a (0 = balanced)", 0.0},
      {"rotor.imbalance_location", K::kReal, R::kPositive, A::kUniformBeam, "m",
       "axial location of the imbalance (default: the contact location)", {}, true},
      {"rotor.polar_inertia", K::kReal, R::kNonNegative, A::kAll, "kg m^2",
       "polar moment of inertia for a free spin (0 = speed imposed)", 0.0},
      {"rotor.drive_torque", K::kReal, R::kAny, A::kAll, "N m", "constant motor torque driving the spin (with polar_inertia)", 0.0},
      {"stator.mass", K::kReal, R::kNonNegative, A::kAll, "kg", "stator mass m_s (0 = massless elastic stator)", {}},
      {"stator.stiffness", K::kReal, R::kPositive, A::kAll, "N/m", "stator stiffness k_s", {}},
      {"stator.damping", K::kReal, R::kNonNegative, A::kAll, "N s/m", "stator damping c_s", 0.0},
      {"contact.clearance", K::kReal, R::kPositive, A::kAll, "m", "radial clearance C_r", {}},
      {"contact.friction", K::kReal, R::kNonNegative, A::kAll, "", "Coulomb friction factor mu", {}},
      {"contact.law", K::kWord, R::kAny, A::kAll, "", "normal-force law: linear or hunt_crossley", std::string("linear"), false,
       {"linear", "hunt_crossley"}},
      {"contact.stiffness", K::kReal, R::kPositive, A::kAll, "N/m or N/m^m", "contact stiffness k_L (linear) or k_NL (hunt_crossley)",
       1.0e9},
      {"contact.damping", K::kReal, R::kNonNegative, A::kAll, "N s/m or N s/m^(m+1)",
       "contact damping c_L (linear) or c_NL (hunt_crossley)", 0.0},
      {"contact.exponent", K::kReal, R::kPositive, A::kAll, "", "Hunt-Crossley exponent m (used by hunt_crossley only)", 1.5},
      {"contact.friction_direction", K::kWord, R::kAny, A::kAll, "",
       "slip: f = mu N sgn(V_t); fixed: Black's constant-direction f = mu N", std::string("slip"), false, {"slip", "fixed"}},
      {"contact.slip_velocity", K::kReal, R::kPositive, A::kAll, "m/s",
       "regularisation of sgn(V_t): f = mu N tanh(V_t / slip_velocity)", 5.0e-3},
  };
  return specs;
}

const char* ToString(Applies applies) {
  switch (applies) {
    case Applies::kJeffcott: return "jeffcott";
    case Applies::kUniformBeam: return "uniform_beam";
    default: return "all";
  }
}

const char* ToString(Rule rule) {
  return rule == Rule::kPositive ? "> 0" : rule == Rule::kNonNegative ? ">= 0" : "";
}

std::optional<size_t> FindParameter(std::string_view path) {
  // Looked up once per parameter per case when a model is built: hashed.
  static const std::unordered_map<std::string_view, size_t> index = [] {
    std::unordered_map<std::string_view, size_t> m;
    const auto& specs = ModelParameters();
    for (size_t i = 0; i < specs.size(); ++i) m.emplace(specs[i].path, i);
    return m;
  }();
  if (auto it = index.find(path); it != index.end()) return it->second;
  return std::nullopt;
}

size_t ParameterIndex(std::string_view path) {
  if (auto i = FindParameter(path)) return *i;
  throw std::logic_error("no model parameter " + std::string(path));
}

std::string ColumnName(const ParameterSpec& spec) {
  std::string name(spec.path);
  for (char& c : name)
    if (c == '.') c = '_';
  return name;
}

}  // namespace studyrun::model
