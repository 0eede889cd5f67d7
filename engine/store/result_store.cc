#include "engine/store/result_store.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <optional>
#include <unordered_map>

#include <fmt/format.h>

#include "engine/store/contact_rows.h"
#include "engine/store/modal_rows.h"
#include "engine/store/rotor_mode_rows.h"
#include "engine/store/schema.h"
#include "engine/common/sha256.h"
#include "engine/common/version.h"

namespace studyrun::store {

namespace {

// Schema step 2's index, as it defines it.
constexpr const char* kHashIndexSql = "CREATE UNIQUE INDEX IF NOT EXISTS study_cases_by_hash ON study_cases (study, hash)";

std::string UtcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::string HostName() {
  char buffer[256] = {};
  gethostname(buffer, sizeof buffer - 1);
  return buffer;
}

void BindValue(Statement& s, int index, const model::ParameterSpec& spec, const model::ParameterValue& v) {
  if (const auto* d = std::get_if<double>(&v)) {
    if (spec.kind == model::ParameterKind::kBoolean)
      s.Bind(index, static_cast<int64_t>(*d));
    else
      s.Bind(index, *d);
  } else if (const auto* w = std::get_if<std::string>(&v)) {
    s.Bind(index, std::string_view(*w));
  } else if (std::holds_alternative<std::vector<double>>(v)) {
    s.Bind(index, std::string_view(model::ValueText(spec, v)));
  } else {
    s.BindNull(index);
  }
}

void BindOptional(Statement& s, int index, const std::optional<double>& v) {
  if (v)
    s.Bind(index, *v);
  else
    s.BindNull(index);
}

void BindText(Statement& s, int index, const std::string& v) {
  if (v.empty())
    s.BindNull(index);
  else
    s.Bind(index, std::string_view(v));
}

// What the analytic answer means (issue 23): columns first..first+10 of case_results.
void BindAnswers(Statement& s, int first, const analytic::AnalyticCaseResult& a) {
  const auto& v = a.whip_search;
  s.Bind(first, std::string_view(analytic::Name(v.search)));
  BindText(s, first + 1, v.reason);
  BindOptional(s, first + 2, v.suggested_max_frequency_hz);
  BindOptional(s, first + 3, a.whirl.any_band_friction_threshold);
  BindOptional(s, first + 4, a.whirl.any_band_friction_threshold_hz);
  if (const auto& m = a.whip_mode) {
    s.Bind(first + 5, static_cast<int64_t>(m->k)).Bind(first + 6, m->mode_hz).Bind(first + 7, m->pinned_hz);
    s.Bind(first + 8, m->share).Bind(first + 9, static_cast<int64_t>(m->coincidence.empty() ? 0 : 1));
    BindText(s, first + 10, m->coincidence);
  } else {
    for (int i = 5; i <= 10; ++i) s.BindNull(first + i);
  }
}

}  // namespace

// The exclusive writer's lock: flock(2) on the database file itself, taken
// before SQLite opens it and released after SQLite has closed it (flock locks
// are independent of SQLite's POSIX locks, and the descriptor stays open for
// the connection's whole life, so closing it never drops SQLite's locks).
int LockDatabaseFile(const std::string& path) {
  CheckDatabasePath(path);
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw StoreError(fmt::format("{}: cannot open the database for writing: {}", path, std::strerror(errno)));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    close(fd);
    if (error == EWOULDBLOCK)
      throw StoreError(fmt::format("{}: another studyrun run is writing this database; wait for it to finish "
                                   "(running again then resumes), or give another --db",
                                   path));
    throw StoreError(fmt::format("{}: cannot lock the database: {}", path, std::strerror(error)));
  }
  return fd;
}


