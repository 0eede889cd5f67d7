#pragma once
// Which kind a rotor is, for the analyses of issue 21 (rotor_stations,
// static_deflection, the unbalance pre-flight) and their tests: the one place
// that reads the rotor's kind, so that a change of how the model holds it
// (issue 20's variant, Rotor::As<Kind>()) is one edit here.
#include "engine/model/model.h"

namespace studyrun::model {

inline const JeffcottRotor* AsJeffcott(const Rotor& r) { return r.type == RotorType::kJeffcott ? &r.jeffcott : nullptr; }
inline const UniformBeamRotor* AsUniformBeam(const Rotor& r) {
  return r.type == RotorType::kUniformBeam ? &r.beam : nullptr;
}
inline const FiniteElementRotor* AsFiniteElement(const Rotor& r) {
  return r.type == RotorType::kFiniteElement ? &r.fe : nullptr;
}
inline FiniteElementRotor* AsFiniteElement(Rotor& r) { return r.type == RotorType::kFiniteElement ? &r.fe : nullptr; }

/// Makes the rotor one of that kind, with these fields.
inline void SetKind(Rotor& r, const JeffcottRotor& j) {
  r.type = RotorType::kJeffcott;
  r.jeffcott = j;
}
inline void SetKind(Rotor& r, const FiniteElementRotor& fe) {
  r.type = RotorType::kFiniteElement;
  r.fe = fe;
}

}  // namespace studyrun::model
