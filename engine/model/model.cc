#include "engine/model/model.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/model/fe_rotor.h"

namespace studyrun::model {

const char* ToString(RotorType t) {
  switch (t) {
    case RotorType::kJeffcott: return ToString(Applies::kJeffcott);
    case RotorType::kUniformBeam: return ToString(Applies::kUniformBeam);
    default: return ToString(Applies::kFiniteElement);
  }
}
const char* ToString(BeamTheory b) { return b == BeamTheory::kTimoshenko ? "timoshenko" : "euler_bernoulli"; }
const char* ToString(ContactLaw l) { return l == ContactLaw::kLinear ? "linear" : "hunt_crossley"; }
const char* ToString(FrictionDirection d) { return d == FrictionDirection::kSlip ? "slip" : "fixed"; }
const char* ToString(StatorType t) {
  switch (t) {
    case StatorType::kPointMass: return ToString(StatorTypes::kPointMass);
    case StatorType::kRotorOnly: return ToString(StatorTypes::kRotorOnly);
    case StatorType::kNested: return ToString(StatorTypes::kNested);
    default: return ToString(StatorTypes::kModal);
  }
}

Stator PointMassStator(double mass, double stiffness, double damping) {
  Stator s;
  s.mass = mass;
  s.stiffness = stiffness;
  s.damping = damping;
  return s;
}

Stator RotorOnlyStator(double stiffness) {
  Stator s;
  s.type = StatorType::kRotorOnly;
  s.stiffness = stiffness;
  return s;
}

ParameterSet DefaultParameters() {
  ParameterSet values;
  for (const auto& spec : ModelParameters()) values.push_back(spec.fallback);
  return values;
}

namespace {

bool Applicable(const ParameterSpec& spec, const Applies* rotor_type, const StatorTypes* stator_type) {
  return (rotor_type == nullptr || AppliesTo(spec.applies, *rotor_type)) &&
         (stator_type == nullptr || AppliesTo(spec.stators, *stator_type));
}

// Most shaft elements a finite-element rotor may have in all: the modal
// analysis solves the full model densely, O(dofs^3).
constexpr double kMaxElements = 500;

std::string CheckNumber(Rule rule, bool integer, double x) {
  if (!std::isfinite(x)) return fmt::format("must be a finite number, got {}", x);
  if (integer && x != std::floor(x)) return fmt::format("must be a whole number, got {:g}", x);
  if (rule == Rule::kPositive && !(x > 0)) return fmt::format("must be > 0, got {:g}", x);
  if (rule == Rule::kNonNegative && !(x >= 0)) return fmt::format("must be >= 0, got {:g}", x);
  return {};
}
std::string CheckNumber(const ParameterSpec& spec, double x) {
  return CheckNumber(spec.rule, spec.kind == ParameterKind::kInteger, x);
}

}  // namespace

std::string CheckField(const RecordField& field, double x) { return CheckNumber(field.rule, field.integer, x); }

std::string CheckValue(const ParameterSpec& spec, const ParameterValue& v) {
  switch (spec.kind) {
    case ParameterKind::kBoolean: {
      const auto* d = std::get_if<double>(&v);
      if (!d || (*d != 0 && *d != 1)) return "must be true or false";
      return {};
    }
    case ParameterKind::kRecords: {
      const auto* l = std::get_if<std::vector<double>>(&v);
      if (!l || l->size() % spec.fields.size() != 0) return "must be a list of maps";
      const size_t n = spec.fields.size();
      for (size_t i = 0; i < l->size(); ++i)
        if (auto m = CheckField(spec.fields[i % n], (*l)[i]); !m.empty())
          return fmt::format("entry {}: {} {}", i / n + 1, spec.fields[i % n].name, m);
      return {};
    }
    case ParameterKind::kWord: {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) return "must be one of its words, got a number or list";
      for (auto w : spec.words)
        if (w == *s) return {};
      std::string options;
      for (auto w : spec.words) options += (options.empty() ? "" : ", ") + std::string(w);
      return fmt::format("unknown value '{}' (allowed: {})", *s, options);
    }
    case ParameterKind::kReal:
    case ParameterKind::kInteger: {
      const auto* d = std::get_if<double>(&v);
      if (!d) return "must be a number";
      return CheckNumber(spec, *d);
    }
    case ParameterKind::kRealOrList: {
      if (const auto* d = std::get_if<double>(&v)) return CheckNumber(spec, *d);
      const auto* l = std::get_if<std::vector<double>>(&v);
      if (!l) return "must be a number or a list of numbers";
      if (l->empty()) return "must not be an empty list";
      for (double x : *l)
        if (auto m = CheckNumber(spec, x); !m.empty()) return "list element " + m;
      return {};
    }
  }
  return {};
}