// Every statement of the writer, prepared once per store.
struct ResultStore::Statements {
  explicit Statements(Database& db)
      : outcome(db,
                "INSERT OR REPLACE INTO case_results (case_id, status, error, run_id, elapsed_s, max_frequency_hz, band_count,"
                " whip_hz, onset_rpm, sign_change_hz, friction_threshold, friction_threshold_hz, whip_search, whip_search_reason,"
                " suggested_max_frequency_hz, any_band_friction_threshold, any_band_friction_threshold_hz, whip_mode_k,"
                " whip_mode_hz, whip_mode_pinned_hz, whip_mode_share, coincidence, coincidence_reason, anisotropy_coupling)"
                " VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)"),
        clear_bands(db, "DELETE FROM whirl_bands WHERE case_id = ?"),
        clear_curve(db, "DELETE FROM friction_curve_points WHERE case_id = ?"),
        clear_sync(db, "DELETE FROM synchronous_points WHERE case_id = ?"),
        clear_transient(db, "DELETE FROM transient_runs WHERE case_id = ?"),
        clear_series(db, "DELETE FROM series_points WHERE case_id = ?"),
        clear_track(db, "DELETE FROM track_points WHERE case_id = ?"),
        clear_whip_speeds(db, "DELETE FROM whip_speed_points WHERE case_id = ?"),
        clear_contacts(db, "DELETE FROM transient_contact_runs WHERE case_id = ?"),
        whip_speed(db, "INSERT INTO whip_speed_points (case_id, speed_rpm, whip_hz) VALUES (?,?,?)"),
        case_setting(db, "INSERT INTO case_settings (case_id, column_name, value) VALUES (?,?,?)"),
        track(db,
              "INSERT INTO track_points (case_id, speed_rpm, i, t_s, running_speed_rpm, precession_hz, contact_fraction,"
              " mean_normal_force_n) VALUES (?,?,?,?,?,?,?,?)"),
        band(db, "INSERT INTO whirl_bands (case_id, k, low_hz, high_hz, low_rpm, high_rpm, clipped) VALUES (?,?,?,?,?,?,?)"),
        curve(db,
              "INSERT INTO friction_curve_points (case_id, i, frequency_hz, mu_required, re_s_m_per_n, im_s_m_per_n)"
              " VALUES (?,?,?,?,?,?)"),
        sync(db, "INSERT INTO synchronous_points (case_id, speed_rpm, branch, normal_force_n, phase_rad) VALUES (?,?,?,?,?)"),
        transient(db,
                  "INSERT INTO transient_runs (case_id, speed_rpm, status, error, precession_hz, regime, slip_ratio,"
                  " contact_fraction, mean_eccentricity, peak_normal_force_n, mean_normal_force_n, spectrum_forward_hz,"
                  " spectrum_backward_hz, dominant_hz, end_speed_rpm, steps, rejected_steps, wall_s, observed_regime,"
                  " expected_regime) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)"),
        contact(db,
                "INSERT INTO transient_contact_runs (case_id, speed_rpm, contact, precession_hz, regime, contact_fraction,"
                " mean_normal_force_n, peak_normal_force_n, slip_ratio, mean_eccentricity) VALUES (?,?,?,?,?,?,?,?,?,?)"),
        series(db,
               "INSERT INTO series_points (case_id, speed_rpm, i, t_s, rotor_x_m, rotor_y_m, stator_x_m, stator_y_m,"
               " normal_force_n, slip_velocity_m_per_s, running_speed_rpm) VALUES (?,?,?,?,?,?,?,?,?,?,?)"),
        find_case(db,
                  "SELECT c.case_id, o.status, r.engine_version, r.git_revision FROM study_cases c"
                  " LEFT JOIN case_results o ON o.case_id = c.case_id LEFT JOIN runs r ON r.run_id = o.run_id"
                  " WHERE c.study = ? AND c.hash = ?"),
        insert_case(db, InsertCaseSql()),
        modal_rows(db),
        rotor_modes(db),
        contact_rows(db) {}

  static std::string InsertCaseSql() {
    std::string columns = "case_id, study, hash, plan_index, planned_by", marks = "?,?,?,?,?";
    for (const auto& spec : model::ModelParameters()) {
      columns += ", " + model::ColumnName(spec);
      marks += ",?";
    }
    return fmt::format("INSERT INTO study_cases ({}) VALUES ({})", columns, marks);
  }

  Statement outcome, clear_bands, clear_curve, clear_sync, clear_transient, clear_series, clear_track;
  Statement clear_whip_speeds, clear_contacts, whip_speed, case_setting;
  Statement track, band, curve, sync, transient, contact, series, find_case, insert_case;
  ModalRowWriter modal_rows;  // modes, shapes, critical speeds, unbalance response
  RotorModeWriter rotor_modes;  // the modes the analyses used, each distinct list once
  ContactRowWriter contact_rows;  // several contacts' families, their bands, simultaneous rolling
};

