#pragma once
// Everything computed for one case, as the results sink receives it, and the
// one rule that decides whether a case failed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/analytic/analysis.h"
#include "engine/analytic/contact_families.h"
#include "engine/analytic/modal_analysis.h"
#include "engine/analytic/static_deflection.h"
#include "engine/analytic/unbalance_response.h"
#include "engine/transient/run_result.h"

namespace studyrun::results {

/// The stored status of a case or a run (the `status` columns).
inline constexpr const char* kStatusDone = "done";
inline constexpr const char* kStatusFailed = "failed";

/// One mode the analyses of a case used (the `rotor_modes` view).
struct RotorModeRow {
  double frequency_hz = 0;      ///< undamped, at rest
  double damping_ratio = 0;     ///< D_kk / (2 omega_k)
  double shape_at_contact = 0;  ///< mass-normalised Phi_k(b)
};

struct CaseResult {
  int64_t case_id = 0;
  bool seen_before = false;  ///< stored earlier (pending or failed): replace its partial results
  bool failed = false;       ///< the case itself failed (invalid model, an analysis threw)
  std::string error;
  double elapsed_s = 0;
  std::optional<analytic::AnalyticCaseResult> analytic;
  /// analyses.analytic of a model with several contacts: the rolling families
  /// and the later contacts' single analyses (analytic is contact 1's).
  std::optional<analytic::ContactFamilies> contact_families;
  std::vector<transient::TransientRunResult> transient;
  std::vector<RotorModeRow> rotor_modes;                 ///< every case that built its model
  std::optional<analytic::ModalResult> modal;           ///< analyses.modal
  std::optional<analytic::UnbalanceResult> unbalance;   ///< analyses.unbalance
  std::optional<analytic::StaticResult> statics;        ///< analyses.static

  /// A case counts as failed when it, or any of its transient runs, failed.
  bool Failed() const;
  /// Why it failed: its own error, else that of its first failed run; "" when it did not.
  std::string FailureReason() const;
  /// A transient run of it was stopped by a signal: the case is unfinished,
  /// not a result, and is never stored (it runs again on resume).
  bool Interrupted() const;
};

}  // namespace studyrun::results
