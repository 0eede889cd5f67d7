#include "engine/model/bearing_coefficients.h"

namespace studyrun::model {

SupportCoefficients Coefficients(const Bearing& b) {
  SupportCoefficients s;
  s.k << b.stiffness + b.kxx, b.kxy, b.kyx, b.stiffness + b.kyy;
  s.c << b.damping + b.cxx, b.cxy, b.cyx, b.damping + b.cyy;
  return s;
}

bool IsIsotropic(const Bearing& b) {
  const SupportCoefficients s = Coefficients(b);
  return s.k(0, 0) == s.k(1, 1) && s.c(0, 0) == s.c(1, 1) && s.k(0, 1) == 0 && s.k(1, 0) == 0 && s.c(0, 1) == 0 &&
         s.c(1, 0) == 0;
}

bool HasIsotropicSupports(const FiniteElementRotor& rotor) {
  for (const auto& b : rotor.bearings)
    if (!IsIsotropic(b)) return false;
  for (const auto& s : rotor.seals)
    if (!IsIsotropic(s)) return false;
  return true;
}

std::string CheckCoefficientForms(const Bearing& b) {
  const bool shorthand = b.stiffness != 0 || b.damping != 0;
  const bool general = b.kxx != 0 || b.kxy != 0 || b.kyx != 0 || b.kyy != 0 || b.cxx != 0 || b.cxy != 0 || b.cyx != 0 ||
                       b.cyy != 0;
  if (shorthand && general)
    return "names both the isotropic shorthand (stiffness, damping) and the eight coefficients (kxx ... cyy): give one "
           "form";
  return {};
}

}  // namespace studyrun::model
