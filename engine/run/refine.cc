#include "engine/run/refine.h"

#include <algorithm>
#include <map>
#include <set>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/analytic/analysis.h"
#include "engine/analytic/receptance.h"
#include "engine/model/modal_rotor.h"
#include "engine/run/evaluate_case.h"
#include "engine/run/preflight.h"
#include "engine/run/regime_words.h"
#include "engine/transient/simulate.h"

namespace studyrun::run {

namespace {

// What a case needs to run at a new speed, built once.
struct CaseToRefine {
  int64_t case_id = 0;
  model::Model model;
  std::shared_ptr<const transient::RubModel> rub;
  analytic::AnalyticCaseResult analytic;
  transient::TransientConfig config;
  size_t initial_runs = 0;  // the study's own speeds
};

struct Job {
  size_t item;
  double speed_rpm;
};

// The analytic model's value for a boundary between two regimes (the
// regime_boundaries view's analytic_value): the whip onset when one side
// whips, the first band's lower edge when one side whirls.
std::optional<double> AnalyticGuess(const analytic::AnalyticCaseResult& a, const std::string& below, const std::string& above) {
  auto is = [&](const char* r) { return below == r || above == r; };
  if (is("backward_whip") && a.onset_rpm && std::isfinite(*a.onset_rpm)) return a.onset_rpm;
  if (is("backward_whirl") && !a.band_rpm.empty()) return a.band_rpm.front().first;
  return std::nullopt;
}

// The open brackets of a case's stored runs and the speed to try in each.
std::vector<double> NextSpeeds(const std::vector<std::pair<double, std::string>>& runs, const analytic::AnalyticCaseResult& a,
                               double tolerance, size_t& boundaries, size_t& open) {
  std::vector<double> out;
  for (size_t i = 1; i < runs.size(); ++i) {
    const auto& [lo, below] = runs[i - 1];
    const auto& [hi, above] = runs[i];
    if (below == above) continue;
    ++boundaries;
    if (hi - lo <= tolerance) continue;
    ++open;
    const auto guess = AnalyticGuess(a, below, above);
    // The guess first, if it lies inside (not at an end: once tried it is one).
    const double margin = 1e-9 * std::max(std::abs(lo), std::abs(hi));
    out.push_back(guess && *guess > lo + margin && *guess < hi - margin ? *guess : 0.5 * (lo + hi));
  }
  return out;
}

}  // namespace

RefineSummary RefineSpeeds(const study::Plan& plan, results::RefinementSink& sink, results::StoredResults& stored, int jobs,
                           const std::atomic<bool>* stop) {
  const study::Study& s = plan.study();
  if (!s.refine || !s.transient) throw std::logic_error("RefineSpeeds needs sweep.refine and analyses.transient");
  const study::RefineSpec& spec = *s.refine;
  std::vector<CaseToRefine> items;
  size_t added_before = 0;  // runs earlier calls added (a resumed refinement)
  model::CaseValues values;
  for (size_t i = 0; i < plan.size(); ++i) {
    plan.CaseInto(i, values);
    CaseToRefine c;
    c.case_id = stored.CaseIdOf(s.name, plan.Hash(values));
    if (c.case_id == 0) continue;  // not in this database (another shard's)
    c.model = model::BuildValidModel(values.model);
    c.rub = std::make_shared<transient::RubModel>(transient::MakeRubModel(c.model, model::MakeModalRotor(c.model.rotor)));
    c.analytic = analytic::EvaluateAnalytic(s.analytic ? *s.analytic : analytic::AnalyticConfig{}, c.model, c.rub->rotor);
    c.config = CaseTransientConfig(s, values);
    c.initial_runs = s.transient->speeds_rpm.size();
    const size_t runs = stored.TransientRegimes(c.case_id).size();
    added_before += runs > c.initial_runs ? runs - c.initial_runs : 0;
    items.push_back(std::move(c));
  }
  RefineSummary out;
  size_t budget = spec.max_runs > added_before ? spec.max_runs - added_before : 0;
  std::vector<bool> open_at_end(items.size(), false);
  for (;;) {
    std::vector<Job> round;
    out.boundaries = out.open = 0;
    for (size_t k = 0; k < items.size(); ++k) {
      size_t b = 0, o = 0;
      for (double speed : NextSpeeds(stored.TransientRegimes(items[k].case_id), items[k].analytic, spec.tolerance, b, o))
        round.push_back({k, speed});
      out.boundaries += b;
      out.open += o;
      open_at_end[k] = o > 0;
    }
    if (round.empty()) break;
    if (budget == 0) {
      out.budget_exhausted = true;
      break;
    }
    if (stop && stop->load()) {
      out.interrupted = true;
      break;
    }
    if (round.size() > budget) round.resize(budget);  // in plan order: the same cut whatever --jobs
    std::vector<transient::TransientRunResult> results(round.size());
    const auto n = static_cast<long>(round.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, jobs))
    for (long j = 0; j < n; ++j) {
      const Job& job = round[static_cast<size_t>(j)];
      const CaseToRefine& c = items[job.item];
      transient::TransientConfig config = c.config;
      if (config.initial_from_analytic) config = AnalyticStart(config, c.analytic, c.model, c.rub->rotor, job.speed_rpm);
      results[static_cast<size_t>(j)] = transient::SimulateRun(*c.rub, config, job.speed_rpm, stop);
      // In the analytic model's words, as the plan's own runs (regime_words.h).
      auto& t = results[static_cast<size_t>(j)];
      if (!t.interrupted) {
        t.observed_regime = ObservedRegime(t, c.analytic.whirl.sign_change_hz);
        if (s.analytic)
          t.expected_regime = ExpectedRegime(
              c.analytic, c.model, analytic::Receptance(c.rub->rotor, c.model.stator, c.model.contact.clearance / c.model.rotor.radius),
              t.speed_rpm);
      }
    }
    // A round a signal cut short is dropped whole: stored, its finished runs
    // would change the next round's brackets and the budget's cut, so the
    // final boundaries would depend on when Ctrl-C came. Resumed, it reruns.
    if (std::any_of(results.begin(), results.end(), [](const auto& r) { return r.interrupted; })) {
      out.interrupted = true;
      out.discarded = round.size();
      break;
    }
    for (size_t k = 0; k < items.size(); ++k) {
      std::vector<transient::TransientRunResult> mine;
      for (size_t j = 0; j < round.size(); ++j)
        if (round[j].item == k) mine.push_back(std::move(results[j]));
      if (!mine.empty()) sink.AddTransientRuns(items[k].case_id, mine);
    }
    budget -= round.size();
    out.runs += round.size();
    ++out.rounds;
  }
  for (size_t k = 0; k < items.size(); ++k) {
    const size_t runs = stored.TransientRegimes(items[k].case_id).size();
    sink.RecordRefinement(items[k].case_id, spec.axis, spec.tolerance,
                          runs > items[k].initial_runs ? runs - items[k].initial_runs : 0,
                          out.budget_exhausted && open_at_end[k]);
  }
  return out;
}

