#pragma once
// Reads a study database for the commands, apart from the writer
// (ResultStore): what refinement reads back (results::StoredResults), the
// notes a run ends with, how a refinement stands (status) and what
// `studyrun sensitivity` reads. The SQL of the commands lives here and in
// ResultStore; the command line holds none of its own.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/results/stored_results.h"
#include "engine/store/sqlite.h"

namespace studyrun::store {

/// Transient runs of a study and how many of them reached the stator.
struct ContactCounts {
  /// runs: those that did not fail (a diverged run is no sign that nothing
  /// touched); contact: regime neither no_contact nor failed
  int64_t runs = 0, contact = 0;
};

/// How a sweep.refine stands: the boundaries of the current plan, those
/// still wider than the tolerance, the cases whose budget ran out, and the
/// runs the refinement added.
struct RefinementStatus {
  int64_t boundaries = 0, open = 0, exhausted = 0, added = 0;
};

/// The study text of a run and the file it was read from ("" if unknown).
struct StoredStudy {
  std::string text, file;
};

class ResultReader final : public results::StoredResults {
 public:
  /// Reads through an open connection (a writer's: it sees what it stored).
  explicit ResultReader(Database& db);
  /// Opens `path` read-only; refuses (StoreError) a database that is not studyrun's.
  explicit ResultReader(const std::string& path);
  ~ResultReader() override;

  int64_t CaseIdOf(const std::string& study, const std::string& hash) override;
  std::vector<std::pair<double, std::string>> TransientRegimes(int64_t case_id) override;
  std::string AnalyticRegime(int64_t case_id) override;

  /// Cases of `study` that found no whip inside the analytic sweep (whip_search = beyond_sweep).
  int64_t BeyondSweepCases(const std::string& study);
  /// Those cases and the largest sweep end they suggest (suggested_max_frequency_hz;
  /// 0 when only cases stored before it was recorded are beyond the sweep).
  std::pair<int64_t, double> BeyondSweepAdvice(const std::string& study);
  /// Transient runs of `study` at a speed where the analytic model has more
  /// than one whirl band starting below the rolling precession omega r / C_r
  /// (so more than one backward orbit a run can settle on).
  int64_t SeveralAttractorRuns(const std::string& study);
  /// The transient runs of `study`'s current cases.
  ContactCounts TransientContact(const std::string& study);
  /// nullopt when the database holds no refinement.
  std::optional<RefinementStatus> Refinement();

  /// The studies of the database, the one of the latest run first.
  std::vector<std::string> StudiesByLatestRun();
  /// The study text of `study`'s latest run.
  std::optional<StoredStudy> LatestStudy(const std::string& study);
  /// The published views of case results: a case_id column, not the all_*
  /// history, not current_cases; by name.
  std::vector<std::string> CaseViews();
  /// Columns of a view or table, in order (none: no such view).
  std::vector<std::string> ViewColumns(const std::string& view);
  /// The distinct speeds of one of CaseViews() with a speed_rpm column.
  std::vector<double> Speeds(const std::string& view);

  Database& db() { return db_; }

 private:
  std::unique_ptr<Database> owned_;
  Database& db_;
};

/// One column of one of the views of case results, read per case by content
/// hash (for a view with a row per speed, at one speed). Prepared once.
class CaseOutputColumn {
 public:
  /// Throws std::invalid_argument unless `view` is one of reader.CaseViews()
  /// and `column` one of its columns.
  CaseOutputColumn(ResultReader& reader, const std::string& view, const std::string& column,
                   std::optional<double> speed_rpm);
  struct Value {
    bool has_case = false;            ///< the study holds a case of that hash
    std::optional<double> number;     ///< the value (none: NULL or no row)
    std::optional<std::string> text;  ///< set when the column holds text instead of a number
    bool several = false;             ///< the view has more than one row for the case (at the speed)
  };
  Value Read(const std::string& study, const std::string& hash);

 private:
  std::optional<double> speed_rpm_;
  std::unique_ptr<Statement> value_, known_;
};

}  // namespace studyrun::store
