#include "engine/store/result_store.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <unordered_map>

#include <fmt/format.h>

#include "engine/model/parameters.h"
#include "engine/store/schema.h"
#include "engine/study/sha256.h"
#include "engine/version.h"

namespace studyrun::store {

namespace {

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

void BindValue(Statement& s, int index, const model::ParameterValue& v) {
  if (const auto* d = std::get_if<double>(&v))
    s.Bind(index, *d);
  else if (const auto* w = std::get_if<std::string>(&v))
    s.Bind(index, std::string_view(*w));
  else if (std::holds_alternative<std::vector<double>>(v))
    s.Bind(index, std::string_view(model::CanonicalText(v)));
  else
    s.BindNull(index);
}

void BindOptional(Statement& s, int index, const std::optional<double>& v) {
  if (v)
    s.Bind(index, *v);
  else
    s.BindNull(index);
}

}  // namespace

ResultStore::ResultStore(const std::string& path) : db_(path, Database::Mode::kReadWriteCreate) { EnsureSchema(db_); }

int64_t ResultStore::BeginRun(const study::Study& study, int jobs) {
  Statement s(db_,
              "INSERT INTO runs (study, study_file, study_text, study_hash, engine_version, git_revision, model_version,"
              " started_at, jobs, host) VALUES (?,?,?,?,?,?,?,?,?,?)");
  s.Bind(1, std::string_view(study.name)).Bind(2, std::string_view(study.file)).Bind(3, std::string_view(study.text));
  s.Bind(4, std::string_view(study::Sha256Hex(study.text))).Bind(5, std::string_view(EngineVersion()));
  s.Bind(6, std::string_view(GitRevision())).Bind(7, std::string_view(kModelVersion));
  s.Bind(8, std::string_view(UtcNow())).Bind(9, jobs).Bind(10, std::string_view(HostName()));
  s.Run();
  return db_.LastInsertRowId();
}

RegisteredPlan ResultStore::MatchPlan(const study::Plan& plan, int jobs) {
  RegisteredPlan out;
  // Hashes already in the database for this study, with id and status.
  std::unordered_map<std::string, std::pair<int64_t, bool>> known;
  {
    Statement q(db_,
                "SELECT c.hash, c.case_id, o.status FROM study_cases c LEFT JOIN case_results o ON o.case_id = c.case_id"
                " WHERE c.study = ?");
    q.Bind(1, std::string_view(plan.study().name));
    while (q.Step()) known.emplace(q.Text(0), std::make_pair(q.Int(1), q.Text(2) == "done"));
  }
  // Hashing is the costly part of matching: do it on every worker thread.
  std::vector<std::string> hashes(plan.size());
  const auto n = static_cast<long>(plan.size());
#pragma omp parallel for schedule(static) num_threads(jobs)
  for (long i = 0; i < n; ++i) hashes[static_cast<size_t>(i)] = plan.Hash(plan.Case(static_cast<size_t>(i)));

  int64_t next_id = db_.QueryInt("SELECT coalesce(max(case_id), 0) + 1 FROM study_cases");
  for (size_t i = 0; i < plan.size(); ++i) {
    if (auto it = known.find(hashes[i]); it != known.end()) {
      if (it->second.second)
        ++out.already_done;
      else
        out.pending.push_back({i, it->second.first, true});
      continue;
    }
    const PendingCase c{i, next_id++, false};
    out.pending.push_back(c);
    out.new_cases.push_back(c);
    out.new_hashes.push_back(std::move(hashes[i]));
  }
  return out;
}

void ResultStore::InsertNewCases(const study::Plan& plan, const RegisteredPlan& registered, int64_t run_id) {
  const auto& specs = model::ModelParameters();
  std::string columns = "case_id, study, hash, plan_index, planned_by", marks = "?,?,?,?,?";
  for (const auto& spec : specs) {
    columns += ", " + model::ColumnName(spec);
    marks += ",?";
  }
  Transaction txn(db_);
  Statement insert(db_, fmt::format("INSERT INTO study_cases ({}) VALUES ({})", columns, marks));
  const std::string& name = plan.study().name;
  for (size_t k = 0; k < registered.new_cases.size(); ++k) {
    const auto& c = registered.new_cases[k];
    const model::ParameterSet values = plan.Case(c.plan_index);
    insert.Bind(1, c.case_id).Bind(2, std::string_view(name)).Bind(3, std::string_view(registered.new_hashes[k]));
    insert.Bind(4, static_cast<int64_t>(c.plan_index)).Bind(5, run_id);
    for (size_t p = 0; p < specs.size(); ++p)
      if (model::IsSet(values[p])) BindValue(insert, static_cast<int>(p) + 6, values[p]);  // unbound = NULL
    insert.Run();
  }
  Statement planned(db_, "UPDATE runs SET cases_planned = ? WHERE run_id = ?");
  planned.Bind(1, static_cast<int64_t>(plan.size())).Bind(2, run_id).Run();
  txn.Commit();
}

void ResultStore::Write(const std::vector<study::CaseResult>& batch, int64_t run_id) {
  Transaction txn(db_);
  Statement outcome(db_,
                    "INSERT OR REPLACE INTO case_results (case_id, status, error, run_id, elapsed_s, max_frequency_hz, band_count,"
                    " whip_hz, onset_rpm, sign_change_hz, friction_threshold, friction_threshold_hz) VALUES (?,?,?,?,?,?,?,?,?,?,?,?)");
  Statement clear_bands(db_, "DELETE FROM whirl_bands WHERE case_id = ?");
  Statement clear_curve(db_, "DELETE FROM friction_curve_points WHERE case_id = ?");
  Statement clear_sync(db_, "DELETE FROM synchronous_points WHERE case_id = ?");
  Statement clear_transient(db_, "DELETE FROM transient_runs WHERE case_id = ?");
  Statement clear_series(db_, "DELETE FROM series_points WHERE case_id = ?");
  Statement clear_track(db_, "DELETE FROM track_points WHERE case_id = ?");
  Statement track(db_,
                  "INSERT INTO track_points (case_id, speed_rpm, i, t_s, running_speed_rpm, precession_hz, contact_fraction,"
                  " mean_normal_force_n) VALUES (?,?,?,?,?,?,?,?)");
  Statement band(db_, "INSERT INTO whirl_bands (case_id, k, low_hz, high_hz, low_rpm, high_rpm, clipped) VALUES (?,?,?,?,?,?,?)");
  Statement curve(db_,
                  "INSERT INTO friction_curve_points (case_id, i, frequency_hz, mu_required, re_s_m_per_n, im_s_m_per_n)"
                  " VALUES (?,?,?,?,?,?)");
  Statement sync(db_,
                 "INSERT INTO synchronous_points (case_id, speed_rpm, branch, normal_force_n, phase_rad) VALUES (?,?,?,?,?)");
  Statement transient(db_,
                      "INSERT INTO transient_runs (case_id, speed_rpm, status, error, precession_hz, regime, slip_ratio,"
                      " contact_fraction, mean_eccentricity, peak_normal_force_n, mean_normal_force_n, spectrum_forward_hz,"
                      " spectrum_backward_hz, dominant_hz, end_speed_rpm, steps, rejected_steps, wall_s)"
                      " VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  Statement series(db_,
                   "INSERT INTO series_points (case_id, speed_rpm, i, t_s, rotor_x_m, rotor_y_m, stator_x_m, stator_y_m,"
                   " normal_force_n, slip_velocity_m_per_s, running_speed_rpm) VALUES (?,?,?,?,?,?,?,?,?,?,?)");
  for (const auto& r : batch) {
    if (r.seen_before)
      for (Statement* clear : {&clear_bands, &clear_curve, &clear_sync, &clear_transient, &clear_series, &clear_track})
        clear->Bind(1, r.case_id).Run();
    bool failed = r.failed;
    std::string error = r.error;
    if (r.analytic) {
      const auto& a = *r.analytic;
      const auto& w = a.whirl;
      outcome.Bind(6, a.max_frequency_hz).Bind(7, static_cast<int64_t>(w.bands.size()));
      BindOptional(outcome, 8, w.whip_hz);
      BindOptional(outcome, 9, a.onset_rpm);
      BindOptional(outcome, 10, w.sign_change_hz);
      BindOptional(outcome, 11, w.friction_threshold);
      BindOptional(outcome, 12, w.friction_threshold_hz);
      for (size_t k = 0; k < w.bands.size(); ++k) {
        const auto& b = w.bands[k];
        band.Bind(1, r.case_id).Bind(2, static_cast<int64_t>(k + 1)).Bind(3, b.low_hz).Bind(4, b.high_hz);
        band.Bind(5, a.band_rpm[k].first).Bind(6, a.band_rpm[k].second).Bind(7, b.clipped ? 1 : 0);
        band.Run();
      }
      int i = 0;
      for (const auto& p : a.curve) {
        curve.Bind(1, r.case_id).Bind(2, ++i).Bind(3, p.frequency_hz);
        BindOptional(curve, 4, std::isfinite(p.mu_required) ? std::optional(p.mu_required) : std::nullopt);
        curve.Bind(5, p.re_s).Bind(6, p.im_s).Run();
      }
      for (const auto& p : a.synchronous) {
        sync.Bind(1, r.case_id).Bind(2, p.speed_rpm).Bind(3, p.branch);
        BindOptional(sync, 4, p.branch > 0 ? std::optional(p.normal_force_n) : std::nullopt);
        BindOptional(sync, 5, p.branch > 0 ? std::optional(p.phase_rad) : std::nullopt);
        sync.Run();
      }
    }
    for (const auto& t : r.transient) {
      transient.Bind(1, r.case_id).Bind(2, t.speed_rpm).Bind(3, std::string_view(t.failed ? "failed" : "done"));
      if (t.failed) {
        transient.Bind(4, std::string_view(t.error));
        if (!failed) {
          failed = true;
          error = fmt::format("transient at {:g} rpm: {}", t.speed_rpm, t.error);
        }
      } else {
        transient.BindNull(4);
      }
      transient.Bind(5, t.precession_hz).Bind(6, std::string_view(t.regime)).Bind(7, t.slip_ratio).Bind(8, t.contact_fraction);
      transient.Bind(9, t.mean_eccentricity).Bind(10, t.peak_normal_force_n).Bind(11, t.mean_normal_force_n);
      transient.Bind(12, t.spectrum_forward_hz).Bind(13, t.spectrum_backward_hz).Bind(14, t.dominant_hz);
      transient.Bind(15, t.end_speed_rpm).Bind(16, static_cast<int64_t>(t.steps)).Bind(17, static_cast<int64_t>(t.rejected_steps));
      transient.Bind(18, t.wall_s).Run();
      int i = 0;
      for (const auto& p : t.series) {
        series.Bind(1, r.case_id).Bind(2, t.speed_rpm).Bind(3, ++i).Bind(4, p.t_s).Bind(5, p.rotor_x).Bind(6, p.rotor_y);
        series.Bind(7, p.stator_x).Bind(8, p.stator_y).Bind(9, p.normal_force).Bind(10, p.slip_velocity).Bind(11, p.speed_rpm);
        series.Run();
      }
      int j = 0;
      for (const auto& p : t.track) {
        track.Bind(1, r.case_id).Bind(2, t.speed_rpm).Bind(3, ++j).Bind(4, p.t_s).Bind(5, p.speed_rpm).Bind(6, p.precession_hz);
        track.Bind(7, p.contact_fraction).Bind(8, p.mean_normal_force_n).Run();
      }
    }
    outcome.Bind(1, r.case_id).Bind(2, std::string_view(failed ? "failed" : "done"));  // analytic columns bound above
    if (failed)
      outcome.Bind(3, std::string_view(error));
    else
      outcome.BindNull(3);
    outcome.Bind(4, run_id).Bind(5, r.elapsed_s).Run();
  }
  txn.Commit();
}

void ResultStore::FinishRun(int64_t run_id, size_t cases_run, size_t cases_failed) {
  Statement s(db_, "UPDATE runs SET finished_at = ?, cases_run = ?, cases_failed = ? WHERE run_id = ?");
  s.Bind(1, std::string_view(UtcNow())).Bind(2, static_cast<int64_t>(cases_run)).Bind(3, static_cast<int64_t>(cases_failed));
  s.Bind(4, run_id).Run();
}

StatusCounts ReadStatus(const std::string& path) {
  Database db(path, Database::Mode::kReadOnly);
  StatusCounts c;
  Statement s(db, "SELECT status, count(*) FROM cases GROUP BY status");
  while (s.Step()) {
    const std::string st = s.Text(0);
    (st == "done" ? c.done : st == "failed" ? c.failed : c.pending) = s.Int(1);
  }
  return c;
}

}  // namespace studyrun::store