ResultStore::ResultStore(const std::string& path) : ResultStore(path, "", true) {}

ResultStore::ResultStore(const std::string& path, const std::string& study, bool add_study)
    : lock_fd_(LockDatabaseFile(path)) {
  try {
    db_ = std::make_unique<Database>(path, Database::Mode::kReadWriteCreate);
    CheckStudyrunDatabase(*db_, /*allow_empty=*/true);
    if (!add_study && db_->QueryInt("SELECT count(*) FROM sqlite_master WHERE name = 'study_cases'") > 0) {
      std::vector<std::string> held;
      Statement s(*db_, "SELECT DISTINCT study FROM study_cases ORDER BY study");
      while (s.Step()) held.push_back(s.Text(0));
      if (!held.empty() && std::find(held.begin(), held.end(), study) == held.end())
        throw OtherStudyError(fmt::format("{} holds the study {} and this file is study {}: give it its own database "
                                          "(--db {}.db), or --add-study to keep both in this one",
                                          path, fmt::join(held, ", "), study, study));
    }
    db_->PrepareForWriting();
    EnsureSchema(*db_);
    WriteRegistries(*db_);
    db_->Exec(kHashIndexSql);  // a run killed while it was deferred left none
    statements_ = std::make_unique<Statements>(*db_);
  } catch (...) {
    statements_.reset();
    db_.reset();
    close(lock_fd_);
    throw;
  }
}

ResultStore::~ResultStore() {
  if (hash_index_deferred_) {
    try {
      RestoreHashIndex();
    } catch (const StoreError&) {
      // Built at the next open of the database instead.
    }
  }
  statements_.reset();
  db_.reset();  // SQLite closes (and drops its locks) before the flock goes
  close(lock_fd_);
}

int64_t ResultStore::BeginRun(const results::RunInfo& run) {
  // Each run registers its plan afresh (a refinement runs several plans on one store).
  study_checked_ = false;
  study_rows_ = 0;
  matched_ = 0;
  scanned_case_id_ = 0;
  AddRecordAxes(*db_, run.axis_paths);
  AddSettingAxes(*db_, run.setting_paths);
  setting_columns_.clear();
  for (const auto& path : run.setting_paths) setting_columns_.push_back(model::ColumnName(path));
  study_hash_ = Sha256Hex(run.text);
  Statement s(*db_,
              "INSERT INTO runs (study, study_file, study_text, study_hash, engine_version, git_revision, model_version,"
              " started_at, jobs, host, cases_planned, shard_index, shard_count) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)");
  s.Bind(1, std::string_view(run.study)).Bind(2, std::string_view(run.file)).Bind(3, std::string_view(run.text));
  s.Bind(4, std::string_view(Sha256Hex(run.text))).Bind(5, std::string_view(EngineVersion()));
  s.Bind(6, std::string_view(GitRevision())).Bind(7, std::string_view(kModelVersion));
  s.Bind(8, std::string_view(UtcNow())).Bind(9, run.jobs).Bind(10, std::string_view(HostName()));
  s.Bind(11, static_cast<int64_t>(run.cases_planned));
  if (run.shard_count > 1) {  // a whole-plan run leaves both NULL
    s.Bind(12, static_cast<int64_t>(run.shard_index + 1)).Bind(13, static_cast<int64_t>(run.shard_count));
  }
  s.Run();
  return db_->LastInsertRowId();
}

