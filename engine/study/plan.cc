#include "engine/study/plan.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstring>
#include <set>
#include <thread>
#include <tuple>
#include <type_traits>

#include <fmt/format.h>

#include "engine/model/model.h"
#include "engine/model/stator_description.h"
#include "engine/study/analysis_settings.h"
#include "engine/study/case_encoding.h"
#include "engine/common/sha256.h"
#include "engine/common/version.h"
#include "engine/transient/rub_system.h"

namespace studyrun::study {

namespace {
constexpr size_t kMaxReportedCaseIssues = 20;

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
  // Keys of another kind than the case's (rotor.type, stator.type: each a
  // choice of the model's form) carry only their defaults here (validation
  // refused any other value): unset them so they hash and store as NULL.
  const auto& specs = model::ModelParameters();
  static const std::vector<size_t> choices = [&] {
    std::vector<size_t> found;
    for (const auto& spec : specs)
      if (spec.choice != model::kNoChoice && std::find(found.begin(), found.end(), spec.choice) == found.end())
        found.push_back(spec.choice);
    return found;
  }();
  thread_local std::vector<size_t> kind;  // by parameter index of the choice: the word it picks
  kind.resize(specs.size());
  for (size_t choice : choices) kind[choice] = model::KindIndex(specs[choice], std::get<std::string>(v[choice]));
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

namespace {
// Whether a stator type's degrees of freedom are a list of records (kDofList).
template <class Kind, class = void>
struct HasDofList : std::false_type {};
template <class Kind>
struct HasDofList<Kind, std::void_t<decltype(Kind::kDofList)>> : std::true_type {};
}  // namespace

// The model's rules, and what the study's analyses can hold of it: the
// transient's fixed-size state has room for kMaxTransientModes rotor modes
// and kMaxStatorDofs stator coordinates (a layer or a mode each); the
// analytic analysis has no such limit.
std::vector<model::ParameterIssue> Plan::CaseIssues(const model::ParameterSet& values) const {
  auto issues = model::ValidateParameters(values);
  if (!study_.transient || !issues.empty()) return issues;
  static const size_t modes = model::ParameterIndex("rotor.modes"), stator_type = model::ParameterIndex("stator.type");
  if (const auto* n = std::get_if<double>(&values[modes]); n && *n > transient::kMaxTransientModes)
    issues.push_back({modes, fmt::format("the transient analysis keeps at most {} modes, got {:g}",
                                         transient::kMaxTransientModes, *n)});
  // A stator type whose degrees of freedom are a list (its kDofList) holds
  // one coordinate per entry.
  static const auto dof_lists = [] {
    std::vector<std::pair<std::string_view, size_t>> lists;  // (type word, its list's parameter)
    model::ForEachKind<model::StatorKind>([&](auto, auto* kind) {
      using Kind = std::remove_pointer_t<decltype(kind)>;
      if constexpr (HasDofList<Kind>::value)
        lists.emplace_back(Kind::kWord, model::ParameterIndex("stator." + std::string(Kind::kDofList)));
    });
    return lists;
  }();
  const std::string& type = std::get<std::string>(values[stator_type]);
  for (const auto& [word, list] : dof_lists) {
    const auto* flat = std::get_if<std::vector<double>>(&values[list]);
    if (type != word || !flat) continue;
    const auto& spec = model::ModelParameters()[list];
    const size_t count = flat->size() / spec.fields.size();
    if (count > static_cast<size_t>(transient::kMaxStatorDofs))
      issues.push_back({list, fmt::format("the transient keeps at most {} stator {}, got {} (the analytic analysis "
                                          "alone takes any number)",
                                          transient::kMaxStatorDofs, spec.path.substr(spec.path.find('.') + 1), count)});
  }
  return issues;
}

// Whether every case passes the model's rules, checked on all cores with the
// runner's OpenMP runtime (one pool of threads per process): each thread
// reuses one parameter set and rewrites only the swept values.
bool Plan::AllCasesValid() const {
  const int threads = static_cast<int>(std::max<size_t>(1, std::min<size_t>(8, std::thread::hardware_concurrency())));
  std::atomic<bool> valid{true};
  const long long cases = static_cast<long long>(size_);
#pragma omp parallel num_threads(threads)
  {
    model::CaseValues values = Base();
#pragma omp for schedule(static, 256)
    for (long long i = 0; i < cases; ++i) {
      if (!valid.load(std::memory_order_relaxed)) continue;  // an OpenMP loop cannot break: the rest is skipped
      AssignAxes(static_cast<size_t>(i), values);
      if (!CaseIssues(values.model).empty()) valid = false;
    }
  }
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
  static const size_t mass = model::ParameterIndex("stator.mass"), damping = model::ParameterIndex("stator.damping");
  model::CaseValues c = Base();
  for (size_t i = 0; i < size_; ++i) {
    AssignAxes(i, c);
    const model::Model m = model::BuildValidModel(c.model);
    const model::StatorDescription stator = model::DescribeStator(m.stator);
    if (stator.form != model::StatorDescription::Form::kMassless || stator.damping != 0) continue;
    if (m.contact.friction_direction == model::FrictionDirection::kFixed) continue;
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

SourceMark Plan::MarkOf(size_t p) const {
  for (const auto* axes : {&study_.sample, &study_.zip, &study_.grid})  // a later axis of one parameter is refused
    for (const auto& axis : *axes)
      if (axis.parameter == p) return axis.mark;
  if (study_.base_marks[p]) return *study_.base_marks[p];
  const std::string_view path = model::ModelParameters()[p].path;
  if (auto g = study_.group_marks.find(std::string(path.substr(0, path.rfind('.')))); g != study_.group_marks.end())
    return g->second;  // a missing key of a written group (rotor.material)
  const SourceMark& section = study_.section_marks[static_cast<size_t>(SectionOf(model::ModelParameters()[p].path))];
  return section.line > 0 ? section : study_.section_marks[0];
}

std::string Plan::CaseContext(size_t i, const model::CaseValues& values) const {
  if (size_ <= 1) return std::string();
  std::string context = fmt::format(" (case {}:", i + 1);
  for (const SweepAxis* axis : swept_) context += fmt::format(" {}={}", axis->path, model::DisplayText(axis->ValueIn(values)));
  return context + ")";
}

void Plan::Validate() {
  // The common case, a valid study, is confirmed in parallel; the diagnostics
  // of an invalid one come from the sequential pass below, in plan order.
  if (size_ > 1 && AllCasesValid()) {
    CheckAnalysisNeeds();
    return;
  }
  std::vector<Diagnostic> diagnostics;
  std::set<std::string> seen;  // key + rule: each distinct issue reported once
  for (size_t i = 0; i < size_ && diagnostics.size() < kMaxReportedCaseIssues; ++i) {
    const model::CaseValues values = RawCase(i);
    for (const auto& issue : CaseIssues(values.model)) {
      const std::string key = model::StudyKey(model::ModelParameters()[issue.parameter]);
      if (!seen.insert(key + issue.message).second) continue;
      diagnostics.push_back({study_.file, MarkOf(issue.parameter), key, issue.message + CaseContext(i, values)});
    }
  }
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  CheckAnalysisNeeds();
}

}  // namespace studyrun::study
