#pragma once
// Everything computed for one case, as the results sink receives it, and the
// one rule that decides whether a case failed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/analytic/analysis.h"
#include "engine/transient/run_result.h"

namespace studyrun::results {

/// The stored status of a case or a run (the `status` columns).
inline constexpr const char* kStatusDone = "done";
inline constexpr const char* kStatusFailed = "failed";

struct CaseResult {
  int64_t case_id = 0;
  bool seen_before = false;  ///< stored earlier (pending or failed): replace its partial results
  bool failed = false;       ///< the case itself failed (invalid model, an analysis threw)
  std::string error;
  double elapsed_s = 0;
  std::optional<analytic::AnalyticCaseResult> analytic;
  std::vector<transient::TransientRunResult> transient;

  /// A case counts as failed when it, or any of its transient runs, failed.
  bool Failed() const;
  /// Why it failed: its own error, else that of its first failed run; "" when it did not.
  std::string FailureReason() const;
};

}  // namespace studyrun::results
