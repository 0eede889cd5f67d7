#pragma once
// The registry of analysis settings: every key a study file may set below
// `analyses`, declared once with its kind, rule, unit, default and meaning,
// and where it lives in the analysis configs. It drives the study reader, the
// canonical text that enters every case's content hash, the JSON schema test
// and the README tables, as the parameter registry does for model keys: a
// setting cannot be read without also changing the hash.
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "engine/analytic/analysis.h"
#include "engine/analytic/modal_analysis.h"
#include "engine/analytic/static_deflection.h"
#include "engine/analytic/unbalance_response.h"
#include "engine/transient/config.h"

namespace studyrun::study {

struct Study;

enum class SettingKind {
  kNumber,        ///< a finite number obeying `check`
  kCount,         ///< a whole number in [0, max_count]
  kSpeeds,        ///< a list (any value form) of distinct speeds > 0 [rpm]
  kSpeedsFromRest,  ///< the same, from 0 (rest) upward: the modal analysis
  kSpeedProfile,  ///< {from_rpm, to_rpm}, both > 0
  kStartFrom,     ///< `default` or `analytic` (where transient runs start)
  kBoolean,       ///< true or false
  kUnbalances,    ///< a list of {location, magnitude, phase_deg} (analyses.unbalance)
  kProbes,        ///< a list of {location, angle_deg}
};

using SettingMember =
    std::variant<double analytic::AnalyticConfig::*, int analytic::AnalyticConfig::*, bool analytic::AnalyticConfig::*,
                 std::vector<double> analytic::AnalyticConfig::*, double transient::TransientConfig::*,
                 int transient::TransientConfig::*, std::vector<double> transient::TransientConfig::*,
                 std::optional<transient::SpeedProfile> transient::TransientConfig::*, bool transient::TransientConfig::*, std::optional<double> transient::TransientConfig::*,
                 std::vector<double> analytic::ModalConfig::*, int analytic::ModalConfig::*, bool analytic::ModalConfig::*,
                 std::vector<double> analytic::UnbalanceConfig::*,
                 std::vector<analytic::UnbalanceMass> analytic::UnbalanceConfig::*,
                 std::vector<analytic::UnbalanceProbe> analytic::UnbalanceConfig::*, bool analytic::StaticConfig::*>;

/// The config class a SettingMember points into.
template <class Member>
struct MemberOf;
template <class V, class C>
struct MemberOf<V C::*> {
  using Config = C;
};

/// The study's config of the analysis a member belongs to (it must be present).
template <class Member, class StudyT>
auto& ConfigOf(StudyT& study, Member) {
  using C = typename MemberOf<Member>::Config;
  if constexpr (std::is_same_v<C, analytic::AnalyticConfig>)
    return *study.analytic;
  else if constexpr (std::is_same_v<C, transient::TransientConfig>)
    return *study.transient;
  else if constexpr (std::is_same_v<C, analytic::UnbalanceConfig>)
    return *study.unbalance;
  else if constexpr (std::is_same_v<C, analytic::StaticConfig>)
    return *study.statics;
  else
    return *study.modal;
}

struct AnalysisSetting {
  std::string_view path;  ///< e.g. "analyses.transient.initial.eccentricity"
  SettingKind kind;
  bool (*check)(double);  ///< kNumber: the rule (nullptr = any finite number)
  std::string_view rule;  ///< the rule as the error message and README say it
  double max_count;       ///< kCount: largest value
  std::string_view unit, default_text, doc;
  std::string_view example;  ///< a valid value other than the default (YAML), for tests and docs
  SettingMember member;

  /// Its analysis: "analytic", "transient", "modal", "unbalance" or "static".
  std::string_view section() const;
  /// The path below its analysis section ("initial.eccentricity").
  std::string_view key() const;
};

/// All analysis settings, in canonical (hash) order.
const std::vector<AnalysisSetting>& AnalysisSettings();

/// The settings' values as canonical text (each "analytic.key=value" line):
/// with the model version, part of every case's content hash.
std::string AnalysesCanonicalText(const Study& study);

}  // namespace studyrun::study
