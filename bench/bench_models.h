#pragma once
// The paper's simple shaft for the benchmarks.
#include "engine/model/model.h"

namespace studyrun::bench {
inline model::Model SimpleShaft(int modes, double b) {
  model::Model m;
  m.rotor.type = model::RotorType::kUniformBeam;
  m.rotor.beam = {12.04, 0.1778, 0, 7833, 2.068e11, modes, std::vector<double>(static_cast<size_t>(modes), 0.005), b, b};
  m.rotor.radius = 0.0889;
  m.stator = {139, 3.361e6, 216};
  m.contact.clearance = 0.04445;
  m.contact.friction = 0.25;
  return m;
}
}  // namespace studyrun::bench
