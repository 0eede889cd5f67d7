#pragma once
// A model parameter's value as it comes from a study file: absent, a number, a
// word (an enumeration such as rotor.type) or a list of numbers (a per-mode
// damping ratio list).
#include <string>
#include <variant>
#include <vector>

namespace studyrun::model {

using ParameterValue = std::variant<std::monostate, double, std::string, std::vector<double>>;

inline bool IsSet(const ParameterValue& v) { return !std::holds_alternative<std::monostate>(v); }

/// Canonical text of a value: numbers with 17 significant digits (round-trip
/// exact), lists as JSON arrays. Used for content hashes and for list columns.
std::string CanonicalText(const ParameterValue& v);

/// Short human text of a value for messages and plan tables.
std::string DisplayText(const ParameterValue& v);

}  // namespace studyrun::model