namespace {

// One round of RefineAxis: the values to add (ascending; none: done).
struct AxisRound {
  std::vector<double> values;
  size_t runs = 0;  // transient runs (or analytic cases) they cost
  size_t boundaries = 0, open = 0;
  bool budget_exhausted = false;
};

AxisRound NextAxisValues(const study::Plan& plan, results::StoredResults& stored, size_t grid_axis, size_t budget_runs) {
  const study::Study& s = plan.study();
  const study::SweepAxis& axis = s.grid.at(grid_axis);
  const double tolerance = s.refine->tolerance;
  // The points with every other parameter (and the speed) equal, each a row along the axis.
  std::map<std::string, std::vector<std::pair<double, std::string>>> rows;
  model::CaseValues values;
  for (size_t i = 0; i < plan.size(); ++i) {
    plan.CaseInto(i, values);
    const int64_t id = stored.CaseIdOf(s.name, plan.Hash(values));
    if (id == 0) continue;
    std::string key;
    for (size_t p = 0; p < values.model.size(); ++p)
      if (p != axis.parameter) key += model::CanonicalText(values.model[p]) + "\n";
    for (double x : values.settings) key += model::CanonicalText(x) + "\n";
    const double x = std::get<double>(values.model[axis.parameter]);
    if (!s.transient) {  // the analytic regime of the case
      if (std::string regime = stored.AnalyticRegime(id); !regime.empty()) rows[key].emplace_back(x, regime);
      continue;
    }
    for (const auto& [speed, regime] : stored.TransientRegimes(id))
      rows[key + model::CanonicalText(model::ParameterValue(speed))].emplace_back(x, regime);
  }
  AxisRound out;
  std::set<double> wanted;
  for (auto& [key, row] : rows) {
    std::sort(row.begin(), row.end());
    for (size_t k = 1; k < row.size(); ++k) {
      if (row[k - 1].second == row[k].second) continue;
      ++out.boundaries;
      if (row[k].first - row[k - 1].first <= tolerance) continue;
      ++out.open;
      wanted.insert(0.5 * (row[k - 1].first + row[k].first));
    }
  }
  // A transient study counts runs, an analytic one cases.
  const size_t runs_per_value = plan.size() / axis.values.size() * (s.transient ? s.transient->speeds_rpm.size() : 1);
  for (double x : wanted) {
    if (out.runs + runs_per_value > budget_runs) {
      out.budget_exhausted = true;
      break;
    }
    out.values.push_back(x);
    out.runs += runs_per_value;
  }
  return out;
}

}  // namespace