void ResultStore::Register(const std::string& study, const std::vector<results::PlannedCase>& cases,
                           const results::CaseValues& values_of, int64_t run_id, std::vector<results::PendingCase>& pending,
                           size_t& already_done) {
  Transaction txn(*db_);
  if (!study_checked_) {
    Statement count(*db_, "SELECT count(*) FROM study_cases WHERE study = ?");
    count.Bind(1, std::string_view(study));
    study_rows_ = count.Step() ? count.Int(0) : 0;
    count.Reset();  // a statement under way locks the schema
    study_checked_ = true;
    // A study new to the database registers without a look-up: its hash
    // index waits for the end of the run. Any other needs it for its look-ups.
    if (study_rows_ == 0)
      DeferHashIndex();
    else
      RestoreHashIndex();
  }
  // The study's stored rows, read in case-id order one slice at a time: for a
  // study registered by this same plan (the usual resume) they come in plan
  // order, so a case is found by its plan index without a look-up in the
  // (random) hash index. Every match is checked on the hash, and a case not
  // found that way is looked up by hash; once every stored row has been
  // matched, the remaining cases are new without any look-up.
  struct Stored {
    std::string hash;
    int64_t case_id;
    bool done;
    bool final_failure;  // failed under this very engine build: rerunning would fail again
  };
  // A failure is final when the run that recorded it had this engine version
  // and git revision (the same code, the same hash: the same failure).
  auto final_failure = [&](const std::string& status, const std::string& version, const std::string& revision) {
    return !retry_failed_ && status == results::kStatusFailed && version == EngineVersion() && revision == GitRevision();
  };
  std::unordered_map<size_t, Stored> window;
  if (matched_ < study_rows_) {
    Statement rows(*db_,
                   "SELECT c.case_id, c.plan_index, c.hash, o.status, r.engine_version, r.git_revision FROM study_cases c"
                   " LEFT JOIN case_results o ON o.case_id = c.case_id LEFT JOIN runs r ON r.run_id = o.run_id"
                   " WHERE c.case_id > ? AND +c.study = ? ORDER BY c.case_id LIMIT ?");
    rows.Bind(1, scanned_case_id_).Bind(2, std::string_view(study)).Bind(3, static_cast<int64_t>(cases.size()));
    while (rows.Step()) {
      scanned_case_id_ = rows.Int(0);
      const std::string status = rows.Text(3);
      window.emplace(static_cast<size_t>(rows.Int(1)),
                     Stored{rows.Text(2), rows.Int(0), status == results::kStatusDone,
                            final_failure(status, rows.Text(4), rows.Text(5))});
    }
  }
  int64_t next_id = db_->QueryInt("SELECT coalesce(max(case_id), 0) + 1 FROM study_cases");
  const auto& specs = model::ModelParameters();
  auto& find = statements_->find_case;
  auto& insert = statements_->insert_case;
  std::vector<int64_t> planned;  // the case ids of this slice, for the current plan's ranges
  planned.reserve(cases.size());
  for (const auto& c : cases) {
    if (matched_ < study_rows_) {
      std::optional<Stored> stored;
      if (auto it = window.find(c.plan_index); it != window.end() && it->second.hash == c.hash) {
        stored = std::move(it->second);
      } else {
        find.Bind(1, std::string_view(study)).Bind(2, std::string_view(c.hash));
        if (find.Step())
          stored = Stored{c.hash, find.Int(0), find.Text(1) == results::kStatusDone,
                          final_failure(find.Text(1), find.Text(2), find.Text(3))};
        find.Reset();
      }
      if (stored) {
        ++matched_;
        planned.push_back(stored->case_id);
        if (stored->done) {
          ++already_done;
        } else if (stored->final_failure) {
          ++already_done;  // not run again: counted with the cases this run skips
          ++final_failures_;
        } else
          pending.push_back({c.plan_index, stored->case_id, true});
        continue;
      }
    }
    const int64_t id = next_id++;
    planned.push_back(id);
    insert.Bind(1, id).Bind(2, std::string_view(study)).Bind(3, std::string_view(c.hash));
    insert.Bind(4, static_cast<int64_t>(c.plan_index)).Bind(5, run_id);
    const model::CaseValues values = values_of(c.plan_index);
    for (size_t p = 0; p < specs.size(); ++p)
      if (model::IsSet(values.model[p])) BindValue(insert, static_cast<int>(p) + 6, specs[p], values.model[p]);  // unbound = NULL
    insert.Run();
    auto& setting = statements_->case_setting;
    for (size_t k = 0; k < setting_columns_.size(); ++k)  // a swept setting's value
      setting.Bind(1, id).Bind(2, std::string_view(setting_columns_[k])).Bind(3, values.settings[k]).Run();
    pending.push_back({c.plan_index, id, false});
  }
  std::sort(planned.begin(), planned.end());
  AddPlanRanges(*db_, study_hash_, CompressIds(planned));
  txn.Commit();
}

