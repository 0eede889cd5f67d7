#pragma once
// What would make a transient run touch the stator (issue 23): said when no
// run of a study reached contact.
#include <optional>
#include <string>

#include "engine/study/plan.h"

namespace studyrun::run {

/// The imbalance m a [kg m] whose free synchronous response at the contact
/// reaches the clearance at `speed_rpm`: m a = C_r / (|alpha_bu(omega)| omega^2),
/// alpha_bu the rotor's cross receptance from the imbalance plane to the
/// contact (the stator not yet touched). nullopt where the imbalance plane
/// cannot move the contact.
std::optional<double> ImbalanceToTouch(const model::Model& m, double speed_rpm);

/// The note for a study none of whose transient runs reached contact: where
/// its runs started and why they stayed clear, and what would touch (a
/// radial impact, the analytic start, the smallest imbalance that reaches the
/// clearance at the study's speeds for its first case).
std::string NoContactNote(const study::Plan& plan, size_t runs);

}  // namespace studyrun::run
