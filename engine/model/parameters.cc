#include "engine/model/parameters.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include <fmt/format.h>

#include "engine/model/model.h"

namespace studyrun::model {

namespace {

// The order of the parameters of 244eeee. It is the order of the hash
// encoding (a case's bytes, and the index tag of every parameter after the
// first release), so it is frozen: never reorder or edit it. A parameter
// added to the form is not listed here; it follows these, in form order.
constexpr std::array<std::string_view, kReleasedParameters> kEncodingOrder = {
    "rotor.type", "rotor.mass", "rotor.stiffness", "rotor.damping", "rotor.length", "rotor.diameter",
    "rotor.inner_diameter", "rotor.density", "rotor.youngs_modulus", "rotor.modes", "rotor.damping_ratio",
    "rotor.contact_location", "rotor.radius", "rotor.imbalance", "rotor.imbalance_location", "rotor.polar_inertia",
    "rotor.drive_torque", "stator.mass", "stator.stiffness", "stator.damping", "contact.clearance", "contact.friction",
    "contact.law", "contact.stiffness", "contact.damping", "contact.exponent", "contact.friction_direction",
    "contact.slip_velocity",
    // kFirstReleaseParameters: the finite-element rotor (schema step 5)
    "rotor.beam", "rotor.material.density", "rotor.material.youngs_modulus", "rotor.material.shear_modulus",
    "rotor.material.poisson_ratio", "rotor.sections", "rotor.disks", "rotor.bearings", "rotor.gyroscopic",
    // kFiniteElementParameters: the stator types (schema step 6)
    "stator.type", "stator.layers", "stator.modes"};

// Records that gained fields after their release, and how many they had
// then (frozen like the order above).
constexpr std::pair<std::string_view, size_t> kReleasedRecordFields[] = {{"rotor.bearings", 3}, {"rotor.disks", 4}};

std::optional<double> RecordFallback(const Field& f) {
  if (const auto* d = std::get_if<double>(&f.fallback)) return *d;
  return std::nullopt;
}

// The fields of one record type (a shaft section, a disk, ...).
class RecordLister {
 public:
  std::vector<RecordField> fields;
  void Visit(std::string_view name, double*, const Field& f) {
    fields.push_back({name, f.rule, false, f.unit, f.doc, RecordFallback(f)});
  }
  void Visit(std::string_view name, int*, const Field& f) {
    fields.push_back({name, f.rule, true, f.unit, f.doc, RecordFallback(f)});
  }
  template <size_t N>
  void VisitWordIndex(std::string_view name, double*, const std::array<std::string_view, N>& words, const Field& f) {
    Rule rule = Rule::Between(0, true, static_cast<double>(N) - 1, true);
    fields.push_back({name, rule, true, f.unit, f.doc, RecordFallback(f), {words.begin(), words.end()}});
  }
};

template <class E>
std::vector<std::string_view> WordList() {
  return {Words<E>::kList.begin(), Words<E>::kList.end()};
}

// Walks the form and lists its leaves as parameters, in visit order; a leaf
// that several kinds of one choice visit is one parameter of each of them.
class SpecLister {
 public:
  std::vector<ParameterSpec> specs;
  std::vector<std::string> layout;  // the path of every leaf visit, in order (the builder's walk)

  void Visit(std::string_view name, double*, const Field& f) { Add(name, ParameterKind::kReal, f); }
  void Visit(std::string_view name, int*, const Field& f) { Add(name, ParameterKind::kInteger, f); }
  void Visit(std::string_view name, bool*, const Field& f) { Add(name, ParameterKind::kBoolean, f); }
  void VisitPerMode(std::string_view name, std::vector<double>*, const Field& f) {
    Add(name, ParameterKind::kRealOrList, f);
  }
  template <class E>
  void VisitWord(std::string_view name, E*, const Field& f) {
    Add(name, ParameterKind::kWord, f).words = WordList<E>();
  }
  template <class T>
  void VisitList(std::string_view name, std::vector<T>*, const Field& f) {
    RecordLister record;
    T().Serialize(&record);
    Add(name, ParameterKind::kRecords, f).fields = record.fields;
  }
  template <class T>
  void VisitStruct(std::string_view name, T* x) {
    const std::string outer = prefix_;
    prefix_ += std::string(name) + ".";
    x->Serialize(this);
    prefix_ = outer;
  }
  template <class Variant>
  void VisitKind(std::string_view name, Variant*, const Field& f) {
    if (choice_ != kNoChoice) throw std::logic_error("the model's form nests a choice in a choice at " + prefix_);
    const auto& words = KindWords<Variant>::kList;
    Add(name, ParameterKind::kWord, f).words = {words.begin(), words.end()};
    choice_ = specs.size() - 1;
    ForEachKind<Variant>([&](auto index, auto* kind) {
      kind_ = static_cast<unsigned>(decltype(index)::value);
      kind->Serialize(this);
    });
    choice_ = kNoChoice;
  }

