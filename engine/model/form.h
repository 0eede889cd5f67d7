#pragma once
// The model's form: every typed model struct (model.h) lists its fields once,
// in a `template <class Archive> void Serialize(Archive* a)` member, the way
// Drake's settings structs do (drake/common/name_value.h). Each field comes
// with its name, unit, rule, default and meaning (a Field). One function,
// many archives: the parameter registry (parameters.cc: the study reader, the
// validation, the hash encoding, the `cases` columns, the README rows and the
// JSON schema all read it) and the builder of a typed model from a case's
// values (model.cc) are both archives that walk it. A field that is not in
// the form cannot be read, hashed or stored.
//
// An archive offers:
//   Visit(name, double*, Field)           a real number            (kReal)
//   Visit(name, int*, Field)              a whole number           (kInteger)
//   Visit(name, bool*, Field)             true or false            (kBoolean)
//   VisitWord(name, E*, Field)            one word of Words<E>     (kWord)
//   VisitPerMode(name, vector<double>*, Field)  a number or a list (kRealOrList)
//   VisitList(name, vector<T>*, Field)    records of T's fields    (kRecords)
//   VisitStruct(name, T*)                 T's fields below "name."
//   VisitKind(name, std::variant<Kinds...>*, Field)  a choice of kind: the
//       word `name` (one of Kinds::kWord) picks the alternative; each kind is a
//       struct with its own Serialize. A field visited by several kinds (a
//       beam's and a finite-element rotor's modes) is one parameter that
//       belongs to each of them.
#include <array>
#include <cstddef>
#include <limits>
#include <string_view>
#include <utility>
#include <variant>

#include "engine/model/parameter_value.h"

namespace studyrun::model {

/// A field's rule: the interval its values lie in, each end open or closed
/// (infinite ends: any finite value). One rule serves the reader, the
/// validation, the README's rule column, the `parameters` table and the JSON
/// schema.
struct Rule {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_closed = false;
  bool high_closed = false;

  static const Rule kAny;          ///< any finite value
  static const Rule kPositive;     ///< > 0
  static const Rule kNonNegative;  ///< >= 0
  /// [low, high), (low, high), ...: `closed` says which ends belong to it.
  static constexpr Rule Between(double low, bool low_closed, double high, bool high_closed) {
    return {low, high, low_closed, high_closed};
  }
  bool Holds(double x) const {
    return (low_closed ? x >= low : x > low) && (high_closed ? x <= high : x < high);
  }
  bool HasLow() const { return low > -std::numeric_limits<double>::infinity(); }
  bool HasHigh() const { return high < std::numeric_limits<double>::infinity(); }
  bool operator==(const Rule& o) const {
    return low == o.low && high == o.high && low_closed == o.low_closed && high_closed == o.high_closed;
  }
  bool operator!=(const Rule& o) const { return !(*this == o); }
};
inline constexpr Rule Rule::kAny{};
inline constexpr Rule Rule::kPositive{0, std::numeric_limits<double>::infinity(), false, false};
inline constexpr Rule Rule::kNonNegative{0, std::numeric_limits<double>::infinity(), true, false};

/// What a field is besides its name.
struct Field {
  std::string_view unit;     ///< SI unit, "" for dimensionless
  Rule rule = Rule::kAny;
  std::string_view doc;      ///< one line for the README, the schema and `parameters`
  ParameterValue fallback = {};  ///< default when absent; monostate = required (unless optional)
  bool optional = false;     ///< may stay unset without a default (derived from others when absent)
  std::string_view unset_text = {};  ///< an optional field's default column in the README ("contact_location")
};

/// The words of an enumeration, in the order of its values: Words<E>::kList.
/// ToString(E) and the study file's words are this one list.
template <class E>
struct Words;

/// The word of an enumeration's value.
template <class E>
constexpr std::string_view WordOf(E e) {
  return Words<E>::kList[static_cast<size_t>(e)];
}

/// The words of a choice of kind, in the order of its alternatives:
/// KindWords<std::variant<Kinds...>>::kList, each kind's own kWord.
template <class Variant>
struct KindWords;
template <class... Kinds>
struct KindWords<std::variant<Kinds...>> {
  static constexpr std::array<std::string_view, sizeof...(Kinds)> kList = {Kinds::kWord...};
};

/// The word of the kind a choice holds.
template <class... Kinds>
constexpr std::string_view WordOf(const std::variant<Kinds...>& kind) {
  return KindWords<std::variant<Kinds...>>::kList[kind.index()];
}

/// A holder of a choice of kind (its member `kind`, a std::variant) gives
/// As<Kind>(): the kind's fields, or nullptr when it holds another kind.
template <class Holder>
struct KindAccess {
  template <class Kind>
  const Kind* As() const {
    return std::get_if<Kind>(&static_cast<const Holder*>(this)->kind);
  }
  template <class Kind>
  Kind* As() {
    return std::get_if<Kind>(&static_cast<Holder*>(this)->kind);
  }
};

/// ForEachKind<Variant>(f): f(std::integral_constant<size_t, i>, Kind_i*) for
/// each alternative in index order, on a default value of it: how an archive
/// walks the fields of every kind of a choice.
template <class Variant, class F, size_t... I>
void ForEachKindImpl(F&& f, std::index_sequence<I...>) {
  (
      [&] {
        std::variant_alternative_t<I, Variant> kind{};
        f(std::integral_constant<size_t, I>{}, &kind);
      }(),
      ...);
}
template <class Variant, class F>
void ForEachKind(F&& f) {
  ForEachKindImpl<Variant>(std::forward<F>(f), std::make_index_sequence<std::variant_size_v<Variant>>{});
}

}  // namespace studyrun::model
