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
//   VisitChoice(name, E*, Field, alternatives...)  a choice of kind: the word
//       `name` (Words<E>) picks one alternative; alternative i is a callable
//       taking the archive that visits the fields of kind i. A field visited by
//       several alternatives (a beam's and a finite-element rotor's modes) is
//       one parameter that belongs to each of them.
#include <array>
#include <cstddef>
#include <string_view>

#include "engine/model/parameter_value.h"

namespace studyrun::model {

enum class Rule {
  kAny,          ///< any finite value
  kPositive,     ///< > 0
  kNonNegative,  ///< >= 0
};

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

}  // namespace studyrun::model
