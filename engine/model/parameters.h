#pragma once
// The registry of model parameters: every key a study file may set below
// `model`, with its kind, unit, default and physical rule. The study reader,
// the sweep axes, the per-case validation, the content hash and the columns of
// the `cases` view are all driven by this one table.
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "engine/model/parameter_value.h"

namespace studyrun::model {

enum class ParameterKind {
  kReal,        ///< a finite double
  kInteger,     ///< a whole number (stored as double)
  kWord,        ///< one of a fixed set of words
  kRealOrList,  ///< a finite double, or a list of them (e.g. one damping ratio per mode)
};

enum class Rule {
  kAny,          ///< any finite value
  kPositive,     ///< > 0
  kNonNegative,  ///< >= 0
};

/// Which rotor type a key belongs to (keys of the other type are refused).
enum class Applies { kAll, kJeffcott, kUniformBeam };
/// "all", or the rotor type's word ("jeffcott", "uniform_beam").
const char* ToString(Applies applies);
/// The rule as text: "> 0", ">= 0" or "".
const char* ToString(Rule rule);

struct ParameterSpec {
  std::string_view path;     ///< below `model`, e.g. "rotor.contact_location"
  ParameterKind kind;
  Rule rule;
  Applies applies;
  std::string_view unit;     ///< SI unit, "" for dimensionless
  std::string_view doc;      ///< one line for --help and the README
  ParameterValue fallback;   ///< default when absent; monostate = required (or optional, see below)
  bool optional = false;     ///< may stay unset without a default (e.g. imbalance location)
  std::vector<std::string_view> words = {};  ///< allowed words for kWord
};

/// All model parameters in their canonical order (the order of `cases` columns).
const std::vector<ParameterSpec>& ModelParameters();

/// Index of a parameter by path below `model`, or nullopt.
std::optional<size_t> FindParameter(std::string_view path);

/// Index of a parameter; throws std::logic_error for a path not in the registry
/// (a programming error, not an input error).
size_t ParameterIndex(std::string_view path);

/// SQL column name of a parameter: path with '.' replaced by '_'.
std::string ColumnName(const ParameterSpec& spec);

/// A full assignment of every parameter, indexed like ModelParameters().
using ParameterSet = std::vector<ParameterValue>;

}  // namespace studyrun::model
