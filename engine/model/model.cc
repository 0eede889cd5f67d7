#include "engine/model/model.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/model/bearing_coefficients.h"
#include "engine/model/disk_geometry.h"
#include "engine/model/fe_rotor.h"

namespace studyrun::model {

const char* ToString(BeamTheory b) { return WordOf(b).data(); }
const char* ToString(ContactLaw l) { return WordOf(l).data(); }
const char* ToString(FrictionDirection d) { return WordOf(d).data(); }
KindIssues NestedStator::Check() const {
  if (layers.empty()) return {{"layers", "must list at least one layer"}};
  return {};
}

KindIssues ModalStator::Check() const {
  if (modes.empty()) return {{"modes", "must list at least one mode"}};
  return {};
}

KindIssues SealStator::Check() const {
  if (!(mass > 0))
    return {{"mass", fmt::format("a seal ring has its mass: must be > 0, got {:g} (a massless stator is point_mass "
                                 "with mass 0)",
                                 mass)}};
  return {};
}

ParameterSet DefaultParameters() {
  ParameterSet values;
  for (const auto& spec : ModelParameters()) values.push_back(spec.fallback);
  return values;
}

namespace {

// Most shaft elements a finite-element rotor may have in all: the modal
// analysis solves the full model densely, O(dofs^3).
constexpr double kMaxElements = 500;

std::string CheckNumber(const Rule& rule, bool integer, double x) {
  if (!std::isfinite(x)) return fmt::format("must be a finite number, got {}", x);
  if (integer && x != std::floor(x)) return fmt::format("must be a whole number, got {:g}", x);
  if (!rule.Holds(x)) return fmt::format("must be {}, got {:g}", ToString(rule), x);
  return {};
}
std::string CheckNumber(const ParameterSpec& spec, double x) {
  return CheckNumber(spec.rule, spec.kind == ParameterKind::kInteger, x);
}

}  // namespace

std::string CheckField(const RecordField& field, double x) { return CheckNumber(field.rule, field.integer, x); }

std::string CheckValue(const ParameterSpec& spec, const ParameterValue& v) {
  switch (spec.kind) {
    case ParameterKind::kBoolean: {
      const auto* d = std::get_if<double>(&v);
      if (!d || (*d != 0 && *d != 1)) return "must be true or false";
      return {};
    }
    case ParameterKind::kRecords: {
      const auto* l = std::get_if<std::vector<double>>(&v);
      if (!l || l->size() % spec.fields.size() != 0) return "must be a list of maps";
      const size_t n = spec.fields.size();
      for (size_t i = 0; i < l->size(); ++i)
        if (auto m = CheckField(spec.fields[i % n], (*l)[i]); !m.empty())
          return fmt::format("entry {}: {} {}", i / n + 1, spec.fields[i % n].name, m);
      return {};
    }
    case ParameterKind::kWord: {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) return "must be one of its words, got a number or list";
      for (auto w : spec.words)
        if (w == *s) return {};
      std::string options;
      for (auto w : spec.words) options += (options.empty() ? "" : ", ") + std::string(w);
      return fmt::format("unknown value '{}' (allowed: {})", *s, options);
    }
    case ParameterKind::kReal:
    case ParameterKind::kInteger: {
      const auto* d = std::get_if<double>(&v);
      if (!d) return "must be a number";
      return CheckNumber(spec, *d);
    }
    case ParameterKind::kRealOrList: {
      if (const auto* d = std::get_if<double>(&v)) return CheckNumber(spec, *d);
      const auto* l = std::get_if<std::vector<double>>(&v);
      if (!l) return "must be a number or a list of numbers";
      if (l->empty()) return "must not be an empty list";
      for (double x : *l)
        if (auto m = CheckNumber(spec, x); !m.empty()) return "list element " + m;
      return {};
    }
  }
  return {};
}