void ResultStore::WriteCase(const results::CaseResult& r, int64_t run_id) {
  Statements& st = *statements_;
  if (r.seen_before) {
    for (Statement* clear : {&st.clear_bands, &st.clear_curve, &st.clear_sync, &st.clear_transient, &st.clear_series,
                             &st.clear_track, &st.clear_whip_speeds, &st.clear_contacts})
      clear->Bind(1, r.case_id).Run();
    st.modal_rows.Clear(r.case_id);
    st.rotor_modes.Clear(r.case_id);
    st.contact_rows.Clear(r.case_id);
  }
  auto& outcome = st.outcome;
  if (r.analytic) {
    const auto& a = *r.analytic;
    const auto& w = a.whirl;
    outcome.Bind(6, a.max_frequency_hz).Bind(7, static_cast<int64_t>(w.bands.size()));
    BindOptional(outcome, 8, w.whip_hz);
    BindOptional(outcome, 9, a.onset_rpm);
    BindOptional(outcome, 10, w.sign_change_hz);
    BindOptional(outcome, 11, w.friction_threshold);
    BindOptional(outcome, 12, w.friction_threshold_hz);
    BindAnswers(outcome, 13, a);
    BindOptional(outcome, 24, a.anisotropy_coupling);  // issue 22: NULL for isotropic supports
    for (size_t k = 0; k < w.bands.size(); ++k) {
      const auto& b = w.bands[k];
      st.band.Bind(1, r.case_id).Bind(2, static_cast<int64_t>(k + 1)).Bind(3, b.low_hz).Bind(4, b.high_hz);
      st.band.Bind(5, a.band_rpm[k].first).Bind(6, a.band_rpm[k].second).Bind(7, b.clipped ? 1 : 0);
      st.band.Run();
    }
    int i = 0;
    for (const auto& p : a.curve) {
      st.curve.Bind(1, r.case_id).Bind(2, ++i).Bind(3, p.frequency_hz);
      BindOptional(st.curve, 4, std::isfinite(p.mu_required) ? std::optional(p.mu_required) : std::nullopt);
      st.curve.Bind(5, p.re_s).Bind(6, p.im_s).Run();
    }
    for (const auto& [rpm, hz] : a.whip_at_speed) {
      st.whip_speed.Bind(1, r.case_id).Bind(2, rpm);
      BindOptional(st.whip_speed, 3, hz);
      st.whip_speed.Run();
    }
    for (const auto& p : a.synchronous) {
      st.sync.Bind(1, r.case_id).Bind(2, p.speed_rpm).Bind(3, p.branch);
      BindOptional(st.sync, 4, p.branch > 0 ? std::optional(p.normal_force_n) : std::nullopt);
      BindOptional(st.sync, 5, p.branch > 0 ? std::optional(p.phase_rad) : std::nullopt);
      st.sync.Run();
    }
  }
  st.rotor_modes.Write(r.case_id, r.rotor_modes);
  st.modal_rows.Write(r);
  st.contact_rows.Write(r);
  for (const auto& t : r.transient) WriteTransientRun(r.case_id, t);
  const bool failed = r.Failed();  // the one failure rule (results::CaseResult)
  outcome.Bind(1, r.case_id).Bind(2, std::string_view(failed ? results::kStatusFailed : results::kStatusDone));  // analytic columns bound above
  if (failed)
    outcome.Bind(3, std::string_view(r.FailureReason()));
  else
    outcome.BindNull(3);
  outcome.Bind(4, run_id).Bind(5, r.elapsed_s).Run();
}

