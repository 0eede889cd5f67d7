#include "engine/model/model.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace studyrun::model {

const char* ToString(RotorType t) { return ToString(t == RotorType::kJeffcott ? Applies::kJeffcott : Applies::kUniformBeam); }
const char* ToString(ContactLaw l) { return l == ContactLaw::kLinear ? "linear" : "hunt_crossley"; }
const char* ToString(FrictionDirection d) { return d == FrictionDirection::kSlip ? "slip" : "fixed"; }

ParameterSet DefaultParameters() {
  ParameterSet values;
  for (const auto& spec : ModelParameters()) values.push_back(spec.fallback);
  return values;
}

namespace {

bool Applicable(const ParameterSpec& spec, const std::string* rotor_type) {
  if (spec.applies == Applies::kAll || rotor_type == nullptr) return true;
  return spec.applies == (*rotor_type == ToString(RotorType::kJeffcott) ? Applies::kJeffcott : Applies::kUniformBeam);
}

std::string CheckNumber(const ParameterSpec& spec, double x) {
  if (!std::isfinite(x)) return fmt::format("must be a finite number, got {}", x);
  if (spec.kind == ParameterKind::kInteger && x != std::floor(x))
    return fmt::format("must be a whole number, got {:g}", x);
  if (spec.rule == Rule::kPositive && !(x > 0)) return fmt::format("must be > 0, got {:g}", x);
  if (spec.rule == Rule::kNonNegative && !(x >= 0)) return fmt::format("must be >= 0, got {:g}", x);
  return {};
}

}  // namespace

std::string CheckValue(const ParameterSpec& spec, const ParameterValue& v) {
  switch (spec.kind) {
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

std::vector<ParameterIssue> ValidateParameters(const ParameterSet& values) {
  std::vector<ParameterIssue> issues;
  const auto& specs = ModelParameters();
  const auto* rotor_type = std::get_if<std::string>(&values[I().rotor_type]);
  for (size_t i = 0; i < specs.size(); ++i) {
    const auto& spec = specs[i];
    const bool set = IsSet(values[i]);
    if (!Applicable(spec, rotor_type)) {
      if (set && !(values[i] == spec.fallback))
        issues.push_back({i, fmt::format("applies to rotor type {}, not {}",
                                         ToString(spec.applies), *rotor_type)});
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
  if (*rotor_type == ToString(RotorType::kUniformBeam)) {
    const double length = Real(values, I().rotor_length);
    const double diameter = Real(values, I().rotor_diameter);
    const double inner = Real(values, I().rotor_inner_diameter);
    const double b = Real(values, I().rotor_contact_location);
    const double modes = Real(values, I().rotor_modes);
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
  r.type = word(I().rotor_type) == ToString(RotorType::kJeffcott) ? RotorType::kJeffcott : RotorType::kUniformBeam;
  r.radius = real(I().rotor_radius);
  r.imbalance = real(I().rotor_imbalance);
  r.polar_inertia = real(I().rotor_polar_inertia);
  r.drive_torque = real(I().rotor_drive_torque);
  if (r.type == RotorType::kJeffcott) {
    r.jeffcott = {real(I().rotor_mass), real(I().rotor_stiffness), real(I().rotor_damping)};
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
  m.stator = {real(I().stator_mass), real(I().stator_stiffness), real(I().stator_damping)};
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
