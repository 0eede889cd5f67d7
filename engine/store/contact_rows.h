#pragma once
// Writes the rows of the analytic analysis of several contacts (schema step
// 8: contact_family_rows, contact_band_rows, contact_rolling_rows,
// contact_receptance_points, contact_curve_points behind the views
// contact_families, contact_bands, contact_whip, contact_rolling,
// contact_receptance, contact_friction_curve),
// with statements prepared once per store.
#include <cstdint>

#include "engine/results/case_result.h"
#include "engine/store/sqlite.h"

namespace studyrun::store {

class ContactRowWriter {
 public:
  explicit ContactRowWriter(Database& db);
  /// Removes a case's earlier rows (a case stored before, run again, or failed).
  void Clear(int64_t case_id);
  void Write(const results::CaseResult& r);
  /// Clears what an aborted case left bound.
  void Reset();

 private:
  Statement clear_families_, clear_bands_, clear_rolling_, clear_receptance_, clear_curve_;
  Statement family_, band_, rolling_, receptance_, curve_;
};

}  // namespace studyrun::store