void ResultStore::WriteTransientRun(int64_t case_id, const transient::TransientRunResult& t) {
  Statements& st = *statements_;
  auto& transient = st.transient;
  transient.Bind(1, case_id).Bind(2, t.speed_rpm).Bind(3, std::string_view(t.failed ? results::kStatusFailed : results::kStatusDone));
  transient.Bind(6, std::string_view(transient::Name(t.regime)));
  if (t.failed) {
    // What a failed run did not compute stays NULL (columns 5, 7-15).
    transient.Bind(4, std::string_view(t.error));
  } else {
    transient.BindNull(4);
    // NaN marks a quantity a run does not define (no contact): NULL.
    BindOptional(transient, 5, std::isnan(t.precession_hz) ? std::nullopt : std::optional(t.precession_hz));
    BindOptional(transient, 7, std::isnan(t.slip_ratio) ? std::nullopt : std::optional(t.slip_ratio));
    transient.Bind(8, t.contact_fraction);
    transient.Bind(9, t.mean_eccentricity).Bind(10, t.peak_normal_force_n).Bind(11, t.mean_normal_force_n);
    transient.Bind(12, t.spectrum_forward_hz).Bind(13, t.spectrum_backward_hz).Bind(14, t.dominant_hz);
    transient.Bind(15, t.end_speed_rpm);
  }
  transient.Bind(16, static_cast<int64_t>(t.steps)).Bind(17, static_cast<int64_t>(t.rejected_steps));
  transient.Bind(18, t.wall_s);
  // The analytic model's words for what the run did and what it expects (run/ fills them; empty: NULL).
  BindText(transient, 19, t.observed_regime);
  BindText(transient, 20, t.expected_regime);
  transient.Run();
  // Every contact of a completed run (transient_contacts), contact 1 first.
  for (size_t k = 0; k < t.contacts.size() && !t.failed; ++k) {
    const auto& c = t.contacts[k];
    auto& row = st.contact;
    row.Bind(1, case_id).Bind(2, t.speed_rpm).Bind(3, static_cast<int64_t>(k + 1));
    BindOptional(row, 4, std::isnan(c.precession_hz) ? std::nullopt : std::optional(c.precession_hz));
    row.Bind(5, std::string_view(transient::Name(c.regime))).Bind(6, c.contact_fraction);
    row.Bind(7, c.mean_normal_force_n).Bind(8, c.peak_normal_force_n);
    BindOptional(row, 9, std::isnan(c.slip_ratio) ? std::nullopt : std::optional(c.slip_ratio));
    row.Bind(10, c.mean_eccentricity).Run();
  }
  int i = 0;
  for (const auto& p : t.series) {
    st.series.Bind(1, case_id).Bind(2, t.speed_rpm).Bind(3, ++i).Bind(4, p.t_s).Bind(5, p.rotor_x).Bind(6, p.rotor_y);
    st.series.Bind(7, p.stator_x).Bind(8, p.stator_y).Bind(9, p.normal_force).Bind(10, p.slip_velocity).Bind(11, p.speed_rpm);
    st.series.Run();
  }
  int j = 0;
  for (const auto& p : t.track) {
    st.track.Bind(1, case_id).Bind(2, t.speed_rpm).Bind(3, ++j).Bind(4, p.t_s).Bind(5, p.speed_rpm).Bind(6, p.precession_hz);
    st.track.Bind(7, p.contact_fraction).Bind(8, p.mean_normal_force_n).Run();
  }
}

void ResultStore::AddTransientRuns(int64_t case_id, const std::vector<transient::TransientRunResult>& runs) {
  Transaction txn(*db_);
  for (const auto& t : runs) WriteTransientRun(case_id, t);
  txn.Commit();
}

void ResultStore::RecordRefinement(int64_t case_id, const std::string& axis, double tolerance, size_t runs, bool exhausted) {
  Statement s(*db_,
              "INSERT OR REPLACE INTO refinements (case_id, axis, tolerance, runs, budget_exhausted) VALUES (?,?,?,?,?)");
  s.Bind(1, case_id).Bind(2, std::string_view(axis)).Bind(3, tolerance).Bind(4, static_cast<int64_t>(runs));
  s.Bind(5, static_cast<int64_t>(exhausted ? 1 : 0)).Run();
}

void ResultStore::RecordAxisBoundaries(const std::string& axis, double tolerance, bool exhausted, bool analytic) {
  // The view gains the boundaries along that axis's column (axis = model.<path>).
  AddAxisBoundaries(*db_, axis, model::ColumnName(axis.substr(std::string("model.").size())), tolerance, exhausted, analytic);
}