RefineSummary RefineAxis(const study::Study& s, results::RefinementSink& sink, results::StoredResults& stored,
                         const RunOptions& options) {
  study::Study enlarged = s;
  size_t g = 0;
  while (enlarged.grid.at(g).Key() != s.refine->axis) ++g;
  size_t budget = s.refine->max_runs;
  RefineSummary out;
  AxisRound round;
  // Runs a case makes: the summary counts what this call ran (a resumed
  // refinement finds its earlier rounds' cases done and runs none of them).
  const size_t runs_per_case = s.transient ? s.transient->speeds_rpm.size() : 1;
  // However it ends, the boundaries along the axis become readable as they stand.
  auto finish = [&]() -> RefineSummary {
    sink.RecordAxisBoundaries(s.refine->axis, s.refine->tolerance, out.budget_exhausted, /*analytic=*/!s.transient);
    return out;
  };
  for (;;) {
    const study::Plan plan(enlarged);
    Preflight(plan);  // a new value along the axis may give runs that cannot settle
    // Round 0 is the study's own plan, which the caller has just run.
    if (out.rounds > 0) {
      const RunSummary ran = RunStudy(plan, sink, options);
      out.runs += ran.run * runs_per_case;
      if (ran.interrupted) {
        out.interrupted = true;
        return finish();
      }
    }
    round = NextAxisValues(plan, stored, g, budget);
    out.boundaries = round.boundaries;
    out.open = round.open;
    out.budget_exhausted = round.budget_exhausted;
    if (round.values.empty()) {
      model::CaseValues v;
      for (size_t i = 0; i < plan.size(); ++i) {
        plan.CaseInto(i, v);
        if (const int64_t id = stored.CaseIdOf(s.name, plan.Hash(v)))
          sink.RecordRefinement(id, s.refine->axis, s.refine->tolerance, 0, round.budget_exhausted);
      }
      return finish();
    }
    auto& values = enlarged.grid[g].values;
    values.insert(values.end(), round.values.begin(), round.values.end());
    std::sort(values.begin(), values.end(), [](const model::ParameterValue& a, const model::ParameterValue& b) {
      return std::get<double>(a) < std::get<double>(b);
    });
    budget -= round.runs;
    ++out.rounds;
  }
}

}  // namespace studyrun::run
