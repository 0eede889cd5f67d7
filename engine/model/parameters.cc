#include "engine/model/parameters.h"

#include <cctype>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <fmt/format.h>

namespace studyrun::model {

const std::vector<ParameterSpec>& ModelParameters() {
  using K = ParameterKind;
  using R = Rule;
  using A = Applies;
  using S = StatorTypes;
  static const std::vector<ParameterSpec> specs = {
      {"rotor.type", K::kWord, R::kAny, A::kAll, "",
       "rotor model: jeffcott (point mass), uniform_beam (pinned-pinned Euler beam) or finite_element (shaft sections, "
       "disks, bearings)",
       {}, false, {"jeffcott", "uniform_beam", "finite_element"}},
      {"rotor.mass", K::kReal, R::kPositive, A::kJeffcott, "kg", "Jeffcott rotor mass m_r", {}},
      {"rotor.stiffness", K::kReal, R::kPositive, A::kJeffcott, "N/m", "Jeffcott rotor stiffness k_r", {}},
      {"rotor.damping", K::kReal, R::kNonNegative, A::kJeffcott, "N s/m", "Jeffcott rotor damping c_r", 0.0},
      {"rotor.length", K::kReal, R::kPositive, A::kUniformBeam, "m", "beam length L", {}},
      {"rotor.diameter", K::kReal, R::kPositive, A::kUniformBeam, "m", "outer diameter", {}},
      {"rotor.inner_diameter", K::kReal, R::kNonNegative, A::kUniformBeam, "m", "inner diameter, 0 = solid", 0.0},
      {"rotor.density", K::kReal, R::kPositive, A::kUniformBeam, "kg/m^3", "density rho", {}},
      {"rotor.youngs_modulus", K::kReal, R::kPositive, A::kUniformBeam, "Pa", "Young's modulus E", {}},
      {"rotor.modes", K::kInteger, R::kPositive, A::kBeams, "", "number n of bending modes kept", {}},
      {"rotor.damping_ratio", K::kRealOrList, R::kNonNegative, A::kBeams, "",
       "modal damping ratio zeta_i: one value for every mode, or a list of n", 0.0},
      {"rotor.contact_location", K::kReal, R::kPositive, A::kBeams, "m", "contact location b, from one end (z = 0), on the rotor", {}},
      {"rotor.radius", K::kReal, R::kPositive, A::kAll, "m", "rotor radius r at the rub", {}},
      {"rotor.imbalance", K::kReal, R::kNonNegative, A::kAll, "kg m", "imbalance m*a (0 = balanced)", 0.0},
      {"rotor.imbalance_location", K::kReal, R::kPositive, A::kBeams, "m",
       "axial location of the imbalance (default: the contact location)", {}, true},
      {"rotor.polar_inertia", K::kReal, R::kNonNegative, A::kAll, "kg m^2",
       "polar moment of inertia for a free spin (0 = speed imposed)", 0.0},
      {"rotor.drive_torque", K::kReal, R::kAny, A::kAll, "N m", "constant motor torque driving the spin (with polar_inertia)", 0.0},
      {"stator.mass", K::kReal, R::kNonNegative, A::kAll, "kg",
       "stator mass m_s (0 = Black's massless stator, Eq. 13: it deflects under normal and friction force)", {}, false, {}, {},
       S::kPointMass},
      {"stator.stiffness", K::kReal, R::kPositive, A::kAll, "N/m", "stator stiffness k_s", {}, false, {}, {}, S::kSprings},
      {"stator.damping", K::kReal, R::kNonNegative, A::kAll, "N s/m", "stator damping c_s", 0.0, false, {}, {},
       S::kPointMass},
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
      // Added after the first release (kFirstReleaseParameters): the finite-element rotor.
      {"rotor.beam", K::kWord, R::kAny, A::kFiniteElement, "",
       "shaft element: timoshenko (Nelson 1980: shear and rotary inertia) or euler_bernoulli", std::string("timoshenko"),
       false, {"timoshenko", "euler_bernoulli"}},
      {"rotor.material.density", K::kReal, R::kPositive, A::kFiniteElement, "kg/m^3", "shaft density rho", {}},
      {"rotor.material.youngs_modulus", K::kReal, R::kPositive, A::kFiniteElement, "Pa", "shaft Young's modulus E", {}},
      {"rotor.material.shear_modulus", K::kReal, R::kPositive, A::kFiniteElement, "Pa",
       "shear modulus G (give exactly one of shear_modulus and poisson_ratio)", {}, true},
      {"rotor.material.poisson_ratio", K::kReal, R::kAny, A::kFiniteElement, "",
       "Poisson ratio nu, -1 < nu < 0.5: G = E / (2 (1 + nu))", {}, true},
      {"rotor.sections", K::kRecords, R::kAny, A::kFiniteElement, "",
       "shaft segments from z = 0, in order: {length, diameter, inner_diameter, elements}", {}, false, {},
       {{"length", R::kPositive, false, "m", "segment length", std::nullopt},
        {"diameter", R::kPositive, false, "m", "outer diameter", std::nullopt},
        {"inner_diameter", R::kNonNegative, false, "m", "inner diameter, 0 = solid", 0.0},
        {"elements", R::kPositive, true, "", "equal shaft elements in the segment", 1.0}}},
      {"rotor.disks", K::kRecords, R::kAny, A::kFiniteElement, "",
       "rigid disks lumped at a node: {location, mass, polar_inertia, diametral_inertia}", std::vector<double>{}, false, {},
       {{"location", R::kNonNegative, false, "m", "axial position z", std::nullopt},
        {"mass", R::kNonNegative, false, "kg", "disk mass", std::nullopt},
        {"polar_inertia", R::kNonNegative, false, "kg m^2", "polar moment of inertia I_p", 0.0},
        {"diametral_inertia", R::kNonNegative, false, "kg m^2", "diametral moment of inertia I_d", 0.0}}},
      {"rotor.bearings", K::kRecords, R::kAny, A::kFiniteElement, "",
       "isotropic spring and damper to ground: {location, stiffness, damping}", {}, false, {},
       {{"location", R::kNonNegative, false, "m", "axial position z", std::nullopt},
        {"stiffness", R::kNonNegative, false, "N/m", "bearing stiffness", std::nullopt},
        {"damping", R::kNonNegative, false, "N s/m", "bearing damping", 0.0}}},
      {"rotor.gyroscopic", K::kBoolean, R::kAny, A::kFiniteElement, "",
       "true: the disks' and shaft's gyroscopic moments at the running speed", 0.0},
      // Added after the finite-element rotor (kFiniteElementParameters): the stator types.
      {"stator.type", K::kWord, R::kAny, A::kAll, "",
       "stator model: point_mass (Black, Eq. 3), rotor_only (Yu et al., Eq. 17: rigid stator, k_s in series with the "
       "contact), nested (Bartha's layers in series) or modal (modes at the contact)",
       std::string("point_mass"), false, {"point_mass", "rotor_only", "nested", "modal"}},
      {"stator.layers", K::kRecords, R::kAny, A::kAll, "",
       "nested stator, from the contact outward: {mass, stiffness, damping}; layer i's spring joins layer i + 1, the "
       "last layer's goes to ground",
       {}, false, {},
       {{"mass", R::kPositive, false, "kg", "layer mass", std::nullopt},
        {"stiffness", R::kPositive, false, "N/m", "spring to the next layer (the last: to ground)", std::nullopt},
        {"damping", R::kNonNegative, false, "N s/m", "damper beside that spring", 0.0}},
       S::kNested},
      {"stator.modes", K::kRecords, R::kAny, A::kAll, "",
       "modal stator, its modes at the contact: {frequency_hz, modal_mass, damping_ratio}", {}, false, {},
       {{"frequency_hz", R::kPositive, false, "Hz", "natural frequency", std::nullopt},
        {"modal_mass", R::kPositive, false, "kg", "modal mass at the contact", std::nullopt},
        {"damping_ratio", R::kNonNegative, false, "", "modal damping ratio, < 1", 0.0}},
       S::kModal},
  };
  return specs;
}

const char* ToString(Applies applies) {
  switch (applies) {
    case Applies::kJeffcott: return "jeffcott";
    case Applies::kUniformBeam: return "uniform_beam";
    case Applies::kFiniteElement: return "finite_element";
    case Applies::kBeams: return "uniform_beam, finite_element";
    default: return "all";
  }
}

const char* ToString(StatorTypes stators) {
  switch (stators) {
    case StatorTypes::kPointMass: return "point_mass";
    case StatorTypes::kRotorOnly: return "rotor_only";
    case StatorTypes::kNested: return "nested";
    case StatorTypes::kModal: return "modal";
    case StatorTypes::kSprings: return "point_mass, rotor_only";
    default: return "all";
  }
}

StatorTypes StatorTypeBit(std::string_view stator_type) {
  for (StatorTypes one : {StatorTypes::kPointMass, StatorTypes::kRotorOnly, StatorTypes::kNested, StatorTypes::kModal})
    if (stator_type == ToString(one)) return one;
  return StatorTypes::kAll;
}

std::string AppliesText(const ParameterSpec& spec) {
  if (spec.stators != StatorTypes::kAll) return ToString(spec.stators);
  return ToString(spec.applies);
}

Applies RotorTypeBit(std::string_view rotor_type) {
  for (Applies one : {Applies::kJeffcott, Applies::kUniformBeam, Applies::kFiniteElement})
    if (rotor_type == ToString(one)) return one;
  return Applies::kAll;
}

std::string ValueText(const ParameterSpec& spec, const ParameterValue& value, bool display) {
  const auto* flat = std::get_if<std::vector<double>>(&value);
  if (spec.kind != ParameterKind::kRecords || !flat) return display ? DisplayText(value) : CanonicalText(value);
  const size_t fields = spec.fields.size();
  std::string out = "[";
  for (size_t r = 0; r * fields < flat->size(); ++r) {
    out += r ? ",{" : "{";
    for (size_t f = 0; f < fields; ++f)
      out += fmt::format(display ? "{}\"{}\":{:g}" : "{}\"{}\":{}", f ? "," : "", spec.fields[f].name, (*flat)[r * fields + f]);
    out += "}";
  }
  return out + "]";
}

std::string UnitSuffix(std::string_view unit) {
  if (unit.empty() || unit == "-" || unit.find(" or ") != std::string_view::npos) return {};
  std::string out = "_";
  for (char c : unit) {
    if (c == '/')
      out += "_per_";
    else if (c == ' ')
      out += '_';
    else if (c != '^')
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

int ParameterSpec::FieldIndex(std::string_view name) const {
  for (size_t f = 0; f < fields.size(); ++f)
    if (fields[f].name == name) return static_cast<int>(f);
  return -1;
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

std::string ColumnName(const ParameterSpec& spec) { return ColumnName(spec.path); }

std::string ColumnName(std::string_view path) {
  std::string name;
  for (char c : path) {
    if (c == ']') continue;
    name += c == '.' || c == '[' ? '_' : c;
  }
  return name;
}

}  // namespace studyrun::model
