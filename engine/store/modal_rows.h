#pragma once
// Writes the rows of the modal analysis (whirl modes, mode shapes, critical
// speeds), of the unbalance response (probe readings, bearing loads) and of
// the static deflection under gravity of one case, with statements prepared once per store (schema step 7).
#include <cstdint>

#include "engine/results/case_result.h"
#include "engine/store/sqlite.h"

namespace studyrun::store {

class ModalRowWriter {
 public:
  explicit ModalRowWriter(Database& db);
  /// Removes a case's earlier rows (a case stored before, run again).
  void Clear(int64_t case_id);
  void Write(const results::CaseResult& r);
  /// Clears what an aborted case left bound.
  void Reset();

 private:
  Statement clear_modes_, clear_shapes_, clear_critical_, clear_unbalance_, clear_loads_, clear_static_, clear_static_loads_;
  Statement mode_, shape_, critical_, unbalance_, load_, static_, static_load_;
};

}  // namespace studyrun::store
