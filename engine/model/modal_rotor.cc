#include "engine/model/modal_rotor.h"

#include <cmath>

#include "engine/common/units.h"

namespace studyrun::model {

double SectionArea(const UniformBeamRotor& b) {
  return kPi / 4.0 * (b.diameter * b.diameter - b.inner_diameter * b.inner_diameter);
}

double SectionInertia(const UniformBeamRotor& b) {
  return kPi / 64.0 * (std::pow(b.diameter, 4) - std::pow(b.inner_diameter, 4));
}

ModalRotor MakeModalRotor(const Rotor& rotor) {
  ModalRotor out;
  if (rotor.type == RotorType::kJeffcott) {
    const auto& j = rotor.jeffcott;
    const double phi = 1.0 / std::sqrt(j.mass);
    out.modes.push_back({std::sqrt(j.stiffness / j.mass), phi, phi, j.damping / (2.0 * std::sqrt(j.stiffness * j.mass))});
    return out;
  }
  const auto& b = rotor.beam;
  const double rho_a = b.density * SectionArea(b);
  const double amplitude = std::sqrt(2.0 / (rho_a * b.length));      // Eq. (20)
  const double wave_speed = std::sqrt(b.youngs_modulus * SectionInertia(b) / rho_a);
  for (int i = 1; i <= b.modes; ++i) {
    const double k = i * kPi / b.length;
    out.modes.push_back({wave_speed * k * k, amplitude * std::sin(k * b.contact_location),
                         amplitude * std::sin(k * b.imbalance_location), b.damping_ratio[static_cast<size_t>(i - 1)]});
  }
  return out;
}

}  // namespace studyrun::model
