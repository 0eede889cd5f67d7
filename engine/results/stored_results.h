#pragma once
// What adaptive refinement (sweep.refine) reads back of the results a run
// stored: the reading half, apart from the writing ResultSink. The SQLite
// store implements it (store::ResultReader).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace studyrun::results {

class StoredResults {
 public:
  virtual ~StoredResults() = default;
  /// The id of a case of `study` by content hash (0: none).
  virtual int64_t CaseIdOf(const std::string& study, const std::string& hash) = 0;
  /// A case's stored transient runs: (speed [rpm], regime), by speed.
  virtual std::vector<std::pair<double, std::string>> TransientRegimes(int64_t case_id) = 0;
  /// The analytic model's regime of a case (a case without speeds):
  /// backward_whip when it predicts whip, backward_whirl when it has bands but
  /// no whip, none when it has no band; "" when the case has no analytic result.
  virtual std::string AnalyticRegime(int64_t case_id) = 0;
};

}  // namespace studyrun::results