void ResultStore::WriteSensitivity(const std::string& output, const std::vector<SensitivityRow>& rows,
                                   std::optional<double> speed_rpm) {
  Transaction txn(*db_);
  Statement drop(*db_, "DELETE FROM sensitivity WHERE output = ?");
  drop.Bind(1, std::string_view(output)).Run();
  Statement put(*db_,
                "INSERT INTO sensitivity (output, parameter, first_order, first_low, first_high, total, "
                "total_low, total_high, rows, speed_rpm, dropped_rows) VALUES (?,?,?,?,?,?,?,?,?,?,?)");
  for (const auto& row : rows) {
    const auto& x = row.index;
    put.Bind(1, std::string_view(output)).Bind(2, std::string_view(row.parameter));
    put.Bind(3, x.first).Bind(4, x.first_low).Bind(5, x.first_high).Bind(6, x.total).Bind(7, x.total_low);
    put.Bind(8, x.total_high).Bind(9, static_cast<int64_t>(row.rows));
    if (speed_rpm)
      put.Bind(10, *speed_rpm);
    else
      put.BindNull(10);
    put.Bind(11, static_cast<int64_t>(row.dropped));
    put.Run();
  }
  txn.Commit();
}

void ResultStore::WriteFailure(const results::CaseResult& r, int64_t run_id) {
  Statements& st = *statements_;
  for (Statement* clear : {&st.clear_bands, &st.clear_curve, &st.clear_sync, &st.clear_transient, &st.clear_series,
                           &st.clear_track, &st.clear_whip_speeds})
    clear->Bind(1, r.case_id).Run();
  st.modal_rows.Clear(r.case_id);
  st.contact_rows.Clear(r.case_id);
  st.outcome.Bind(1, r.case_id).Bind(2, std::string_view(results::kStatusFailed)).Bind(3, std::string_view(r.error));
  st.outcome.Bind(4, run_id).Bind(5, r.elapsed_s).Run();
}

void ResultStore::Write(std::vector<results::CaseResult>& batch, int64_t run_id) {
  // The common path writes the batch in one go. Should some case's data be
  // refused (a NaN where a value is required, ...), the whole transaction is
  // rolled back and the batch written again case by case, each inside a
  // savepoint, so that only the offending cases fail.
  try {
    Transaction txn(*db_);
    for (const auto& r : batch) WriteCase(r, run_id);
    txn.Commit();
    return;
  } catch (const StoreError& e) {
    ResetStatements();
    if (!e.IsDataError()) throw;
  }
  Transaction txn(*db_);
  for (auto& r : batch) {
    std::string reason;
    {
      Savepoint one_case(*db_);
      try {
        WriteCase(r, run_id);
        one_case.Release();
        continue;
      } catch (const StoreError& e) {
        // A disk that is full or a database that broke stops the run; data
        // that cannot be stored fails its case only.
        ResetStatements();
        if (!e.IsDataError()) throw;
        reason = e.what();
      }
    }  // rolled back to before this case
    const std::string prefix = db_->path() + ": SQL error: ";
    if (reason.rfind(prefix, 0) == 0) reason.erase(0, prefix.size());
    r.failed = true;
    r.error = fmt::format("case {}: its results could not be stored: {}{}", r.case_id, reason,
                          reason.find("NOT NULL") != std::string::npos ? " (a value that is not a number, NaN)" : "");
    r.analytic.reset();
    r.contact_families.reset();
    r.transient.clear();
    WriteFailure(r, run_id);
  }
  txn.Commit();
}

void ResultStore::ResetStatements() {
  // Step resets a statement that failed; this clears the bindings an aborted
  // case left on the others.
  Statements& st = *statements_;
  for (Statement* s : {&st.outcome, &st.band, &st.curve, &st.sync, &st.transient, &st.series, &st.track, &st.insert_case,
                       &st.whip_speed})
    s->Reset();
  st.modal_rows.Reset();
  st.rotor_modes.Reset();
  st.contact_rows.Reset();
}

// The (study, hash) index orders the cases by a random key: each slice a run
// registers lands all over it, so every slice rewrote most of its pages (and
// the log held them again). A study new to the database looks nothing up while it registers,
// so the index is dropped for that run and built at its end in one sort; the
// plan's cases are distinct (the study reader refuses a value given twice),
// so building it cannot fail on this run's rows. Measured on the 100k study
// (--jobs 1, CPU): the index kept costs 8 % of the run, built once at the end
// 5 %; the sorted build also packs it (61 bytes per case against 67).
void ResultStore::DeferHashIndex() {
  db_->Exec("DROP INDEX IF EXISTS study_cases_by_hash");
  hash_index_deferred_ = true;
}

void ResultStore::RestoreHashIndex() {
  db_->Exec(kHashIndexSql);
  hash_index_deferred_ = false;
}

