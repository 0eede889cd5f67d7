#include "engine/model/paper_models.h"

namespace studyrun::model {

namespace {
Model WithPaperStatorAndContact(Model m) {
  m.rotor.radius = 0.0889;
  m.stator = MakePointMassStator(139, 3.361e6, 216);
  m.contact.clearance = 0.04445;
  m.contact.friction = 0.25;
  return m;
}
}  // namespace

Model PaperSimpleShaft(int modes, double b, double zeta) {
  Model m;
  m.rotor.kind = UniformBeamRotor{12.04, 0.1778, 0, 7833, 2.068e11, modes, std::vector<double>(static_cast<size_t>(modes), zeta), b, b};
  return WithPaperStatorAndContact(m);
}

Model PaperSimpleShaftFe(int modes, double b, int elements, BeamTheory beam, double zeta) {
  Model m;
  FiniteElementRotor& fe = m.rotor.kind.emplace<FiniteElementRotor>();
  fe.beam = beam;
  fe.density = 7833;
  fe.youngs_modulus = 2.068e11;
  fe.shear_modulus = 2.068e11 / (2 * 1.3);  // steel, Poisson ratio 0.3
  fe.sections = {{12.04, 0.1778, 0, elements}};
  fe.bearings = {{0, 1e12, 0}, {12.04, 1e12, 0}};  // pinned ends
  fe.modes = modes;
  fe.damping_ratio.assign(static_cast<size_t>(modes), zeta);
  fe.contact_location = fe.imbalance_location = b;
  return WithPaperStatorAndContact(m);
}

Model PaperSimpleJeffcott() {
  Model m;
  m.rotor.kind = JeffcottRotor{1171, 2.832e5, 182};
  return WithPaperStatorAndContact(m);
}

}  // namespace studyrun::model
