#pragma once
// The whip frequency at a running speed (issue 23, item 7). In rolling the
// rotor spins at omega = Omega C_r / r, and the analytic model puts its
// gyroscopic moments there (receptance.h); in whip it slips and spins at the
// running speed, so for a gyroscopic rotor (an overhung impeller) the whip
// frequency moves with speed: the backward modes soften.
#include <optional>

#include "engine/analytic/analysis.h"

namespace studyrun::analytic {

/// The whip frequency [Hz] with the gyroscopic moments at `speed_rpm`: the
/// Omega at which the whip of the receptance with spin kappa Omega, kappa =
/// omega / Omega, is Omega itself. There the dynamic stiffness
/// Lambda - Omega^2 (I + kappa G) - j Omega D equals the running speed's
/// Lambda - Omega^2 I - omega Omega G - j Omega D, so the edge is a root of the
/// running speed's g = Im S + mu Re S. Solved by secant iteration from the
/// rolling whip `a.whirl.whip_hz`, to 1e-10. A rotor without gyroscopic
/// coupling: the rolling whip itself. nullopt without a whip, or where the
/// iteration loses it (the whip vanishes at that speed).
std::optional<double> WhipAtSpeedHz(const AnalyticCaseResult& a, const AnalyticConfig& config, const model::Model& m,
                                    const model::ModalRotor& rotor, double speed_rpm);

}  // namespace studyrun::analytic
