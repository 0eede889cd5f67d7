#pragma once
// How far Black's circular orbit is to be trusted on anisotropic or
// cross-coupled supports (issue 22, `anisotropy_coupling`). A rolling contact
// force F e^{-j Omega t} moves the contact gap (rotor less stator; the
// stator is isotropic) as
//   e = S F e^{-j Omega t} + a_fb conj(F) e^{j Omega t},  S = a_b + beta,
// a backward circle of radius |S F| (the clearance, in rolling) and a forward
// one of |a_fb F|: the orbit's ellipticity is |a_fb| / |S|, 0 for isotropic
// supports, where the analytic answer is exact. The indicator is its largest
// value inside the whirl bands (sampled), or, when there is no band, over the
// whole sweep (0, max_frequency_hz].
#include <optional>

#include "engine/analytic/receptance.h"
#include "engine/analytic/whirl_bands.h"

namespace studyrun::analytic {

/// The indicator above; nullopt for isotropic supports (Receptance::Anisotropic false).
std::optional<double> AnisotropyCoupling(const Receptance& s, const WhirlAnalysis& whirl, double max_frequency_hz);

/// |a_fb| / |S| at backward precession Omega [rad/s].
double GapEllipticity(const Receptance& s, double omega);

}  // namespace studyrun::analytic
