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
  return out;
}
}  // namespace

ModalRotor MakeModalRotor(const Rotor& rotor) {
  if (rotor.type == RotorType::kFiniteElement) return ReduceFiniteElementRotor(rotor.fe);
  if (rotor.type == RotorType::kUniformBeam) return BeamModes(rotor.beam, rotor.beam.modes);
  ModalRotor out;
  if (rotor.type == RotorType::kJeffcott) {
    const auto& j = rotor.jeffcott;
    const double phi = 1.0 / std::sqrt(j.mass);
    out.modes.push_back({std::sqrt(j.stiffness / j.mass), phi, phi, j.damping / (2.0 * std::sqrt(j.stiffness * j.mass))});
  }
  return out;
}

ModalRotor MakeFullModalRotor(const Rotor& rotor, int modes) {
  if (rotor.type == RotorType::kFiniteElement) return ReduceFiniteElementRotor(rotor.fe, /*all_modes=*/true);
  if (rotor.type == RotorType::kUniformBeam) return BeamModes(rotor.beam, std::max(modes, rotor.beam.modes));
  return MakeModalRotor(rotor);
}


}  // namespace studyrun::model
