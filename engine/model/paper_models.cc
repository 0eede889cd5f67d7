#include "engine/model/paper_models.h"

namespace studyrun::model {

namespace {
Model WithPaperStatorAndContact(Model m) {
  m.rotor.radius = 0.0889;
  m.stator = {139, 3.361e6, 216};
  m.contact.clearance = 0.04445;
  m.contact.friction = 0.25;
  return m;
}
}  // namespace

Model PaperSimpleShaft(int modes, double b, double zeta) {
  Model m;
  m.rotor.type = RotorType::kUniformBeam;
  m.rotor.beam = {12.04, 0.1778, 0, 7833, 2.068e11, modes, std::vector<double>(static_cast<size_t>(modes), zeta), b, b};
  return WithPaperStatorAndContact(m);
}

Model PaperSimpleJeffcott() {
  Model m;
  m.rotor.type = RotorType::kJeffcott;
  m.rotor.jeffcott = {1171, 2.832e5, 182};
  return WithPaperStatorAndContact(m);
}

}  // namespace studyrun::model