namespace {

// Registry indices of the parameters read here, looked up once (the
// registry is keyed by path; a case builds its model from indices).
struct Index {
  size_t contact_clearance = ParameterIndex("contact.clearance");
  size_t contact_damping = ParameterIndex("contact.damping");
  size_t contact_exponent = ParameterIndex("contact.exponent");
  size_t contact_friction = ParameterIndex("contact.friction");
  size_t contact_friction_direction = ParameterIndex("contact.friction_direction");
  size_t contact_law = ParameterIndex("contact.law");
  size_t contact_slip_velocity = ParameterIndex("contact.slip_velocity");
  size_t contact_stiffness = ParameterIndex("contact.stiffness");
  size_t rotor_contact_location = ParameterIndex("rotor.contact_location");
  size_t rotor_damping = ParameterIndex("rotor.damping");
  size_t rotor_damping_ratio = ParameterIndex("rotor.damping_ratio");
  size_t rotor_density = ParameterIndex("rotor.density");
  size_t rotor_diameter = ParameterIndex("rotor.diameter");
  size_t rotor_drive_torque = ParameterIndex("rotor.drive_torque");
  size_t rotor_imbalance = ParameterIndex("rotor.imbalance");
  size_t rotor_imbalance_location = ParameterIndex("rotor.imbalance_location");
  size_t rotor_inner_diameter = ParameterIndex("rotor.inner_diameter");
  size_t rotor_length = ParameterIndex("rotor.length");
  size_t rotor_mass = ParameterIndex("rotor.mass");
  size_t rotor_modes = ParameterIndex("rotor.modes");
  size_t rotor_polar_inertia = ParameterIndex("rotor.polar_inertia");
  size_t rotor_radius = ParameterIndex("rotor.radius");
  size_t rotor_stiffness = ParameterIndex("rotor.stiffness");
  size_t rotor_type = ParameterIndex("rotor.type");
  size_t rotor_youngs_modulus = ParameterIndex("rotor.youngs_modulus");
  size_t stator_damping = ParameterIndex("stator.damping");
  size_t stator_mass = ParameterIndex("stator.mass");
  size_t stator_stiffness = ParameterIndex("stator.stiffness");
  size_t rotor_beam = ParameterIndex("rotor.beam");
  size_t rotor_material_density = ParameterIndex("rotor.material.density");
  size_t rotor_material_youngs_modulus = ParameterIndex("rotor.material.youngs_modulus");
  size_t rotor_material_shear_modulus = ParameterIndex("rotor.material.shear_modulus");
  size_t rotor_material_poisson_ratio = ParameterIndex("rotor.material.poisson_ratio");
  size_t rotor_sections = ParameterIndex("rotor.sections");
  size_t rotor_disks = ParameterIndex("rotor.disks");
  size_t rotor_bearings = ParameterIndex("rotor.bearings");
  size_t rotor_gyroscopic = ParameterIndex("rotor.gyroscopic");
  size_t stator_type = ParameterIndex("stator.type");
  size_t stator_layers = ParameterIndex("stator.layers");
  size_t stator_modes = ParameterIndex("stator.modes");
};
const Index& I() {
  static const Index index;
  return index;
}

double Real(const ParameterSet& v, size_t index) {
  const auto& x = v[index];
  return std::holds_alternative<double>(x) ? std::get<double>(x) : 0.0;
}

}  // namespace

