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
#include "engine/transient/config.h"

namespace studyrun::study {

struct Study;

enum class SettingKind {
  kNumber,        ///< a finite number obeying `check`
  kCount,         ///< a whole number in [0, max_count]
  kSpeeds,        ///< a list (any value form) of distinct speeds > 0 [rpm]
  kSpeedProfile,  ///< {from_rpm, to_rpm}, both > 0
};

using SettingMember =
    std::variant<double analytic::AnalyticConfig::*, int analytic::AnalyticConfig::*,
                 std::vector<double> analytic::AnalyticConfig::*, double transient::TransientConfig::*,
                 int transient::TransientConfig::*, std::vector<double> transient::TransientConfig::*,
                 std::optional<transient::SpeedProfile> transient::TransientConfig::*>;

/// Whether a SettingMember points into the analytic config (else the transient one).
template <class Member>
inline constexpr bool kAnalyticMember = std::is_same_v<Member, double analytic::AnalyticConfig::*> ||
                                        std::is_same_v<Member, int analytic::AnalyticConfig::*> ||
                                        std::is_same_v<Member, std::vector<double> analytic::AnalyticConfig::*>;

struct AnalysisSetting {
  std::string_view path;  ///< e.g. "analyses.transient.initial.eccentricity"
  SettingKind kind;
  bool (*check)(double);  ///< kNumber: the rule (nullptr = any finite number)
  std::string_view rule;  ///< the rule as the error message and README say it
  double max_count;       ///< kCount: largest value
  std::string_view unit, default_text, doc;
  std::string_view example;  ///< a valid value other than the default (YAML), for tests and docs
  SettingMember member;

  bool analytic() const { return path.rfind("analyses.analytic.", 0) == 0; }
  /// The path below its analysis section ("initial.eccentricity").
  std::string_view key() const;
};

/// All analysis settings, in canonical (hash) order.
const std::vector<AnalysisSetting>& AnalysisSettings();

/// The settings' values as canonical text (each "analytic.key=value" line):
/// with the model version, part of every case's content hash.
std::string AnalysesCanonicalText(const Study& study);

}  // namespace studyrun::study