void ResultStore::FinishRun(int64_t run_id, size_t cases_run, size_t cases_failed, bool interrupted) {
  if (hash_index_deferred_) RestoreHashIndex();
  Statement s(*db_, "UPDATE runs SET finished_at = ?, cases_run = ?, cases_failed = ?, interrupted = ? WHERE run_id = ?");
  s.Bind(1, std::string_view(UtcNow())).Bind(2, static_cast<int64_t>(cases_run)).Bind(3, static_cast<int64_t>(cases_failed));
  s.Bind(4, interrupted ? 1 : 0).Bind(5, run_id).Run();
}

StatusCounts ReadStatus(const std::string& path) {
  Database db(path, Database::Mode::kReadOnly);
  CheckStudyrunDatabase(db, /*allow_empty=*/false);
  RequireCurrentSchema(db);
  StatusCounts c;
  Statement s(db, "SELECT status, count(*) FROM cases GROUP BY status");
  while (s.Step()) {
    const std::string st = s.Text(0);
    (st == results::kStatusDone ? c.done : st == results::kStatusFailed ? c.failed : c.pending) = s.Int(1);
  }
  c.superseded = db.QueryInt("SELECT (SELECT count(*) FROM all_cases) - (SELECT count(*) FROM cases)");
  return c;
}

std::vector<RunStatus> ReadRuns(const std::string& path) {
  Database db(path, Database::Mode::kReadOnly);
  CheckStudyrunDatabase(db, /*allow_empty=*/false);
  RequireCurrentSchema(db);
  Statement s(db,
              "SELECT r.run_id, r.study, r.started_at, r.study_hash = p.study_hash, coalesce(r.cases_planned, 0),"
              " coalesce(r.cases_run, 0), coalesce(r.cases_failed, 0), coalesce(r.interrupted, 0),"
              " r.finished_at IS NOT NULL"
              " FROM runs r JOIN current_plans p ON p.study = r.study ORDER BY r.run_id");
  std::vector<RunStatus> out;
  while (s.Step()) {
    const int64_t interrupted = s.Int(7);
    out.push_back({s.Int(0), s.Text(1), s.Text(2), s.Int(3) != 0, s.Int(4), s.Int(5), s.Int(6), interrupted == 1,
                   s.Int(8) != 0, interrupted == 2});
  }
  return out;
}

std::vector<ShardGap> ReadShardGaps(const std::string& path) {
  Database db(path, Database::Mode::kReadOnly);
  CheckStudyrunDatabase(db, /*allow_empty=*/false);
  RequireCurrentSchema(db);
  // The shards of each current plan, per way of splitting it (N).
  Statement s(db,
              "SELECT p.study, r.shard_count, group_concat(DISTINCT r.shard_index) FROM current_plans p"
              " JOIN runs r ON r.study_hash = p.study_hash AND r.study = p.study WHERE r.shard_count IS NOT NULL"
              " AND NOT EXISTS (SELECT 1 FROM runs w WHERE w.study_hash = p.study_hash AND w.study = p.study"
              "                 AND w.shard_count IS NULL)"
              " GROUP BY p.study, r.shard_count ORDER BY p.study, r.shard_count");
  std::vector<ShardGap> gaps;
  std::vector<std::string> complete;  // studies with every shard of some N
  while (s.Step()) {
    ShardGap g{s.Text(0), s.Int(1), {}, {}};
    std::vector<bool> here(static_cast<size_t>(g.shard_count) + 1, false);
    const std::string list = s.Text(2);
    for (size_t at = 0; at < list.size();) {
      const size_t comma = std::min(list.find(',', at), list.size());
      const int64_t k = std::stoll(list.substr(at, comma - at));
      if (k >= 1 && k <= g.shard_count) here[static_cast<size_t>(k)] = true;
      at = comma + 1;
    }
    for (int64_t k = 1; k <= g.shard_count; ++k) (here[static_cast<size_t>(k)] ? g.present : g.missing).push_back(k);
    if (g.missing.empty())
      complete.push_back(g.study);
    else
      gaps.push_back(std::move(g));
  }
  gaps.erase(std::remove_if(gaps.begin(), gaps.end(),
                            [&](const ShardGap& g) {
                              return std::find(complete.begin(), complete.end(), g.study) != complete.end();
                            }),
             gaps.end());
  return gaps;
}

}  // namespace studyrun::store