namespace {

// Registry indices of the keys the rules between keys read and report on,
// looked up once (a case builds its model by walking the form, not by key).
struct Index {
  size_t rotor_contact_location = ParameterIndex("rotor.contact_location");
  size_t rotor_damping_ratio = ParameterIndex("rotor.damping_ratio");
  size_t rotor_diameter = ParameterIndex("rotor.diameter");
  size_t rotor_imbalance_location = ParameterIndex("rotor.imbalance_location");
  size_t rotor_inner_diameter = ParameterIndex("rotor.inner_diameter");
  size_t rotor_length = ParameterIndex("rotor.length");
  size_t rotor_modes = ParameterIndex("rotor.modes");
  size_t rotor_material_shear_modulus = ParameterIndex("rotor.material.shear_modulus");
  size_t rotor_material_poisson_ratio = ParameterIndex("rotor.material.poisson_ratio");
  size_t rotor_sections = ParameterIndex("rotor.sections");
  size_t rotor_disks = ParameterIndex("rotor.disks");
  size_t rotor_bearings = ParameterIndex("rotor.bearings");
  size_t rotor_seals = ParameterIndex("rotor.seals");
};
const Index& I() {
  static const Index index;
  return index;
}

double Real(const ParameterSet& v, size_t index) {
  const auto& x = v[index];
  return std::holds_alternative<double>(x) ? std::get<double>(x) : 0.0;
}

}  // namespace

