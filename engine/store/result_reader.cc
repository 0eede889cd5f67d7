#include "engine/store/result_reader.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/store/schema.h"

namespace studyrun::store {

namespace {

bool Has(const std::vector<std::string>& xs, const std::string& x) { return std::find(xs.begin(), xs.end(), x) != xs.end(); }

// A view's name goes into SQL text (a view cannot be a bound parameter):
// only the names the database itself lists as views of case results.
void RequireCaseView(ResultReader& reader, const std::string& view) {
  if (!Has(reader.CaseViews(), view)) throw std::invalid_argument(fmt::format("no view of case results named {}", view));
}

}  // namespace

ResultReader::ResultReader(Database& db) : db_(db) {}

ResultReader::ResultReader(const std::string& path)
    : owned_(std::make_unique<Database>(path, Database::Mode::kReadOnly)), db_(*owned_) {
  CheckStudyrunDatabase(db_, /*allow_empty=*/false);
}

ResultReader::~ResultReader() = default;

int64_t ResultReader::CaseIdOf(const std::string& study, const std::string& hash) {
  Statement s(db_, "SELECT case_id FROM study_cases WHERE study = ? AND hash = ?");
  s.Bind(1, std::string_view(study)).Bind(2, std::string_view(hash));
  return s.Step() ? s.Int(0) : 0;
}

std::vector<std::pair<double, std::string>> ResultReader::TransientRegimes(int64_t case_id) {
  std::vector<std::pair<double, std::string>> out;
  Statement s(db_, "SELECT speed_rpm, regime FROM transient_runs WHERE case_id = ? ORDER BY speed_rpm");
  s.Bind(1, case_id);
  while (s.Step()) out.emplace_back(s.Double(0), s.Text(1));
  return out;
}

std::string ResultReader::AnalyticRegime(int64_t case_id) {
  Statement s(db_, std::string("SELECT ") + kAnalyticRegimeSql +
                       " FROM case_results o WHERE o.case_id = ? AND o.band_count IS NOT NULL");
  s.Bind(1, case_id);
  return s.Step() ? s.Text(0) : "";
}

int64_t ResultReader::BeyondSweepCases(const std::string& study) {
  Statement s(db_,
              "SELECT count(*) FROM analytic a JOIN study_cases c USING (case_id) WHERE c.study = ?"
              " AND a.whip_search = 'beyond_sweep'");
  s.Bind(1, std::string_view(study));
  return s.Step() ? s.Int(0) : 0;
}

std::pair<int64_t, double> ResultReader::BeyondSweepAdvice(const std::string& study) {
  Statement s(db_,
              "SELECT count(*), coalesce(max(a.suggested_max_frequency_hz), 0) FROM analytic a JOIN study_cases c"
              " USING (case_id) WHERE c.study = ? AND a.whip_search = 'beyond_sweep'");
  s.Bind(1, std::string_view(study));
  return s.Step() ? std::pair{s.Int(0), s.Double(1)} : std::pair<int64_t, double>{0, 0};
}

int64_t ResultReader::SeveralAttractorRuns(const std::string& study) {
  Statement s(db_,
              "SELECT count(*) FROM transient t JOIN cases c USING (case_id) WHERE c.study = ? AND"
              " (SELECT count(*) FROM whirl_ranges w WHERE w.case_id = t.case_id"
              "  AND w.low_hz < t.speed_rpm / 60.0 * c.rotor_radius / c.contact_clearance) > 1");
  s.Bind(1, std::string_view(study));
  return s.Step() ? s.Int(0) : 0;
}

ContactCounts ResultReader::TransientContact(const std::string& study) {
  Statement s(db_,
              "SELECT coalesce(sum(t.regime IS NOT 'failed'), 0), coalesce(sum(t.regime NOT IN ('no_contact', 'failed')), 0)"
              " FROM transient t JOIN study_cases c USING (case_id) WHERE c.study = ?");
  s.Bind(1, std::string_view(study));
  ContactCounts out;
  if (s.Step()) out = {s.Int(0), s.Int(1)};
  return out;
}

std::optional<RefinementStatus> ResultReader::Refinement() {
  if (db_.QueryInt("SELECT count(*) FROM sqlite_master WHERE name = 'refinements'") == 0 ||
      db_.QueryInt("SELECT count(*) FROM refinements") == 0)
    return std::nullopt;
  RefinementStatus out;
  out.boundaries = db_.QueryInt("SELECT count(*) FROM regime_boundaries");
  out.open = db_.QueryInt("SELECT count(*) FROM regime_boundaries WHERE within_tolerance = 0");
  out.exhausted = db_.QueryInt("SELECT count(*) FROM refinements WHERE budget_exhausted = 1");
  out.added = db_.QueryInt("SELECT coalesce(sum(runs), 0) FROM refinements");
  return out;
}

std::vector<std::string> ResultReader::StudiesByLatestRun() {
  std::vector<std::string> out;
  Statement s(db_, "SELECT study FROM runs GROUP BY study ORDER BY max(run_id) DESC");
  while (s.Step()) out.push_back(s.Text(0));
  return out;
}

std::optional<StoredStudy> ResultReader::LatestStudy(const std::string& study) {
  Statement s(db_, "SELECT study_text, coalesce(study_file, '') FROM runs WHERE study = ? ORDER BY run_id DESC LIMIT 1");
  s.Bind(1, std::string_view(study));
  if (!s.Step()) return std::nullopt;
  return StoredStudy{s.Text(0), s.Text(1)};
}

std::vector<std::string> ResultReader::CaseViews() {
  std::vector<std::string> out;
  Statement s(db_,
              "SELECT m.name FROM sqlite_master m WHERE m.type = 'view' AND m.name NOT LIKE 'all\\_%' ESCAPE '\\'"
              " AND m.name <> 'current_cases' AND EXISTS "
              "(SELECT 1 FROM pragma_table_info(m.name) p WHERE p.name = 'case_id') ORDER BY m.name");
  while (s.Step()) out.push_back(s.Text(0));
  return out;
}

std::vector<std::string> ResultReader::ViewColumns(const std::string& view) {
  std::vector<std::string> out;
  Statement s(db_, "SELECT name FROM pragma_table_info(?)");
  s.Bind(1, std::string_view(view));
  while (s.Step()) out.push_back(s.Text(0));
  return out;
}

std::vector<double> ResultReader::Speeds(const std::string& view) {
  RequireCaseView(*this, view);
  std::vector<double> out;
  Statement s(db_, fmt::format("SELECT DISTINCT speed_rpm FROM {} ORDER BY speed_rpm", view));
  while (s.Step()) out.push_back(s.Double(0));
  return out;
}

CaseOutputColumn::CaseOutputColumn(ResultReader& reader, const std::string& view, const std::string& column,
                                   std::optional<double> speed_rpm)
    : speed_rpm_(speed_rpm) {
  RequireCaseView(reader, view);
  if (!Has(reader.ViewColumns(view), column)) throw std::invalid_argument(fmt::format("view {} has no column {}", view, column));
  value_ = std::make_unique<Statement>(
      reader.db(), fmt::format("SELECT v.{} FROM {} v JOIN study_cases c ON c.case_id = v.case_id "
                               "WHERE c.study = ? AND c.hash = ?{}",
                               column, view, speed_rpm ? " AND abs(v.speed_rpm - ?) < 1e-9" : ""));
  known_ = std::make_unique<Statement>(reader.db(), "SELECT 1 FROM study_cases WHERE study = ? AND hash = ?");
}

CaseOutputColumn::Value CaseOutputColumn::Read(const std::string& study, const std::string& hash) {
  Value out;
  Statement& value = *value_;
  value.Reset();
  value.Bind(1, std::string_view(study)).Bind(2, std::string_view(hash));
  if (speed_rpm_) value.Bind(3, *speed_rpm_);
  if (value.Step()) {
    const auto kind = value.ColumnKind(0);
    if (kind == Statement::Kind::kText || kind == Statement::Kind::kBlob)
      out.text = value.Text(0);
    else if (kind != Statement::Kind::kNull)
      out.number = value.Double(0);
    out.several = value.Step();
  }
  Statement& known = *known_;
  known.Reset();
  known.Bind(1, std::string_view(study)).Bind(2, std::string_view(hash));
  out.has_case = known.Step();
  return out;
}

}  // namespace studyrun::store
