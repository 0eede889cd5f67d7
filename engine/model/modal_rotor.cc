#include "engine/model/modal_rotor.h"

#include <algorithm>
#include <cmath>

#include "engine/common/units.h"
#include "engine/model/fe_rotor.h"

namespace studyrun::model {

double SectionArea(const UniformBeamRotor& b) {
  return kPi / 4.0 * (b.diameter * b.diameter - b.inner_diameter * b.inner_diameter);
}

double SectionInertia(const UniformBeamRotor& b) {
  return kPi / 64.0 * (std::pow(b.diameter, 4) - std::pow(b.inner_diameter, 4));
}

double ModalRotor::Damping(size_t i, size_t j) const {
  const double own = i == j ? 2 * modes[i].damping_ratio * modes[i].natural_frequency : 0.0;
  return own + (damping_coupling.empty() ? 0.0 : damping_coupling[i * modes.size() + j]);
}

namespace {
// Eq. (20); modes beyond the damping-ratio list take its last value.
ModalRotor BeamModes(const UniformBeamRotor& b, int count) {
  ModalRotor out;
  const double rho_a = b.density * SectionArea(b);
  const double amplitude = std::sqrt(2.0 / (rho_a * b.length));      // Eq. (20)
  const double wave_speed = std::sqrt(b.youngs_modulus * SectionInertia(b) / rho_a);
  for (int i = 1; i <= count; ++i) {
    const double k = i * kPi / b.length;
    const size_t zeta = std::min(static_cast<size_t>(i - 1), b.damping_ratio.size() - 1);
    out.modes.push_back({wave_speed * k * k, amplitude * std::sin(k * b.contact_location),
                         amplitude * std::sin(k * b.imbalance_location), b.damping_ratio[zeta]});
  }
  for (double z : b.more_contact_locations) {
    auto& shapes = out.more_contact_shapes.emplace_back();
    for (int i = 1; i <= count; ++i) shapes.push_back(amplitude * std::sin(i * kPi / b.length * z));
  }
  return out;
}
}  // namespace

namespace {
// Eq. (2): the Jeffcott rotor is one mode, phi = 1 / sqrt(m).
ModalRotor Modes(const JeffcottRotor& j, int) {
  ModalRotor out;
  const double phi = 1.0 / std::sqrt(j.mass);
  out.modes.push_back({std::sqrt(j.stiffness / j.mass), phi, phi, j.damping / (2.0 * std::sqrt(j.stiffness * j.mass))});
  return out;
}
// `full`: 0 for the modes the rotor keeps; else the modal analysis' count:
// at least that many modes of a beam, every mode of a finite-element mesh.
ModalRotor Modes(const UniformBeamRotor& b, int full) { return BeamModes(b, std::max(full, b.modes)); }
ModalRotor Modes(const FiniteElementRotor& fe, int full) {
  return ReduceFiniteElementRotor(fe, /*all_modes=*/full > 0);
}
}  // namespace

ModalRotor AtContact(const ModalRotor& rotor, size_t c) {
  ModalRotor out = rotor;
  for (size_t i = 0; i < out.modes.size(); ++i) out.modes[i].shape_at_contact = rotor.ShapeAt(c, i);
  out.more_contact_shapes.clear();
  return out;
}

ModalRotor MakeModalRotor(const Rotor& rotor) {
  return std::visit([](const auto& kind) { return Modes(kind, 0); }, rotor.kind);
}

ModalRotor MakeFullModalRotor(const Rotor& rotor, int modes) {
  return std::visit([&](const auto& kind) { return Modes(kind, std::max(modes, 1)); }, rotor.kind);
}

}  // namespace studyrun::model