namespace {

// The records of a kRecords value, as rows of its fields.
std::vector<std::vector<double>> Records(const ParameterSet& v, size_t index) {
  std::vector<std::vector<double>> rows;
  const auto* flat = std::get_if<std::vector<double>>(&v[index]);
  const size_t n = ModelParameters()[index].fields.size();
  if (!flat) return rows;
  for (size_t r = 0; r * n < flat->size(); ++r) rows.emplace_back(flat->begin() + r * n, flat->begin() + (r + 1) * n);
  return rows;
}

FiniteElementRotor BuildFiniteElementRotor(const ParameterSet& v) {
  FiniteElementRotor fe;
  fe.beam = std::get<std::string>(v[I().rotor_beam]) == ToString(BeamTheory::kTimoshenko) ? BeamTheory::kTimoshenko
                                                                                      : BeamTheory::kEulerBernoulli;
  fe.density = Real(v, I().rotor_material_density);
  fe.youngs_modulus = Real(v, I().rotor_material_youngs_modulus);
  const auto& g = v[I().rotor_material_shear_modulus];
  fe.shear_modulus = IsSet(g) ? std::get<double>(g) : fe.youngs_modulus / (2 * (1 + Real(v, I().rotor_material_poisson_ratio)));
  for (const auto& r : Records(v, I().rotor_sections)) fe.sections.push_back({r[0], r[1], r[2], static_cast<int>(r[3])});
  for (const auto& r : Records(v, I().rotor_disks)) fe.disks.push_back({r[0], r[1], r[2], r[3]});
  for (const auto& r : Records(v, I().rotor_bearings)) fe.bearings.push_back({r[0], r[1], r[2]});
  fe.modes = static_cast<int>(Real(v, I().rotor_modes));
  const auto& zeta = v[I().rotor_damping_ratio];
  if (const auto* l = std::get_if<std::vector<double>>(&zeta))
    fe.damping_ratio = *l;
  else
    fe.damping_ratio.assign(static_cast<size_t>(std::max(fe.modes, 1)), std::get<double>(zeta));
  fe.gyroscopic = Real(v, I().rotor_gyroscopic) != 0;
  fe.contact_location = Real(v, I().rotor_contact_location);
  const auto& u = v[I().rotor_imbalance_location];
  fe.imbalance_location = IsSet(u) ? std::get<double>(u) : fe.contact_location;
  return fe;
}

Stator BuildStator(const ParameterSet& v) {
  Stator s;
  const std::string& type = std::get<std::string>(v[I().stator_type]);
  for (StatorType t : {StatorType::kPointMass, StatorType::kRotorOnly, StatorType::kNested, StatorType::kModal})
    if (type == ToString(t)) s.type = t;
  s.mass = Real(v, I().stator_mass);
  s.stiffness = Real(v, I().stator_stiffness);
  s.damping = Real(v, I().stator_damping);
  for (const auto& r : Records(v, I().stator_layers)) s.layers.push_back({r[0], r[1], r[2]});
  for (const auto& r : Records(v, I().stator_modes)) s.modes.push_back({r[0], r[1], r[2]});
  return s;
}

// The finite-element rotor's rules between its keys (each key's own kind and
// sign were checked before).
void CheckFiniteElementRotor(const ParameterSet& v, std::vector<ParameterIssue>& issues) {
  const size_t before = issues.size();
  const bool has_g = IsSet(v[I().rotor_material_shear_modulus]), has_nu = IsSet(v[I().rotor_material_poisson_ratio]);
  if (has_g == has_nu)
    issues.push_back({has_g ? I().rotor_material_poisson_ratio : I().rotor_material_shear_modulus,
                      has_g ? "give exactly one of rotor.material.shear_modulus and rotor.material.poisson_ratio, not both"
                            : "is required, or rotor.material.poisson_ratio instead (exactly one of the two)"});
  if (has_nu) {
    const double nu = Real(v, I().rotor_material_poisson_ratio);
    if (!(nu > -1 && nu < 0.5))
      issues.push_back({I().rotor_material_poisson_ratio, fmt::format("must be in (-1, 0.5), got {:g}", nu)});
  }
  const auto sections = Records(v, I().rotor_sections);
  if (sections.empty()) issues.push_back({I().rotor_sections, "must list at least one shaft section"});
  double elements = 0;
  for (size_t s = 0; s < sections.size(); ++s) {
    elements += sections[s][3];
    if (sections[s][2] >= sections[s][1])
      issues.push_back({I().rotor_sections, fmt::format("entry {}: inner_diameter ({:g}) must be < diameter ({:g})", s + 1,
                                                        sections[s][2], sections[s][1])});
  }
  if (elements > kMaxElements)
    issues.push_back({I().rotor_sections, fmt::format("has {:.0f} elements in all, more than {:.0f}", elements, kMaxElements)});
  if (issues.size() > before) return;
  const FiniteElementRotor fe = BuildFiniteElementRotor(v);
  const double length = fe.Length(), tolerance = 1e-9 * length;
  auto on_shaft = [&](double z) { return z >= -tolerance && z <= length + tolerance; };
  auto check_location = [&](size_t key, const char* what, size_t entry, double z) {
    if (!on_shaft(z))
      issues.push_back({key, fmt::format("{}{}: location {:g} m lies outside the shaft, [0, {:g}] m",
                                         what, entry ? fmt::format(" {}", entry) : "", z, length)});
  };
  for (size_t d = 0; d < fe.disks.size(); ++d) check_location(I().rotor_disks, "entry", d + 1, fe.disks[d].location);
  for (size_t b = 0; b < fe.bearings.size(); ++b) check_location(I().rotor_bearings, "entry", b + 1, fe.bearings[b].location);
  if (!on_shaft(fe.contact_location))
    issues.push_back({I().rotor_contact_location,
                      fmt::format("must lie on the shaft, 0 <= b <= {:g} m, got {:g}", length, fe.contact_location)});
  if (!on_shaft(fe.imbalance_location))
    issues.push_back({I().rotor_imbalance_location,
                      fmt::format("must lie on the shaft, 0 <= z <= {:g} m, got {:g}", length, fe.imbalance_location)});
  if (issues.size() > before) return;
  const FeMesh mesh = BuildMesh(fe);
  if (auto rule = CheckSupports(fe, mesh); !rule.empty()) issues.push_back({I().rotor_bearings, rule});
  if (auto rule = CheckModeCount(fe, mesh); !rule.empty()) issues.push_back({I().rotor_modes, rule});
}

// The stator types' rules between and inside their lists.
void CheckStator(const ParameterSet& v, std::vector<ParameterIssue>& issues) {
  const std::string& type = std::get<std::string>(v[I().stator_type]);
  if (type == ToString(StatorType::kNested) && Records(v, I().stator_layers).empty())
    issues.push_back({I().stator_layers, "must list at least one layer"});
  if (type == ToString(StatorType::kModal)) {
    const auto modes = Records(v, I().stator_modes);
    if (modes.empty()) issues.push_back({I().stator_modes, "must list at least one mode"});
    for (size_t j = 0; j < modes.size(); ++j)
      if (modes[j][2] >= 1)
        issues.push_back({I().stator_modes, fmt::format("entry {}: damping_ratio must be < 1 (an underdamped mode), got {:g}",
                                                        j + 1, modes[j][2])});
  }
}

}  // namespace