namespace {

// The records of a kRecords value, as rows of its fields.
std::vector<std::vector<double>> Records(const ParameterSet& v, size_t index) {
  std::vector<std::vector<double>> rows;
  const auto* flat = std::get_if<std::vector<double>>(&v[index]);
  const size_t n = ModelParameters()[index].fields.size();
  if (!flat) return rows;
  for (size_t r = 0; r * n < flat->size(); ++r) rows.emplace_back(flat->begin() + r * n, flat->begin() + (r + 1) * n);
  return rows;
}

// The finite-element rotor's rules between its keys (each key's own kind and
// sign were checked before).
void CheckFiniteElementRotor(const ParameterSet& v, std::vector<ParameterIssue>& issues) {
  const size_t before = issues.size();
  const bool has_g = IsSet(v[I().rotor_material_shear_modulus]), has_nu = IsSet(v[I().rotor_material_poisson_ratio]);
  if (has_g == has_nu)
    issues.push_back({has_g ? I().rotor_material_poisson_ratio : I().rotor_material_shear_modulus,
                      has_g ? "give exactly one of rotor.material.shear_modulus and rotor.material.poisson_ratio, not both"
                            : "is required, or rotor.material.poisson_ratio instead (exactly one of the two)"});
  const auto sections = Records(v, I().rotor_sections);
  if (sections.empty()) issues.push_back({I().rotor_sections, "must list at least one shaft section"});
  double elements = 0;
  for (size_t s = 0; s < sections.size(); ++s) {
    elements += sections[s][3];
    if (sections[s][2] >= sections[s][1])
      issues.push_back({I().rotor_sections, fmt::format("entry {}: inner_diameter ({:g}) must be < diameter ({:g})", s + 1,
                                                        sections[s][2], sections[s][1])});
  }
  if (elements > kMaxElements)
    issues.push_back({I().rotor_sections, fmt::format("has {:.0f} elements in all, more than {:.0f}", elements, kMaxElements)});
  if (issues.size() > before) return;
  const FiniteElementRotor fe = *BuildValidModel(v).rotor.As<FiniteElementRotor>();
  const double length = fe.Length(), tolerance = 1e-9 * length;
  auto on_shaft = [&](double z) { return z >= -tolerance && z <= length + tolerance; };
  auto check_location = [&](size_t key, const char* what, size_t entry, double z) {
    if (!on_shaft(z))
      issues.push_back({key, fmt::format("{}{}: location {:g} m lies outside the shaft, [0, {:g}] m",
                                         what, entry ? fmt::format(" {}", entry) : "", z, length)});
  };
  for (size_t d = 0; d < fe.disks.size(); ++d) check_location(I().rotor_disks, "entry", d + 1, fe.disks[d].location);
  for (size_t b = 0; b < fe.bearings.size(); ++b) check_location(I().rotor_bearings, "entry", b + 1, fe.bearings[b].location);
  for (size_t b = 0; b < fe.seals.size(); ++b) check_location(I().rotor_seals, "entry", b + 1, fe.seals[b].location);
  for (size_t b = 0; b < fe.bearings.size(); ++b)
    if (auto rule = CheckCoefficientForms(fe.bearings[b]); !rule.empty())
      issues.push_back({I().rotor_bearings, fmt::format("entry {}: {}", b + 1, rule)});
  // A pedestal is a mass on its own spring to ground: both > 0 (a massless
  // one is a spring in series, which the bearing's coefficients can hold).
  for (size_t b = 0; b < fe.bearings.size(); ++b) {
    const Bearing& p = fe.bearings[b];
    if (p.HasPedestal() && !(p.pedestal_mass > 0 && p.pedestal_stiffness > 0))
      issues.push_back({I().rotor_bearings,
                        fmt::format("entry {}: a pedestal needs pedestal_mass > 0 and pedestal_stiffness > 0, got {:g} kg "
                                    "and {:g} N/m (a massless pedestal is a spring in series: fold it into the bearing's "
                                    "coefficients)",
                                    b + 1, p.pedestal_mass, p.pedestal_stiffness)});
  }
  for (size_t b = 0; b < fe.seals.size(); ++b)
    if (fe.seals[b].HasPedestal())
      issues.push_back({I().rotor_seals, fmt::format("entry {}: a seal sits in the casing: it takes no pedestal", b + 1)});
  // The disks as written (the built model has their geometry's inertias).
  const auto disk_rows = Records(v, I().rotor_disks);
  for (size_t d = 0; d < disk_rows.size(); ++d) {
    const auto& row = disk_rows[d];
    const Disk written{row[0], row[1], row[2], row[3], row[4], row[5], row[6], row[7]};
    if (auto rule = CheckDiskForms(written); !rule.empty())
      issues.push_back({I().rotor_disks, fmt::format("entry {}: {}", d + 1, rule)});
  }
  for (size_t b = 0; b < fe.seals.size(); ++b)
    if (auto rule = CheckCoefficientForms(fe.seals[b]); !rule.empty())
      issues.push_back({I().rotor_seals, fmt::format("entry {}: {}", b + 1, rule)});
  if (!on_shaft(fe.contact_location))
    issues.push_back({I().rotor_contact_location,
                      fmt::format("must lie on the shaft, 0 <= b <= {:g} m, got {:g}", length, fe.contact_location)});
  if (!on_shaft(fe.imbalance_location))
    issues.push_back({I().rotor_imbalance_location,
                      fmt::format("must lie on the shaft, 0 <= z <= {:g} m, got {:g}", length, fe.imbalance_location)});
  if (issues.size() > before) return;
  const FeMesh mesh = BuildMesh(fe);
  if (auto rule = CheckSupports(fe, mesh); !rule.empty()) issues.push_back({I().rotor_bearings, rule});
  if (auto rule = CheckModeCount(fe, mesh); !rule.empty()) issues.push_back({I().rotor_modes, rule});
}

// The rules of the contacts after the first that their fields' rules
// cannot say: a Jeffcott rotor has one point to touch; a contact lies on the
// rotor; its stator's type's own rules; two contacts do not share a place.
void CheckMoreContacts(const Model& m, size_t key, std::vector<ParameterIssue>& issues) {
  if (m.more_contacts.empty()) return;
  if (m.rotor.As<JeffcottRotor>()) {
    issues.push_back({key, "a Jeffcott rotor is one point: it has one contact (model.contacts lists one entry)"});
    return;
  }
  double length = 0, first = 0;
  if (const auto* beam = m.rotor.As<UniformBeamRotor>()) length = beam->length, first = beam->contact_location;
  if (const auto* fe = m.rotor.As<FiniteElementRotor>()) length = fe->Length(), first = fe->contact_location;
  std::vector<double> places = {first};
  for (size_t c = 0; c < m.more_contacts.size(); ++c) {
    const ContactRecord& r = m.more_contacts[c];
    const std::string entry = fmt::format("contacts[{}]", c + 1);
    const bool beam = m.rotor.As<UniformBeamRotor>() != nullptr;
    if (beam ? !(r.location > 0 && r.location < length) : !(r.location >= 0 && r.location <= length * (1 + 1e-9)))
      issues.push_back({key, fmt::format("{}.location: must lie on the rotor, {} b {} {:g} m, got {:g}", entry,
                                         beam ? "0 <" : "0 <=", beam ? "<" : "<=", length, r.location)});
    for (double p : places)
      if (std::abs(p - r.location) <= 1e-9 * length)
        issues.push_back({key, fmt::format("{}.location: another contact sits at {:g} m already (one contact per place)",
                                           entry, r.location)});
    places.push_back(r.location);
    const Stator stator = SiteOf(r).stator;
    for (const auto& issue : std::visit([](const auto& kind) { return kind.Check(); }, stator.kind))
      issues.push_back({key, fmt::format("{}.stator.{}: {}", entry, issue.key, issue.message)});
  }
}

// The stator type's own rules (its Check), reported on its keys.
void CheckStator(const Stator& s, std::vector<ParameterIssue>& issues) {
  for (const auto& issue : std::visit([](const auto& kind) { return kind.Check(); }, s.kind))
    issues.push_back({ParameterIndex("stator." + std::string(issue.key)), issue.message});
}

}  // namespace

