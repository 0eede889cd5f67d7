#include "engine/study/plan.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <thread>
#include <map>
#include <set>

#include <fmt/format.h>

#include "engine/analytic/analysis.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/model.h"
#include "engine/study/analysis_settings.h"
#include "engine/study/case_encoding.h"
#include "engine/common/sha256.h"
#include "engine/transient/rub_system.h"
#include "engine/transient/simulate.h"
#include "engine/common/version.h"

namespace studyrun::study {

namespace {
constexpr size_t kMaxReportedCaseIssues = 20;
// A transient run expected to need more steps than this gets a warning: the
// usual runs take 1e4-1e5 steps, and 5e7 took a minute before failing.
constexpr double kManyStepsWarning = 2e6;

int SectionOf(std::string_view path) {
  if (path.rfind("rotor.", 0) == 0) return 1;
  if (path.rfind("stator.", 0) == 0) return 2;
  return 3;
}
}  // namespace

Plan::Plan(const Study& study)
    : study_(study),
      analyses_digest_(Sha256Hex(std::string(kModelVersion) + "\n" + AnalysesCanonicalText(study))) {
  prefix_.Update(analyses_digest_);
  for (const auto& axis : study.grid) {
    grid_size_ *= axis.values.size();
    swept_.push_back(&axis);
    if (grid_size_ > kMaxCases)
      throw InputError({{study.file, axis.mark, "sweep.grid", fmt::format("the grid has more than {} cases", kMaxCases)}});
  }
  const size_t zip_size = study.zip.empty() ? 1 : study.zip.front().values.size();
  if (static_cast<double>(grid_size_) * static_cast<double>(zip_size) > static_cast<double>(kMaxCases))
    throw InputError({{study.file, study.zip.front().mark, "sweep",
                       fmt::format("the sweep has more than {} cases (grid x zip)", kMaxCases)}});
  const size_t sample_size = study.sample.empty() ? 1 : study.sample.front().values.size();
  if (static_cast<double>(grid_size_) * static_cast<double>(zip_size) * static_cast<double>(sample_size) >
      static_cast<double>(kMaxCases))
    throw InputError({{study.file, study.design ? study.design->mark : SourceMark{}, "sweep",
                       fmt::format("the sweep has more than {} cases (grid x zip x sample)", kMaxCases)}});
  size_ = grid_size_ * zip_size * sample_size;
  for (const auto& axis : study.zip) swept_.push_back(&axis);
  for (const auto& axis : study.sample) swept_.push_back(&axis);
  Validate();
}

model::CaseValues Plan::RawCase(size_t i) const {
  model::CaseValues v = Base();
  AssignAxes(i, v);
  return v;
}

void Plan::AssignAxes(size_t i, model::CaseValues& v) const {
  // Plan order: the grid fastest, then the zip, then the sample's points.
  size_t grid_index = i % grid_size_;
  const size_t zip_size = study_.zip.empty() ? 1 : study_.zip.front().values.size();
  if (!study_.zip.empty()) {
    const size_t z = (i / grid_size_) % zip_size;
    for (const auto& axis : study_.zip) axis.AssignInto(v, axis.values[z]);
  }
  if (!study_.sample.empty()) {
    const size_t k = i / (grid_size_ * zip_size);
    for (const auto& axis : study_.sample) axis.AssignInto(v, axis.values[k]);
  }
  for (size_t a = study_.grid.size(); a-- > 0;) {
    const auto& axis = study_.grid[a];
    axis.AssignInto(v, axis.values[grid_index % axis.values.size()]);
    grid_index /= axis.values.size();
  }
}

model::CaseValues Plan::Case(size_t i) const {
  model::CaseValues v;
  CaseInto(i, v);
  return v;
}

void Plan::CaseInto(size_t i, model::CaseValues& c) const {
  c.model = study_.base;  // element-wise: a reused set keeps its storage
  c.settings = study_.base_settings;
  AssignAxes(i, c);
  model::ParameterSet& v = c.model;
  // Keys of the other rotor or stator types carry only their defaults here
  // (validation refused any other value): unset them so they hash and store as NULL.
  // Keys of another kind than the case's (rotor.type, stator.type: each a
  // choice of the model's form) unset.
  const auto& specs = model::ModelParameters();
  static const std::vector<size_t> choices = [&] {
    std::vector<size_t> c;
    for (const auto& spec : specs)
      if (spec.choice != model::kNoChoice && std::find(c.begin(), c.end(), spec.choice) == c.end()) c.push_back(spec.choice);
    return c;
  }();
  thread_local std::vector<size_t> kind;  // by parameter index of the choice: the word it picks
  kind.resize(specs.size());
  for (size_t c : choices) kind[c] = model::KindIndex(specs[c], std::get<std::string>(v[c]));
  for (size_t p = 0; p < specs.size(); ++p)
    if (!specs[p].BelongsTo(kind[specs[p].choice == model::kNoChoice ? 0 : specs[p].choice])) v[p] = std::monostate{};
}

std::string Plan::Hash(const model::CaseValues& values) const {
  // The case's encoding (case_encoding.h) behind the model version and the
  // digest of the analysis settings.
  thread_local std::string bytes;
  bytes.clear();
  EncodeCase(values, bytes);
  Sha256 sha = prefix_;  // the digest of the analysis settings, absorbed once
  sha.Update(bytes);
  return sha.HexDigest().substr(0, kHashHexDigits);
}

// Whether every case passes the model's rules, checked on all cores: each
// thread reuses one parameter set and rewrites only the swept values.
bool Plan::AllCasesValid() const {
  const size_t threads = std::max<size_t>(1, std::min<size_t>(8, std::thread::hardware_concurrency()));
  std::atomic<bool> valid{true};
  auto check = [&](size_t first) {
    model::CaseValues values = Base();
    for (size_t i = first; i < size_ && valid.load(std::memory_order_relaxed); i += threads) {
      AssignAxes(i, values);
      if (!model::ValidateParameters(values.model).empty()) valid = false;
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(check, t);
  check(0);
  for (auto& thread : pool) thread.join();
  return valid;
}

// What an analysis needs of the model: Black's synchronous rub
// (analyses.analytic.speeds_rpm) is driven by the imbalance.
void Plan::CheckAnalysisNeeds() const {
  CheckMasslessStatorDamping();
  if (!study_.analytic || study_.analytic->synchronous_speeds_rpm.empty()) return;
  static const size_t imbalance = model::ParameterIndex("rotor.imbalance");
  model::CaseValues v = Base();  // only the swept values change from case to case
  for (size_t i = 0; i < size_; ++i) {
    AssignAxes(i, v);
    if (std::get<double>(v.model[imbalance]) > 0) continue;
    const std::string key = "analyses.analytic.speeds_rpm";
    throw InputError({{study_.file, study_.SettingMark(key), key,
                       fmt::format("Black's synchronous rub needs model.rotor.imbalance > 0 (it is the imbalance that "
                                   "drives it){}: set it, or leave speeds_rpm out",
                                   size_ > 1 ? fmt::format(" (case {} has none)", i + 1) : "")}});
  }
}

// The transient's massless point-mass stator (Black's Eq. 13) carries its
// tangential deflection as a state damped by c_s. Without damping it is
// algebraic for Black's fixed-direction friction; with the slip-dependent law
// it would follow the regularised sliding force instantly (an unbounded rate
// in slip), which the transient does not integrate.
void Plan::CheckMasslessStatorDamping() const {
  if (!study_.transient) return;
  static const size_t type = model::ParameterIndex("stator.type"), mass = model::ParameterIndex("stator.mass"),
                      damping = model::ParameterIndex("stator.damping"),
                      direction = model::ParameterIndex("contact.friction_direction");
  model::CaseValues c = Base();
  const model::ParameterSet& v = c.model;
  for (size_t i = 0; i < size_; ++i) {
    AssignAxes(i, c);
    if (std::get<std::string>(v[type]) != model::ToString(model::StatorType::kPointMass)) continue;
    if (!(std::get<double>(v[mass]) == 0 && std::get<double>(v[damping]) == 0)) continue;
    if (std::get<std::string>(v[direction]) == model::ToString(model::FrictionDirection::kFixed)) continue;
    SourceMark mark = study_.section_marks[static_cast<size_t>(SectionOf("stator.mass"))];
    for (size_t p : {mass, damping})
      if (study_.base_marks[p]) mark = *study_.base_marks[p];
    for (const auto* axes : {&study_.grid, &study_.zip, &study_.sample})
      for (const auto& axis : *axes)
        if (axis.parameter == mass || axis.parameter == damping) mark = axis.mark;
    throw InputError({{study_.file, mark, "model.stator.damping",
                       fmt::format("the transient's massless point-mass stator (mass 0, Black's Eq. 13) needs "
                                   "damping > 0 with the slip-dependent friction law{}: give it a damping, a mass, "
                                   "contact.friction_direction: fixed (then its position is algebraic), or use type: "
                                   "rotor_only (Yu et al.'s rigid stator, its spring in series with the contact)",
                                   size_ > 1 ? fmt::format(" (case {} has none)", i + 1) : "")}});
  }
}

// Values that are valid but implausible, the usual slips of a new user
// (millimetres typed as metres, a contact softer than its stator): warned,
// never refused. The first kPlausibilityCases cases are looked at.
void Plan::CollectPlausibilityWarnings() {
  constexpr size_t kPlausibilityCases = 2000;
  static const size_t clearance = model::ParameterIndex("contact.clearance"), radius = model::ParameterIndex("rotor.radius"),
                      contact_k = model::ParameterIndex("contact.stiffness"), law = model::ParameterIndex("contact.law"),
                      stator_k = model::ParameterIndex("stator.stiffness"), zeta = model::ParameterIndex("rotor.damping_ratio");
  std::set<std::string> said;
  auto warn = [&](const std::string& what, const std::string& text) {
    if (said.insert(what).second) warnings_.push_back(text);
  };
  auto real = [](const model::ParameterValue& v) { return std::holds_alternative<double>(v) ? std::get<double>(v) : NAN; };
  model::CaseValues values;
  const model::ParameterSet& v = values.model;
  bool rolling_checked = false;
  for (size_t i = 0; i < std::min(size_, kPlausibilityCases); ++i) {
    CaseInto(i, values);
    const double c = real(v[clearance]), r = real(v[radius]);
    if (c > 0.1 * r)
      warn("clearance", fmt::format("model.contact.clearance = {:g} m is {:.0f} % of model.rotor.radius = {:g} m; "
                                    "machines rarely exceed 10 % (the paper's simple shaft has 50 % by design): "
                                    "millimetres typed as metres? (study files are SI: m, kg, s)",
                                    c, 100 * c / r, r));
    if (std::get<std::string>(v[law]) == "linear" && real(v[contact_k]) < real(v[stator_k]))
      warn("contact", fmt::format("model.contact.stiffness = {:g} N/m is below model.stator.stiffness = {:g} N/m: the "
                                  "contact spring, not the stator, then sets the whirl frequencies",
                                  real(v[contact_k]), real(v[stator_k])));
    double largest_zeta = 0;
    if (const auto* z = std::get_if<double>(&v[zeta])) largest_zeta = *z;
    if (const auto* l = std::get_if<std::vector<double>>(&v[zeta]))
      for (double z : *l) largest_zeta = std::max(largest_zeta, z);
    if (largest_zeta > 0.3)
      warn("zeta", fmt::format("model.rotor.damping_ratio {:g} is above 0.3: rotor modes are rarely damped that much "
                               "(a percentage typed as a fraction?)",
                               largest_zeta));
    if (study_.analytic && study_.analytic->max_frequency_hz > 0 && study_.transient && r > 0 && c > 0) {
      const auto& t = *study_.transient;
      const double fastest = t.speed_profile ? std::max(t.speed_profile->from_rpm, t.speed_profile->to_rpm)
                                             : *std::max_element(t.speeds_rpm.begin(), t.speeds_rpm.end());
      const double rolling_hz = fastest / 60 * r / c;  // omega r / C_r
      // Above the whip onset whip is the prediction whatever the rolling rate:
      // only a sweep that finds no whip leaves such a speed uncovered.
      // Looked at once, on the first case the speed outruns (an FE case's analysis costs milliseconds).
      auto whip_found = [&] {
        try {
          return analytic::EvaluateAnalytic(*study_.analytic, model::BuildModel(v)).whirl.whip_hz.has_value();
        } catch (const std::exception&) {
          return false;
        }
      };
      if (rolling_hz > study_.analytic->max_frequency_hz && !rolling_checked) {
        rolling_checked = true;
        if (!whip_found())
          warn("rolling", fmt::format("at {:g} rpm rolling precesses at {:.3g} Hz (omega r / C_r), beyond "
                                      "analyses.analytic.max_frequency_hz = {:g} Hz: the analytic prediction cannot "
                                      "cover that speed",
                                      fastest, rolling_hz, study_.analytic->max_frequency_hz));
      }
    }
  }
}

void Plan::Validate() {
  // The common case, a valid analytic study, is confirmed in parallel; the
  // diagnostics of an invalid one (and the transient estimates) come from the
  // sequential pass below, in plan order.
  if (!study_.transient && size_ > 1 && AllCasesValid()) {
    CheckAnalysisNeeds();
    CollectPlausibilityWarnings();
    return;
  }
  // Where a parameter's value in a case came from: its sweep axis, its base
  // key, or (missing) its model section.
  std::map<size_t, SourceMark> axis_marks;
  for (const auto& axis : study_.grid) axis_marks[axis.parameter] = axis.mark;
  for (const auto& axis : study_.zip) axis_marks[axis.parameter] = axis.mark;
  for (const auto& axis : study_.sample) axis_marks[axis.parameter] = axis.mark;
  auto mark_of = [&](size_t p) {
    if (auto it = axis_marks.find(p); it != axis_marks.end()) return it->second;
    if (study_.base_marks[p]) return *study_.base_marks[p];
    const std::string_view path = model::ModelParameters()[p].path;
    if (auto g = study_.group_marks.find(std::string(path.substr(0, path.rfind('.')))); g != study_.group_marks.end())
      return g->second;  // a missing key of a written group (rotor.material)
    const SourceMark& section = study_.section_marks[static_cast<size_t>(SectionOf(model::ModelParameters()[p].path))];
    return section.line > 0 ? section : study_.section_marks[0];
  };
  std::vector<Diagnostic> diagnostics;
  std::set<std::string> seen;  // key + rule: each distinct issue reported once
  const size_t modes = model::ParameterIndex("rotor.modes");
  auto case_context = [&](size_t i, const model::CaseValues& values) {
    if (size_ <= 1) return std::string();
    std::string context = fmt::format(" (case {}:", i + 1);
    for (const SweepAxis* axis : swept_) context += fmt::format(" {}={}", axis->path, model::DisplayText(axis->ValueIn(values)));
    return context + ")";
  };
  double most_steps = 0, most_steps_fastest_hz = 0;
  std::string most_steps_text;
  for (size_t i = 0; i < size_ && diagnostics.size() < kMaxReportedCaseIssues; ++i) {
    const model::CaseValues raw = RawCase(i);
    const model::ParameterSet& values = raw.model;
    auto issues = model::ValidateParameters(values);
    if (study_.transient && issues.empty()) {
      if (const auto* n = std::get_if<double>(&values[modes]); n && *n > transient::kMaxTransientModes)
        issues.push_back({modes, fmt::format("the transient analysis keeps at most {} modes, got {:g}",
                                             transient::kMaxTransientModes, *n)});
    }
    if (study_.transient && issues.empty()) {
      // Runs that cannot produce a settled window, and runs far longer than usual.
      const transient::TransientConfig& t = *study_.transient;
      const model::Model built = model::BuildModel(values);
      const transient::RubModel m = transient::MakeRubModel(built, model::MakeModalRotor(built.rotor));
      const auto speeds = t.speed_profile ? std::vector<double>{t.speed_profile->from_rpm} : t.speeds_rpm;
      for (double rpm : speeds) {
        const transient::RunEstimate e = transient::EstimateRun(m, t, rpm);
        if (e.expected_steps > most_steps) {
          most_steps = e.expected_steps;
          most_steps_fastest_hz = e.fastest_hz;
          most_steps_text = fmt::format("{:g} rpm{}", rpm, case_context(i, raw));
        }
        if (e.window_periods() >= transient::kMinWindowPeriods) continue;
        const std::string key = e.rolling_limits && !t.speed_profile ? "analyses.transient.speeds_rpm"
                                                                      : "analyses.transient.duration_s";
        const std::string message = fmt::format(
            "at {:g} rpm the slowest expected precession is {:.3g} Hz ({}); the settled window, duration_s x (1 - "
            "settle_fraction) = {:.3g} s, holds {:.3g} of its periods, fewer than {:g}: raise {}{}",
            rpm, e.precession_hz,
            e.rolling_limits ? "rolling, omega r / C_r" : "the lowest natural frequency", e.window_s, e.window_periods(),
            transient::kMinWindowPeriods, e.rolling_limits ? "the speed or duration_s" : "duration_s",
            case_context(i, raw));
        if (seen.insert(key + "window").second) diagnostics.push_back({study_.file, study_.SettingMark(key), key, message});
      }
    }
    for (const auto& issue : issues) {
      const std::string key = "model." + std::string(model::ModelParameters()[issue.parameter].path);
      if (!seen.insert(key + issue.message).second) continue;
      diagnostics.push_back({study_.file, mark_of(issue.parameter), key, issue.message + case_context(i, raw)});
    }
  }
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  CheckAnalysisNeeds();
  CollectPlausibilityWarnings();
  if (most_steps > kManyStepsWarning)
    warnings_.push_back(fmt::format(
        "analyses.transient: the longest run ({}) needs at least {:.2g} integrator steps (fastest motion {:.3g} Hz over "
        "{:g} s), far above the usual 1e4-1e5: each such run may take minutes",
        most_steps_text, most_steps, most_steps_fastest_hz, study_.transient->duration_s));
}

}  // namespace studyrun::study
