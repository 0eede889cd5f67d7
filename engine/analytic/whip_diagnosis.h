#pragma once
// What the analytic whip answer means (issue 23): why a case has no whip
// (whip_search and its reason, and the sweep end that would find it when a
// larger one can), and which coupled mode a whip belongs to.
#include <optional>
#include <string>

#include "engine/analytic/receptance.h"
#include "engine/analytic/whirl_bands.h"
#include "engine/model/modal_rotor.h"

namespace studyrun::analytic {

/// found: whip_hz inside the sweep. beyond_sweep: a larger max_frequency_hz
/// finds it (suggested_max_frequency_hz). none: no sweep end can (reason).
enum class WhipSearch { kFound, kBeyondSweep, kNone };
const char* Name(WhipSearch w);

struct WhipSearchVerdict {
  WhipSearch search = WhipSearch::kFound;
  /// none: "below_threshold" (the first +inf -> -inf jump of mu* exists, but
  /// mu is at or below the least mu* under it, friction_threshold: no band
  /// reaches it) or "no_jump" (mu* never jumps from +inf to -inf below every
  /// resonance and pinned frequency of the model: the first Re S < 0 region
  /// runs on past them, so no band can end in a whip); beyond_sweep:
  /// "jump_above_sweep"; found: empty.
  std::string reason;
  std::optional<double> suggested_max_frequency_hz;  ///< beyond_sweep only
};

/// A sweep end above every frequency where S can have a pole, a zero or an
/// amplitude limit: 1.25 times the highest of DerivedMaxFrequencyHz's
/// frequencies and, with a normal compliance c (springs, a Hunt-Crossley
/// fold), each mode's sqrt((k_i + 1/c) / m_i), where |S| = c past its
/// resonance (the rolling orbit's divergence, whirl_bands.h).
double WhipProbeFrequencyHz(const model::ModalRotor& rotor, const model::Stator& stator, const NormalCompliance& normal);

/// The verdict for `w`, the analysis over (0, max_frequency_hz]. Without a
/// whip and without a jump inside the sweep, the analysis is repeated up to
/// WhipProbeFrequencyHz: only when that finds the whip is the verdict
/// beyond_sweep, with 1.25 times the jump it found (3 significant digits,
/// rounded up) as the suggested sweep end.
WhipSearchVerdict JudgeWhipSearch(const Receptance& s, double mu, double max_frequency_hz, const NormalCompliance& normal,
                                  const WhirlAnalysis& w, double probe_hz);

/// Which coupled mode a whip belongs to. The whip lives just below the
/// pinned rotor-stator frequency omega_p (sign_change_hz, where the contact
/// point stands still: S = 0). In that pinned mode each rotor mode i moves
/// with amplitude q_i ~ Phi_i(b) / (omega_i^2 - omega_p^2) per unit contact
/// force; the whip's rotor mode k is the one with the largest |q_i|.
struct WhipMode {
  int k = 0;               ///< 1 = the lowest retained rotor mode
  double mode_hz = 0;      ///< its natural frequency (at rest, undamped)
  double pinned_hz = 0;    ///< its own pinned rotor-stator frequency sqrt((k_k + k_s) / (m_k + m_s)), k_k = omega_k^2 m_k, m_k = 1/Phi_k(b)^2
  double share = 0;        ///< q_k^2 / sum q_i^2: how much of the rotor's motion in the pinned mode is mode k
  /// Empty, or why the answer is fragile (comma-separated):
  /// "stator_near_mode": a natural frequency of the stator within
  /// kCoincidenceBand of mode k's, so the coupled modes veer and whip can
  /// jump between them as a parameter moves; "contact_near_node": the contact
  /// sits near a node of mode k, |Phi_k(b)| sqrt(M) < kNodeAmplitude (M the
  /// rotor's mass; sqrt(2) |sin(k pi b / L)| for a uniform beam).
  std::string coincidence;
};
constexpr double kCoincidenceBand = 0.10;
constexpr double kNodeAmplitude = 0.3;

/// nullopt without a whip (or a rotor whose modes do not reach the contact).
std::optional<WhipMode> IdentifyWhipMode(const model::Model& m, const model::ModalRotor& rotor, const WhirlAnalysis& w);

/// The rotor's mass [kg]: Jeffcott m_r; a beam rho A L; a finite-element
/// rotor its shaft's rho A l summed and its disks.
double RotorMass(const model::Rotor& rotor);

}  // namespace studyrun::analytic