std::vector<ParameterIssue> ValidateParameters(const ParameterSet& values) {
  std::vector<ParameterIssue> issues;
  const auto& specs = ModelParameters();
  for (size_t i = 0; i < specs.size(); ++i) {
    const auto& spec = specs[i];
    const bool set = IsSet(values[i]);
    // A key of another kind (rotor or stator type) than its case's.
    if (spec.choice != kNoChoice) {
      if (const auto* kind = std::get_if<std::string>(&values[spec.choice]);
          kind && !spec.BelongsTo(KindIndex(specs[spec.choice], *kind))) {
        if (set && !(values[i] == spec.fallback)) {
          const std::string_view family = std::string_view(specs[spec.choice].path).substr(0, specs[spec.choice].path.find('.'));
          issues.push_back({i, fmt::format("applies to {} type {}, not {}", family, AppliesText(spec), *kind)});
        }
        continue;
      }
    }
    if (!set) {
      if (!spec.optional) issues.push_back({i, "is required"});
      continue;
    }
    if (auto m = CheckValue(spec, values[i]); !m.empty()) issues.push_back({i, m});
  }
  if (!issues.empty()) return issues;

  // Cross-parameter rules, on the typed model (every key's kind and sign hold).
  const Model typed = BuildValidModel(values);
  const bool beam = typed.rotor.As<UniformBeamRotor>() != nullptr;
  const bool fe = typed.rotor.As<FiniteElementRotor>() != nullptr;
  if (beam) {
    const double length = Real(values, I().rotor_length);
    const double diameter = Real(values, I().rotor_diameter);
    const double inner = Real(values, I().rotor_inner_diameter);
    const double b = Real(values, I().rotor_contact_location);
    if (inner >= diameter)
      issues.push_back({I().rotor_inner_diameter,
                        fmt::format("must be < rotor.diameter ({:g}), got {:g}", diameter, inner)});
    if (!(b > 0 && b < length))
      issues.push_back({I().rotor_contact_location,
                        fmt::format("must lie on the rotor, 0 < b < length ({:g}), got {:g}", length, b)});
    const auto& u = values[I().rotor_imbalance_location];
    if (IsSet(u) && !(std::get<double>(u) < length))
      issues.push_back({I().rotor_imbalance_location,
                        fmt::format("must lie on the rotor, 0 < z < length ({:g}), got {:g}", length, std::get<double>(u))});
  }
  if (fe) CheckFiniteElementRotor(values, issues);
  CheckStator(typed.stator, issues);
  CheckMoreContacts(typed, ParameterIndex(kMoreContacts), issues);
  if (beam || fe) {
    const double modes = Real(values, I().rotor_modes);
    const auto& zeta = values[I().rotor_damping_ratio];
    if (const auto* l = std::get_if<std::vector<double>>(&zeta); l && l->size() != static_cast<size_t>(modes))
      issues.push_back({I().rotor_damping_ratio,
                        fmt::format("a list must have one value per mode: rotor.modes = {:g}, list has {}", modes, l->size())});
  }
  return issues;
}

Model BuildModel(const ParameterSet& values) {
  if (auto issues = ValidateParameters(values); !issues.empty()) {
    const auto& spec = ModelParameters()[issues.front().parameter];
    throw std::invalid_argument(fmt::format("{}: {}", StudyKey(spec), issues.front().message));
  }
  return BuildValidModel(values);
}

