#pragma once
// A transient run in the analytic model's words (issue 23): what it did
// (observed_regime) and what the analytic model expects at its speed
// (expected_regime), so that the two compare word for word.
#include <optional>
#include <string>

#include "engine/analytic/analysis.h"
#include "engine/transient/run_result.h"

namespace studyrun::run {

/// A bouncing whip: a partial rub whose contact fraction is at least this...
constexpr double kBouncingWhipContactFraction = 0.1;
/// ... that precesses backward, slipping (slip ratio >= 0.05, as backward_whip),
/// at the coupled frequency: its mean precession or its dominant backward
/// line within this fraction of the pinned rotor-stator frequency.
constexpr double kCoupledFrequencyBand = 0.1;

/// `regime`'s word, except a partial_rub that is a bouncing whip, which is
/// backward_whip (its contact_fraction says it bounces). `pinned_hz`: the
/// analytic model's first +inf -> -inf jump of mu* (sign_change_hz), the
/// coupled rotor-stator frequency whip lives just below; nullopt: none known.
/// A run with several contacts (t.contacts.size() > 1): `regime`'s word (the
/// coupled frequency with every contact pinned is not the one-contact one).
std::string ObservedRegime(const transient::TransientRunResult& t, std::optional<double> pinned_hz);

/// What the analytic model sustains at `speed_rpm` once the rotor rubs, in
/// the observed words, first rule that holds:
///   backward_whirl  the speed lies inside the first whirl band's speeds
///                   (rolling: a touching rotor there rolls, even where a
///                   synchronous rub also exists: tested on Black's Jeffcott
///                   rotor);
///   forward_rub     Black's synchronous full-annular rub (Eqs. 4-7) has a
///                   solution at that speed for the case's imbalance;
///   backward_whip   a whip is predicted and the speed is above its onset
///                   (also where a higher band's speeds reach: the simple
///                   shaft at L/4 whips there);
///   backward_whirl  the speed lies inside another band's speeds;
///   no_contact      else: no steady rub is sustained.
/// It does not say whether a run's start reaches the stator: no_contact
/// observed against backward_whip expected means the start did not.
/// A model with several contacts: "" (NULL), the one-contact answer `a`
/// does not speak for them.
std::string ExpectedRegime(const analytic::AnalyticCaseResult& a, const model::Model& m, const analytic::Receptance& s,
                           double speed_rpm);

}  // namespace studyrun::run
