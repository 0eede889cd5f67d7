#include "engine/study/case_encoding.h"

#include <cstdint>
#include <cstring>

#include "engine/model/model.h"

namespace studyrun::study {

namespace {

// Tag of a value that the first release never wrote, followed by its index
// (so that no two assignments share their bytes).
constexpr char kIndexTag = static_cast<char>(0x80);
// Tag of a model parameter added after 244eeee (the form's later fields):
// its index counts from 0 at kReleasedParameters, apart from the settings'.
constexpr char kLaterParameterTag = static_cast<char>(0x81);

void PutDouble(std::string& bytes, double x) {
  if (x == 0) x = 0;  // -0 and 0 are one value
  uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
}

// Tag of a list of records whose record type gained fields after its
// release and that sets one of them (below).
constexpr char kWiderRecordsTag = static_cast<char>(0x82);

void PutValue(std::string& bytes, const model::ParameterValue& v);

// A list of records whose record gained fields after its release (a
// bearing's eight coefficients after its {location, stiffness, damping}):
// while every record leaves the later fields at their defaults it is
// written as the released records were, so every earlier case keeps its
// hash; otherwise whole, behind its own tag.
void PutRecords(std::string& bytes, const model::ParameterSpec& spec, const model::ParameterValue& v, size_t released) {
  const auto* flat = std::get_if<std::vector<double>>(&v);
  const size_t fields = spec.fields.size();
  if (!flat || released >= fields) return PutValue(bytes, v);
  std::vector<double> narrow;
  bool later_at_default = true;
  for (size_t i = 0; i < flat->size(); ++i) {
    const size_t f = i % fields;
    if (f < released)
      narrow.push_back((*flat)[i]);
    else if ((*flat)[i] != spec.fields[f].fallback.value_or(0))
      later_at_default = false;
  }
  if (later_at_default) return PutValue(bytes, narrow);
  bytes.push_back(kWiderRecordsTag);
  PutValue(bytes, v);
}

void PutValue(std::string& bytes, const model::ParameterValue& v) {
  bytes.push_back(static_cast<char>(v.index()));
  if (const auto* d = std::get_if<double>(&v)) {
    PutDouble(bytes, *d);
  } else if (const auto* w = std::get_if<std::string>(&v)) {
    PutDouble(bytes, static_cast<double>(w->size()));
    bytes += *w;
  } else if (const auto* l = std::get_if<std::vector<double>>(&v)) {
    PutDouble(bytes, static_cast<double>(l->size()));
    for (double x : *l) PutDouble(bytes, x);
  }
}

}  // namespace

void EncodeCase(const model::CaseValues& c, std::string& bytes) {
  const model::ParameterSet& values = c.model;
  const auto& specs = model::ModelParameters();
  static const size_t stator_type = model::ParameterIndex("stator.type");
  static const size_t stator_mass = model::ParameterIndex("stator.mass");
  for (size_t p = 0; p < values.size(); ++p) {
    const auto& v = values[p];
    if (p < model::kFirstReleaseParameters) {  // the first release: every parameter, set or not
      PutValue(bytes, v);
      continue;
    }
    if (!model::IsSet(v)) continue;  // a later parameter enters only when set
    if (p < model::kReleasedParameters) {
      // The stator type is always set (point_mass by default). A point-mass
      // stator with mass means what it meant in the first release and keeps
      // its hash; a massless one (since the stator types: Black's massless
      // stator in the transient too, no longer Yu et al.'s) and every other
      // type enter with the type.
      if (const auto* word = std::get_if<std::string>(&v);
          p == stator_type && word && *word == model::PointMassStator::kWord &&
          model::IsSet(values[stator_mass]) && std::get<double>(values[stator_mass]) > 0)
        continue;
      bytes.push_back(kIndexTag);
      PutDouble(bytes, static_cast<double>(p));
      PutRecords(bytes, specs[p], v, specs[p].released_fields);
      continue;
    }
    // Added to the form after 244eeee: it enters only when it differs from its
    // default, so that every earlier case, which had it at its default
    // implicitly, keeps its hash.
    if (v == specs[p].fallback) continue;
    bytes.push_back(kLaterParameterTag);
    PutDouble(bytes, static_cast<double>(p - model::kReleasedParameters));
    PutValue(bytes, v);
  }
  // The swept analysis settings. 244eeee held setting k after the model
  // parameters and tagged it with that index, ModelParameters().size() + k,
  // 40 + k then: kept so, whatever the form adds.
  for (size_t k = 0; k < c.settings.size(); ++k) {
    bytes.push_back(kIndexTag);
    PutDouble(bytes, static_cast<double>(model::kReleasedParameters + k));
    PutValue(bytes, c.settings[k]);
  }
}

}  // namespace studyrun::study