namespace {

// Builds a typed model from a case's values by walking the form (form.h):
// the i-th leaf visited reads the registry slot FormLayout()[i]. Every kind
// of a choice is walked (the layout holds them all); the model keeps the case's own.
class SetReader {
 public:
  explicit SetReader(const ParameterSet& values) : values_(values), layout_(FormLayout()) {}

  void Visit(std::string_view, double* x, const Field& f) {
    const auto& v = Next();
    // An optional key left unset reads as NaN: Finish derives it.
    *x = std::holds_alternative<double>(v) ? std::get<double>(v) : f.optional ? NAN : 0.0;
  }
  void Visit(std::string_view, int* x, const Field&) {
    const auto& v = Next();
    *x = std::holds_alternative<double>(v) ? static_cast<int>(std::get<double>(v)) : 0;
  }
  void Visit(std::string_view, bool* x, const Field&) {
    const auto& v = Next();
    *x = std::holds_alternative<double>(v) && std::get<double>(v) != 0;
  }
  // One value for every mode reads as a list of one (Finish repeats it).
  void VisitPerMode(std::string_view, std::vector<double>* x, const Field&) {
    const auto& v = Next();
    if (const auto* l = std::get_if<std::vector<double>>(&v))
      *x = *l;
    else if (const auto* d = std::get_if<double>(&v))
      x->assign(1, *d);
    else
      x->clear();
  }
  template <class E>
  void VisitWord(std::string_view, E* x, const Field&) {
    if (const auto* w = std::get_if<std::string>(&Next())) *x = FromWord<E>(*w);
  }
  template <class T>
  void VisitList(std::string_view, std::vector<T>* x, const Field&) {
    x->clear();
    const auto* flat = std::get_if<std::vector<double>>(&Next());
    if (!flat) return;
    RecordReader record{flat->data(), flat->data() + flat->size()};
    while (record.at < record.end) x->emplace_back().Serialize(&record);
  }
  template <class T>
  void VisitStruct(std::string_view, T* x) {
    x->Serialize(this);
  }
  // Every kind's fields are walked (the layout holds them all); the case's
  // own kind is kept.
  template <class Variant>
  void VisitKind(std::string_view, Variant* x, const Field&) {
    const auto* word = std::get_if<std::string>(&Next());
    const auto& words = KindWords<Variant>::kList;
    size_t chosen = 0;  // an unknown word was refused by the key's own rule
    while (word && chosen < words.size() && words[chosen] != *word) ++chosen;
    ForEachKind<Variant>([&](auto index, auto* kind) {
      kind->Serialize(this);
      if (index == chosen) x->template emplace<decltype(index)::value>(std::move(*kind));
    });
  }

 private:
  // The fields of one record, in form order, from a flat list.
  struct RecordReader {
    const double* at;
    const double* end;
    void Visit(std::string_view, double* x, const Field&) { *x = *at++; }
    void Visit(std::string_view, int* x, const Field&) { *x = static_cast<int>(*at++); }
    template <size_t N>
    void VisitWordIndex(std::string_view, double* x, const std::array<std::string_view, N>&, const Field&) { *x = *at++; }
  };
  template <class E>
  static E FromWord(const std::string& word) {
    for (size_t i = 0; i < Words<E>::kList.size(); ++i)
      if (Words<E>::kList[i] == word) return static_cast<E>(i);
    return E{};  // refused by the key's own rule before a model is built
  }
  const ParameterValue& Next() { return values_[layout_[next_++]]; }