 private:
  ParameterSpec& Add(std::string_view name, ParameterKind kind, const Field& f) {
    const std::string path = prefix_ + std::string(name);
    layout.push_back(path);
    for (auto& spec : specs)
      if (spec.path == path) {  // a field shared by several kinds of the choice
        if (spec.kind != kind || spec.choice != choice_ || spec.unit != f.unit || spec.rule != f.rule)
          throw std::logic_error("the model's form describes " + path + " twice, differently");
        spec.kinds |= 1u << kind_;
        return spec;
      }
    ParameterSpec spec{path, kind, f.rule, f.unit, f.doc, f.fallback, f.optional, f.unset_text};
    spec.choice = choice_;
    spec.kinds = choice_ == kNoChoice ? ~0u : 1u << kind_;
    specs.push_back(std::move(spec));
    return specs.back();
  }

  std::string prefix_;
  size_t choice_ = kNoChoice;  // index in `specs` of the choice being walked
  unsigned kind_ = 0;
};

struct Registry {
  std::vector<ParameterSpec> specs;
  std::vector<size_t> layout;  // registry index of every leaf visit, in walk order
};

Registry BuildRegistry() {
  SpecLister lister;
  Model().Serialize(&lister);
  // The frozen encoding order first, then the form's later fields.
  std::vector<size_t> order;
  for (std::string_view path : kEncodingOrder) {
    size_t found = lister.specs.size();
    for (size_t i = 0; i < lister.specs.size(); ++i)
      if (lister.specs[i].path == path) found = i;
    if (found == lister.specs.size())
      throw std::logic_error("the model's form lacks " + std::string(path) + ", a released parameter");
    order.push_back(found);
  }
  for (size_t i = 0; i < lister.specs.size(); ++i)
    if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
  std::vector<size_t> position(order.size());
  for (size_t p = 0; p < order.size(); ++p) position[order[p]] = p;
  Registry r;
  for (size_t i : order) {
    ParameterSpec spec = lister.specs[i];
    if (spec.choice != kNoChoice) spec.choice = position[spec.choice];
    for (const auto& [path, released] : kReleasedRecordFields)
      if (spec.path == path) spec.released_fields = released;
    r.specs.push_back(std::move(spec));
  }
  for (const auto& path : lister.layout)
    for (size_t p = 0; p < r.specs.size(); ++p)
      if (r.specs[p].path == path) r.layout.push_back(p);
  return r;
}

const Registry& TheRegistry() {
  static const Registry registry = BuildRegistry();
  return registry;
}

}  // namespace

const std::vector<ParameterSpec>& ModelParameters() { return TheRegistry().specs; }

const std::vector<size_t>& FormLayout() { return TheRegistry().layout; }

size_t KindIndex(const ParameterSpec& choice, std::string_view word) {
  size_t i = 0;
  while (i < choice.words.size() && choice.words[i] != word) ++i;
  return i;
}

std::string AppliesText(const ParameterSpec& spec) {
  if (spec.choice == kNoChoice) return "all";
  std::string out;
  const auto& words = ModelParameters()[spec.choice].words;
  for (size_t w = 0; w < words.size(); ++w)
    if (spec.BelongsTo(w)) out += (out.empty() ? "" : ", ") + std::string(words[w]);
  return out;
}

std::string ValueText(const ParameterSpec& spec, const ParameterValue& value, bool display) {
  const auto* flat = std::get_if<std::vector<double>>(&value);
  if (spec.kind != ParameterKind::kRecords || !flat) return display ? DisplayText(value) : CanonicalText(value);
  const size_t fields = spec.fields.size();
  std::string out = "[";
  // A field added after the record's release shows only when a record sets
  // it: every earlier case's text stays as it was.
  std::vector<bool> shown(fields, true);
  for (size_t f = spec.released_fields; f < fields; ++f) {
    shown[f] = false;
    for (size_t r = 0; r * fields < flat->size(); ++r)
      if ((*flat)[r * fields + f] != spec.fields[f].fallback.value_or(0)) shown[f] = true;
  }
  for (size_t r = 0; r * fields < flat->size(); ++r) {
    out += r ? ",{" : "{";
    bool first = true;
    for (size_t f = 0; f < fields; ++f) {
      if (!shown[f]) continue;
      const double x = (*flat)[r * fields + f];
      const auto& words = spec.fields[f].words;
      if (!words.empty() && x >= 0 && x < static_cast<double>(words.size()))
        out += fmt::format("{}\"{}\":\"{}\"", first ? "" : ",", spec.fields[f].name, words[static_cast<size_t>(x)]);
      else
        out += fmt::format(display ? "{}\"{}\":{:g}" : "{}\"{}\":{}", first ? "" : ",", spec.fields[f].name, x);
      first = false;
    }
    out += "}";
  }
  return out + "]";
}

std::string UnitSuffix(std::string_view unit) {
  if (unit.empty() || unit == "-" || unit.find(" or ") != std::string_view::npos) return {};
  std::string out = "_";
  for (char c : unit) {
    if (c == '/')
      out += "_per_";
    else if (c == ' ')
      out += '_';
    else if (c != '^')
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

bool IsReaderWrittenField(const ParameterSpec& spec, std::string_view field) {
  return spec.FieldIndex("table_rows") >= 0 && (field == "table_rows" || field == "speed_rpm" || field == "hold");
}

std::vector<TableKey> TableKeys(const ParameterSpec& spec) {
  if (spec.FieldIndex("table_rows") < 0) return {};
  return {{"speeds_rpm", "rpm",
           "a table against running speed: its speeds, strictly increasing; each coefficient then a number or a list of "
           "one value per speed (PCHIP between them)"},
          {"extrapolate", "",
           "outside the table's speeds: refuse (default) or hold (the end rows' values)"}};
}

int ParameterSpec::FieldIndex(std::string_view name) const {
  for (size_t f = 0; f < fields.size(); ++f)
    if (fields[f].name == name) return static_cast<int>(f);
  return -1;
}

std::string ToString(const Rule& rule) {
  if (!rule.HasHigh()) {
    if (!rule.HasLow()) return "";
    return fmt::format("{} {:g}", rule.low_closed ? ">=" : ">", rule.low);
  }
  if (!rule.HasLow()) return fmt::format("{} {:g}", rule.high_closed ? "<=" : "<", rule.high);
  return fmt::format("in {}{:g}, {:g}{}", rule.low_closed ? "[" : "(", rule.low, rule.high, rule.high_closed ? "]" : ")");
}

std::optional<size_t> FindParameter(std::string_view path) {
  // Looked up once per parameter per case when a model is built: hashed.
  static const std::unordered_map<std::string_view, size_t> index = [] {
    std::unordered_map<std::string_view, size_t> m;
    const auto& specs = ModelParameters();
    for (size_t i = 0; i < specs.size(); ++i) m.emplace(specs[i].path, i);
    return m;
  }();
  if (auto it = index.find(path); it != index.end()) return it->second;
  return std::nullopt;
}

size_t ParameterIndex(std::string_view path) {
  if (auto i = FindParameter(path)) return *i;
  throw std::logic_error("no model parameter " + std::string(path));
}

std::string StudyKey(const ParameterSpec& spec) {
  return spec.path == kMoreContacts ? "model.contacts" : "model." + spec.path;
}

std::string ContactEntryKey(std::string_view field) {
  constexpr std::string_view kStator = "stator_";
  return field.substr(0, kStator.size()) == kStator ? "stator." + std::string(field.substr(kStator.size())) : std::string(field);
}

std::string ContactRecordField(std::string_view key) {
  constexpr std::string_view kStator = "stator.";
  return key.substr(0, kStator.size()) == kStator ? "stator_" + std::string(key.substr(kStator.size())) : std::string(key);
}

std::string ColumnName(const ParameterSpec& spec) { return ColumnName(spec.path); }

std::string ColumnName(std::string_view path) {
  std::string name;
  for (char c : path) {
    if (c == ']') continue;
    name += c == '.' || c == '[' ? '_' : c;
  }
  return name;
}

}  // namespace studyrun::model
