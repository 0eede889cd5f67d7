#pragma once
// A study as read from its file: the base model, the analyses to run and the
// sweep axes. Reading validates every key and value (see study_reader.h).
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/analytic/analysis.h"
#include "engine/analytic/modal_analysis.h"
#include "engine/analytic/static_deflection.h"
#include "engine/analytic/unbalance_response.h"
#include "engine/model/parameters.h"
#include "engine/study/diagnostics.h"
#include "engine/study/sampling.h"
#include "engine/transient/config.h"

namespace studyrun::study {

/// Most cases a study may plan (refused at read time, before any list is expanded).
inline constexpr size_t kMaxCases = 100'000'000;
/// Most time-history points stored per transient run (analyses.transient.store_series).
inline constexpr int kMaxSeriesPoints = 100'000;

/// An analysis setting swept like a model parameter (analyses.transient.initial.*):
/// a case holds its value in CaseValues::settings, at its place in
/// Study::setting_axes.
struct SettingAxis {
  std::string path;                              ///< "analyses.transient.initial.eccentricity"
  double transient::TransientConfig::*member;    ///< where a case's value goes (nullptr for a switch)
  /// A swept switch instead (analyses.transient.initial.from: the value 1 is
  /// `analytic`, 0 `default`); nullptr for a number.
  bool transient::TransientConfig::*flag = nullptr;
};

/// SweepAxis::parameter of an axis that sweeps an analysis setting.
inline constexpr size_t kSettingAxis = static_cast<size_t>(-1);

struct SweepAxis {
  size_t parameter;                          ///< index into model::ModelParameters(), or kSettingAxis
  std::vector<model::ParameterValue> values;
  SourceMark mark;                           ///< where the axis is written
  /// For a field of a list of records (model.rotor.disks[0].mass): its offset
  /// in the flat list; -1 when the axis is the whole parameter.
  int element = -1;
  std::string path;                          ///< below `model`: "rotor.modes", "rotor.disks[0].mass"
  SourceMark values_mark;                    ///< where its values are written
  /// A swept analysis setting: its place in Study::setting_axes and in a
  /// case's CaseValues::settings; -1 for a model parameter.
  int setting = -1;

  bool IsSetting() const { return setting >= 0; }
  /// The key as the study file writes it: model.<path>, or analyses.<path>
  /// for a swept setting.
  std::string Key() const { return (IsSetting() ? "analyses." : "model.") + path; }
  /// Whether two axes sweep the same value (one parameter, field or setting).
  bool SameTarget(const SweepAxis& o) const {
    return parameter == o.parameter && element == o.element && setting == o.setting;
  }
  /// The axis's value in a case.
  model::ParameterValue ValueIn(const model::CaseValues& c) const {
    if (IsSetting()) return c.settings[static_cast<size_t>(setting)];
    if (element < 0) return c.model[parameter];
    return std::get<std::vector<double>>(c.model[parameter])[static_cast<size_t>(element)];
  }
  /// Writes one of the axis's values into a case.
  void AssignInto(model::CaseValues& c, const model::ParameterValue& x) const {
    if (IsSetting())
      c.settings[static_cast<size_t>(setting)] = std::get<double>(x);
    else if (element < 0)
      c.model[parameter] = x;
    else
      std::get<std::vector<double>>(c.model[parameter])[static_cast<size_t>(element)] = std::get<double>(x);
  }
};

/// A space-filling design (sweep.sample). Its axes are held in Study::sample
/// as value lists of equal length (one value per design point), varied
/// together like zip axes; this keeps how they were drawn.
struct SampleDesign {
  SampleMethod method = SampleMethod::kSobol;
  size_t count = 0;  ///< as written (saltelli: the base count N)
  uint64_t seed = 0;
  struct Range {
    double low = 0, high = 0;
    bool log_scale = false;
  };
  std::vector<Range> ranges;  ///< one per axis of Study::sample, in its order
  SourceMark mark;            ///< where sweep.sample is written
};

/// sweep.refine: locate the boundaries between regimes along one axis, in
/// rounds after the plan's cases are done (engine/run/refine.h).
struct RefineSpec {
  std::string axis;       ///< "analyses.transient.speeds_rpm"
  double tolerance = 0;   ///< axis units: each boundary bracketed at least this tightly
  size_t max_runs = 0;    ///< runs the refinement may add over the whole study
  SourceMark mark;
};

struct Study {
  std::string file;         ///< path as given
  std::string text;         ///< the file's full text (stored with the run)
  std::string name;         ///< [a-z0-9_-]+
  std::string description;
  model::ParameterSet base;                  ///< model parameters outside the sweep
  std::vector<double> base_settings;         ///< the study's own value of each swept setting (setting_axes order)
  std::vector<std::optional<SourceMark>> base_marks;  ///< where each was written
  std::array<SourceMark, 4> section_marks{};  ///< model, rotor, stator, contact (for missing keys)
  /// Where each group of model keys is written ("rotor.material"), for its missing keys.
  std::map<std::string, SourceMark> group_marks;
  std::optional<analytic::AnalyticConfig> analytic;
  std::optional<transient::TransientConfig> transient;
  std::optional<analytic::ModalConfig> modal;
  std::optional<analytic::UnbalanceConfig> unbalance;
  std::optional<analytic::StaticConfig> statics;  ///< analyses.static
  std::vector<SettingAxis> setting_axes;     ///< swept analysis settings, in the order of their values in a case
  std::vector<SweepAxis> grid;               ///< Cartesian product, in file order
  std::vector<SweepAxis> zip;                ///< equal lengths, varied together
  /// sweep.sample: the design's points, one value per point on each axis;
  /// a product with grid and zip (the design outermost, so that raising a
  /// Sobol count appends cases after the earlier ones).
  std::vector<SweepAxis> sample;
  std::optional<SampleDesign> design;
  std::optional<RefineSpec> refine;
  /// Where each analysis setting is written, by key path ("analyses.transient.duration_s").
  std::map<std::string, SourceMark> setting_marks;
  /// Mark of a setting, or of its analysis section when it is not written.
  SourceMark SettingMark(const std::string& key) const;
};

}  // namespace studyrun::study