  const ParameterSet& values_;
  const std::vector<size_t>& layout_;
  size_t next_ = 0;
};

// One value per mode from one for every mode.
void PerMode(std::vector<double>& zeta, int modes) {
  if (zeta.size() == 1 && modes > 1) zeta.assign(static_cast<size_t>(modes), zeta.front());
}

// A tabulated bearing or seal comes as R records, one per row (model.h,
// Bearing): folded into the first, which keeps the first row's values.
void FoldTables(std::vector<Bearing>& list) {
  std::vector<Bearing> out;
  for (size_t i = 0; i < list.size();) {
    Bearing b = list[i];
    const auto rows = static_cast<size_t>(b.table_rows);
    if (rows == 0 || i + rows > list.size()) {
      out.push_back(b);
      ++i;
      continue;
    }
    Bearing::Table t;
    t.hold = b.hold != 0;
    for (size_t r = i; r < i + rows; ++r) {
      const Bearing& row = list[r];
      t.speeds_rpm.push_back(row.speed_rpm);
      t.values.push_back({row.stiffness, row.damping, row.kxx, row.kxy, row.kyx, row.kyy, row.cxx, row.cxy, row.cyx, row.cyy});
    }
    b.table = std::move(t);
    out.push_back(std::move(b));
    i += rows;
  }
  list = std::move(out);
}

// The values derived from others (an absent imbalance location is the
// contact's; G from the Poisson ratio; the places of the contacts after the
// first, for the rotor's shapes there).
void Finish(Model& m) {
  std::vector<double> more;
  for (const auto& c : m.more_contacts) more.push_back(c.location);
  if (auto* beam = m.rotor.As<UniformBeamRotor>()) beam->more_contact_locations = more;
  if (auto* fe = m.rotor.As<FiniteElementRotor>()) fe->more_contact_locations = more;
  if (auto* beam = m.rotor.As<UniformBeamRotor>()) {
    PerMode(beam->damping_ratio, beam->modes);
    if (std::isnan(beam->imbalance_location)) beam->imbalance_location = beam->contact_location;
  }
  if (auto* fe = m.rotor.As<FiniteElementRotor>()) {
    if (fe->damping_ratio.size() == 1) fe->damping_ratio.assign(static_cast<size_t>(std::max(fe->modes, 1)), fe->damping_ratio.front());
    if (std::isnan(fe->imbalance_location)) fe->imbalance_location = fe->contact_location;
    if (std::isnan(fe->shear_modulus))
      fe->shear_modulus = fe->youngs_modulus / (2 * (1 + (std::isnan(fe->poisson_ratio) ? 0.0 : fe->poisson_ratio)));
    if (std::isnan(fe->poisson_ratio)) fe->poisson_ratio = 0;
    FoldTables(fe->bearings);
    for (auto& d : fe->disks) d = WithInertiasFromGeometry(d, fe->density);
    FoldTables(fe->seals);
  }
}

}  // namespace

ContactSite SiteOf(const ContactRecord& r) {
  ContactSite site;
  site.location = r.location;
  site.radius = r.radius;
  site.contact.clearance = r.clearance;
  site.contact.friction = r.friction;
  site.contact.law = static_cast<ContactLaw>(static_cast<int>(r.law));
  site.contact.stiffness = r.stiffness;
  site.contact.damping = r.damping;
  site.contact.exponent = r.exponent;
  site.contact.friction_direction = static_cast<FrictionDirection>(static_cast<int>(r.friction_direction));
  site.contact.slip_velocity = r.slip_velocity;
  switch (static_cast<LumpedStatorType>(static_cast<int>(r.stator_type))) {
    case LumpedStatorType::kPointMass:
      site.stator = PointMassStator{r.stator_mass, r.stator_stiffness, r.stator_damping};
      break;
    case LumpedStatorType::kRotorOnly:
      site.stator = RotorOnlyStator{r.stator_stiffness};
      break;
    case LumpedStatorType::kSeal:
      site.stator = SealStator{r.stator_mass, r.stator_stiffness, r.stator_damping};
      break;
  }
  return site;
}

std::vector<ContactSite> ContactSites(const Model& m) {
  ContactSite first;
  if (const auto* beam = m.rotor.As<UniformBeamRotor>()) first.location = beam->contact_location;
  if (const auto* fe = m.rotor.As<FiniteElementRotor>()) first.location = fe->contact_location;
  first.radius = m.rotor.radius;
  first.contact = m.contact;
  first.stator = m.stator;
  std::vector<ContactSite> sites = {first};
  for (const auto& r : m.more_contacts) sites.push_back(SiteOf(r));
  return sites;
}

Model BuildValidModel(const ParameterSet& values) {
  Model m;
  SetReader reader(values);
  m.Serialize(&reader);
  Finish(m);
  return m;
}

}  // namespace studyrun::model