std::vector<ParameterIssue> ValidateParameters(const ParameterSet& values) {
  std::vector<ParameterIssue> issues;
  const auto& specs = ModelParameters();
  const auto* rotor_type = std::get_if<std::string>(&values[I().rotor_type]);
  const Applies type_bit = rotor_type ? RotorTypeBit(*rotor_type) : Applies::kAll;
  const auto* stator_type = std::get_if<std::string>(&values[I().stator_type]);
  const StatorTypes stator_bit = stator_type ? StatorTypeBit(*stator_type) : StatorTypes::kAll;
  for (size_t i = 0; i < specs.size(); ++i) {
    const auto& spec = specs[i];
    const bool set = IsSet(values[i]);
    if (!Applicable(spec, rotor_type ? &type_bit : nullptr, stator_type ? &stator_bit : nullptr)) {
      if (set && !(values[i] == spec.fallback)) {
        if (rotor_type && !AppliesTo(spec.applies, type_bit))
          issues.push_back({i, fmt::format("applies to rotor type {}, not {}", ToString(spec.applies), *rotor_type)});
        else
          issues.push_back({i, fmt::format("applies to stator type {}, not {}", ToString(spec.stators), *stator_type)});
      }
      continue;
    }
    if (!set) {
      if (!spec.optional) issues.push_back({i, "is required"});
      continue;
    }
    if (auto m = CheckValue(spec, values[i]); !m.empty()) issues.push_back({i, m});
  }
  if (!issues.empty()) return issues;

  // Cross-parameter rules.
  const bool beam = *rotor_type == ToString(RotorType::kUniformBeam);
  const bool fe = *rotor_type == ToString(RotorType::kFiniteElement);
  if (beam) {
    const double length = Real(values, I().rotor_length);
    const double diameter = Real(values, I().rotor_diameter);
    const double inner = Real(values, I().rotor_inner_diameter);
    const double b = Real(values, I().rotor_contact_location);
    if (inner >= diameter)
      issues.push_back({I().rotor_inner_diameter,
                        fmt::format("must be < rotor.diameter ({:g}), got {:g}", diameter, inner)});
    if (!(b > 0 && b < length))
      issues.push_back({I().rotor_contact_location,
                        fmt::format("must lie on the rotor, 0 < b < length ({:g}), got {:g}", length, b)});
    const auto& u = values[I().rotor_imbalance_location];
    if (IsSet(u) && !(std::get<double>(u) < length))
      issues.push_back({I().rotor_imbalance_location,
                        fmt::format("must lie on the rotor, 0 < z < length ({:g}), got {:g}", length, std::get<double>(u))});
  }
  if (fe) CheckFiniteElementRotor(values, issues);
  CheckStator(values, issues);
  if (beam || fe) {
    const double modes = Real(values, I().rotor_modes);
    if (modes > 64) issues.push_back({I().rotor_modes, fmt::format("must be <= 64, got {:g}", modes)});
    const auto& zeta = values[I().rotor_damping_ratio];
    if (const auto* l = std::get_if<std::vector<double>>(&zeta); l && l->size() != static_cast<size_t>(modes))
      issues.push_back({I().rotor_damping_ratio,
                        fmt::format("a list must have one value per mode: rotor.modes = {:g}, list has {}", modes, l->size())});
    auto check_zeta = [&](double z) {
      if (z >= 1)
        issues.push_back({I().rotor_damping_ratio, fmt::format("must be < 1 (underdamped modes), got {:g}", z)});
    };
    if (const auto* d = std::get_if<double>(&zeta)) check_zeta(*d);
    if (const auto* l = std::get_if<std::vector<double>>(&zeta))
      for (double z : *l) check_zeta(z);
  }
  return issues;
}

