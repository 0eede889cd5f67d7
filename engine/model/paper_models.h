#pragma once
// The reference models of Childs & Bhattacharya (2007), "Simple Shaft Model
// Analysis": a pinned-pinned steel shaft (L = 12.04 m, d = 0.1778 m,
// rho = 7833 kg/m^3, E = 2.068e11 Pa) rubbing a housing (m_s = 139 kg,
// k_s = 3.361e6 N/m, c_s = 216 N s/m) across C_r = 0.04445 m at r = 0.0889 m,
// mu = 0.25; and Black's Jeffcott equivalent (m_r = 1171 kg, k_r = 2.832e5 N/m,
// c_r = 182 N s/m). Used by the tests and the benchmarks.
#include "engine/model/model.h"

namespace studyrun::model {

/// The simple shaft with n modes of damping ratio zeta, contact at b [m].
Model PaperSimpleShaft(int modes, double contact_location, double damping_ratio = 0.005);

/// The same shaft as a finite-element rotor: `elements` equal elements,
/// bearings of 1e12 N/m at both ends (pinned), Poisson ratio 0.3.
Model PaperSimpleShaftFe(int modes, double contact_location, int elements, BeamTheory beam = BeamTheory::kEulerBernoulli,
                         double damping_ratio = 0.005);

/// Black's Jeffcott rotor and point-mass stator with the simple shaft's values.
Model PaperSimpleJeffcott();

}  // namespace studyrun::model
