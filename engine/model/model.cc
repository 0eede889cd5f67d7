#include "engine/model/model.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace studyrun::model {

const char* ToString(RotorType t) { return t == RotorType::kJeffcott ? "jeffcott" : "uniform_beam"; }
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
  return (spec.applies == Applies::kJeffcott) == (*rotor_type == "jeffcott");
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

double Real(const ParameterSet& v, std::string_view path) {
  const auto& x = v[ParameterIndex(path)];
  return std::holds_alternative<double>(x) ? std::get<double>(x) : 0.0;
}

}  // namespace

std::vector<ParameterIssue> ValidateParameters(const ParameterSet& values) {
  std::vector<ParameterIssue> issues;
  const auto& specs = ModelParameters();
  const auto* rotor_type = std::get_if<std::string>(&values[ParameterIndex("rotor.type")]);
  for (size_t i = 0; i < specs.size(); ++i) {
    const auto& spec = specs[i];
    const bool set = IsSet(values[i]);
    if (!Applicable(spec, rotor_type)) {
      if (set && !(values[i] == spec.fallback))
        issues.push_back({i, fmt::format("applies to rotor type {}, not {}",
                                         spec.applies == Applies::kJeffcott ? "jeffcott" : "uniform_beam", *rotor_type)});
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
  if (*rotor_type == "uniform_beam") {
    const double length = Real(values, "rotor.length");
    const double diameter = Real(values, "rotor.diameter");
    const double inner = Real(values, "rotor.inner_diameter");
    const double b = Real(values, "rotor.contact_location");
    const double modes = Real(values, "rotor.modes");
    if (inner >= diameter)
      issues.push_back({ParameterIndex("rotor.inner_diameter"),
                        fmt::format("must be < rotor.diameter ({:g}), got {:g}", diameter, inner)});
    if (!(b > 0 && b < length))
      issues.push_back({ParameterIndex("rotor.contact_location"),
                        fmt::format("must lie on the rotor, 0 < b < length ({:g}), got {:g}", length, b)});
    const auto& u = values[ParameterIndex("rotor.imbalance_location")];
    if (IsSet(u) && !(std::get<double>(u) < length))
      issues.push_back({ParameterIndex("rotor.imbalance_location"),
                        fmt::format("must lie on the rotor, 0 < z < length ({:g}), got {:g}", length, std::get<double>(u))});
    if (modes > 64) issues.push_back({ParameterIndex("rotor.modes"), fmt::format("must be <= 64, got {:g}", modes)});
    const auto& zeta = values[ParameterIndex("rotor.damping_ratio")];
    if (const auto* l = std::get_if<std::vector<double>>(&zeta); l && l->size() != static_cast<size_t>(modes))
      issues.push_back({ParameterIndex("rotor.damping_ratio"),
                        fmt::format("a list must have one value per mode: rotor.modes = {:g}, list has {}", modes, l->size())});
    auto check_zeta = [&](double z) {
      if (z >= 1)
        issues.push_back({ParameterIndex("rotor.damping_ratio"), fmt::format("must be < 1 (underdamped modes), got {:g}", z)});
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
  auto word = [&](std::string_view p) { return std::get<std::string>(values[ParameterIndex(p)]); };
  auto real = [&](std::string_view p) { return Real(values, p); };
  Model m;
  Rotor& r = m.rotor;
  r.type = word("rotor.type") == "jeffcott" ? RotorType::kJeffcott : RotorType::kUniformBeam;
  r.radius = real("rotor.radius");
  r.imbalance = real("rotor.imbalance");
  r.polar_inertia = real("rotor.polar_inertia");
  r.drive_torque = real("rotor.drive_torque");
  if (r.type == RotorType::kJeffcott) {
    r.jeffcott = {real("rotor.mass"), real("rotor.stiffness"), real("rotor.damping")};
  } else {
    UniformBeamRotor& b = r.beam;
    b.length = real("rotor.length");
    b.diameter = real("rotor.diameter");
    b.inner_diameter = real("rotor.inner_diameter");
    b.density = real("rotor.density");
    b.youngs_modulus = real("rotor.youngs_modulus");
    b.modes = static_cast<int>(real("rotor.modes"));
    const auto& zeta = values[ParameterIndex("rotor.damping_ratio")];
    if (const auto* l = std::get_if<std::vector<double>>(&zeta))
      b.damping_ratio = *l;
    else
      b.damping_ratio.assign(static_cast<size_t>(b.modes), std::get<double>(zeta));
    b.contact_location = real("rotor.contact_location");
    const auto& u = values[ParameterIndex("rotor.imbalance_location")];
    b.imbalance_location = IsSet(u) ? std::get<double>(u) : b.contact_location;
  }
  m.stator = {real("stator.mass"), real("stator.stiffness"), real("stator.damping")};
  Contact& c = m.contact;
  c.clearance = real("contact.clearance");
  c.friction = real("contact.friction");
  c.law = word("contact.law") == "linear" ? ContactLaw::kLinear : ContactLaw::kHuntCrossley;
  c.stiffness = real("contact.stiffness");
  c.damping = real("contact.damping");
  c.exponent = real("contact.exponent");
  c.friction_direction = word("contact.friction_direction") == "slip" ? FrictionDirection::kSlip : FrictionDirection::kFixed;
  c.slip_velocity = real("contact.slip_velocity");
  return m;
}

}  // namespace studyrun::model