Model BuildModel(const ParameterSet& values) {
  if (auto issues = ValidateParameters(values); !issues.empty()) {
    const auto& spec = ModelParameters()[issues.front().parameter];
    throw std::invalid_argument(fmt::format("model.{}: {}", spec.path, issues.front().message));
  }
  return BuildValidModel(values);
}

Model BuildValidModel(const ParameterSet& values) {
  auto word = [&](size_t i) -> const std::string& { return std::get<std::string>(values[i]); };
  auto real = [&](size_t i) { return Real(values, i); };
  Model m;
  Rotor& r = m.rotor;
  const std::string& type = word(I().rotor_type);
  r.type = type == ToString(RotorType::kJeffcott)      ? RotorType::kJeffcott
           : type == ToString(RotorType::kUniformBeam) ? RotorType::kUniformBeam
                                                       : RotorType::kFiniteElement;
  r.radius = real(I().rotor_radius);
  r.imbalance = real(I().rotor_imbalance);
  r.polar_inertia = real(I().rotor_polar_inertia);
  r.drive_torque = real(I().rotor_drive_torque);
  if (r.type == RotorType::kJeffcott) {
    r.jeffcott = {real(I().rotor_mass), real(I().rotor_stiffness), real(I().rotor_damping)};
  } else if (r.type == RotorType::kFiniteElement) {
    r.fe = BuildFiniteElementRotor(values);
  } else {
    UniformBeamRotor& b = r.beam;
    b.length = real(I().rotor_length);
    b.diameter = real(I().rotor_diameter);
    b.inner_diameter = real(I().rotor_inner_diameter);
    b.density = real(I().rotor_density);
    b.youngs_modulus = real(I().rotor_youngs_modulus);
    b.modes = static_cast<int>(real(I().rotor_modes));
    const auto& zeta = values[I().rotor_damping_ratio];
    if (const auto* l = std::get_if<std::vector<double>>(&zeta))
      b.damping_ratio = *l;
    else
      b.damping_ratio.assign(static_cast<size_t>(b.modes), std::get<double>(zeta));
    b.contact_location = real(I().rotor_contact_location);
    const auto& u = values[I().rotor_imbalance_location];
    b.imbalance_location = IsSet(u) ? std::get<double>(u) : b.contact_location;
  }
  m.stator = BuildStator(values);
  Contact& c = m.contact;
  c.clearance = real(I().contact_clearance);
  c.friction = real(I().contact_friction);
  c.law = word(I().contact_law) == "linear" ? ContactLaw::kLinear : ContactLaw::kHuntCrossley;
  c.stiffness = real(I().contact_stiffness);
  c.damping = real(I().contact_damping);
  c.exponent = real(I().contact_exponent);
  c.friction_direction = word(I().contact_friction_direction) == "slip" ? FrictionDirection::kSlip : FrictionDirection::kFixed;
  c.slip_velocity = real(I().contact_slip_velocity);
  return m;
}

}  // namespace studyrun::model
