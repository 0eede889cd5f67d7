// The model's form (model/form.h): the parameter registry and the builder of
// a typed model are both walks of Model::Serialize, so they cannot disagree.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/model/model.h"
#include "engine/model/paper_models.h"
#include "engine/model/parameters.h"
#include "tests/test_support.h"

namespace studyrun::model {
namespace {

// Writes a typed model into a parameter set by the same walk the builder
// reads it with (FormLayout), and collects every number of a model in walk
// order: together a round trip that fails when any field is read from
// another field's slot.
class Writer {
 public:
  explicit Writer(ParameterSet& values) : values_(values) {}
  void Visit(std::string_view, double* x, const Field&) { Next() = *x; }
  void Visit(std::string_view, int* x, const Field&) { Next() = static_cast<double>(*x); }
  void Visit(std::string_view, bool* x, const Field&) { Next() = *x ? 1.0 : 0.0; }
  void VisitPerMode(std::string_view, std::vector<double>* x, const Field&) { Next() = *x; }
  template <class E>
  void VisitWord(std::string_view, E* x, const Field&) {
    Next() = std::string(WordOf(*x));
  }
  template <class T>
  void VisitList(std::string_view, std::vector<T>* x, const Field&) {
    Flat flat;
    for (auto& record : *x) record.Serialize(&flat);
    Next() = flat.numbers;
  }
  template <class T>
  void VisitStruct(std::string_view, T* x) {
    x->Serialize(this);
  }
  // The case's kind is written; every other kind's slots keep their defaults.
  template <class Variant>
  void VisitKind(std::string_view, Variant* x, const Field&) {
    Next() = std::string(WordOf(*x));
    ForEachKind<Variant>([&](auto index, auto* kind) {
      if (index == x->index())
        std::get<decltype(index)::value>(*x).Serialize(this);
      else
        kind->Serialize(this);
    });
  }
  struct Flat {
    std::vector<double> numbers;
    void Visit(std::string_view, double* x, const Field&) { numbers.push_back(*x); }
    void Visit(std::string_view, int* x, const Field&) { numbers.push_back(*x); }
    template <size_t N>
    void VisitWordIndex(std::string_view, double* x, const std::array<std::string_view, N>&, const Field&) {
      numbers.push_back(*x);
    }
  };

 private:
  ParameterValue& Next() { return values_[FormLayout()[next_++]]; }
  ParameterSet& values_;
  size_t next_ = 0;
};

class Numbers {
 public:
  std::vector<double> all;
  void Visit(std::string_view, double* x, const Field&) { all.push_back(*x); }
  void Visit(std::string_view, int* x, const Field&) { all.push_back(*x); }
  void Visit(std::string_view, bool* x, const Field&) { all.push_back(*x); }
  void VisitPerMode(std::string_view, std::vector<double>* x, const Field&) { all.insert(all.end(), x->begin(), x->end()); }
  template <class E>
  void VisitWord(std::string_view, E* x, const Field&) {
    all.push_back(static_cast<double>(*x));
  }
  template <class T>
  void VisitList(std::string_view, std::vector<T>* x, const Field&) {
    Writer::Flat flat;
    for (auto& record : *x) record.Serialize(&flat);
    all.insert(all.end(), flat.numbers.begin(), flat.numbers.end());
  }
  template <class T>
  void VisitStruct(std::string_view, T* x) {
    x->Serialize(this);
  }
  template <class Variant>
  void VisitKind(std::string_view, Variant* x, const Field&) {
    all.push_back(static_cast<double>(x->index()));
    std::visit([&](auto& kind) { kind.Serialize(this); }, *x);
  }
};

std::vector<double> NumbersOf(Model m) {
  Numbers n;
  m.Serialize(&n);
  return n.all;
}

// Every field a distinct value, so that a field read from a neighbour's slot shows.
Model DistinctFiniteElementModel() {
  Model m = PaperSimpleShaftFe(3, 6.02, 40, BeamTheory::kEulerBernoulli, 0.005);
  studyrun::testing::Fe(m.rotor).disks = {{3.5, 410, 21, 11}, {8.5, 160, 9, 5}};
  studyrun::testing::Fe(m.rotor).bearings = {{0.25, 2e7, 310}, {11.75, 5e7, 290}};
  studyrun::testing::Fe(m.rotor).damping_ratio = {0.011, 0.012, 0.013};
  studyrun::testing::Fe(m.rotor).imbalance_location = 5.5;
  studyrun::testing::Fe(m.rotor).gyroscopic = true;
  m.rotor.imbalance = 0.7;
  m.rotor.polar_inertia = 12;
  m.rotor.drive_torque = 3;
  m.stator = NestedStator{{{40, 3e6, 120}, {90, 8e6, 60}}};
  m.contact.law = ContactLaw::kHuntCrossley;
  m.contact.damping = 17;
  m.contact.exponent = 1.4;
  m.contact.friction_direction = FrictionDirection::kFixed;
  m.contact.slip_velocity = 2e-3;
  return m;
}

TEST(ModelForm, TheBuilderReadsEveryFieldOfTheFormFromItsOwnKey) {
  Model m = DistinctFiniteElementModel();
  ParameterSet values(ModelParameters().size());
  Writer writer(values);
  m.Serialize(&writer);
  const Model built = BuildValidModel(values);
  EXPECT_EQ(NumbersOf(built), NumbersOf(m));
  EXPECT_EQ(built.rotor.As<FiniteElementRotor>()->disks[1].diametral_inertia, 5);
  EXPECT_EQ(built.stator.As<NestedStator>()->layers[1].damping, 60);
}

TEST(ModelForm, AChoiceIsItsWordsAndAKeyBelongsToTheKindsThatVisitIt) {
  const ParameterSpec& rotor_type = ModelParameters()[ParameterIndex("rotor.type")];
  const auto& kinds = KindWords<RotorKind>::kList;
  ASSERT_EQ(rotor_type.words, std::vector<std::string_view>(kinds.begin(), kinds.end()));
  EXPECT_EQ(rotor_type.words[2], FiniteElementRotor::kWord);
  EXPECT_EQ(AppliesText(ModelParameters()[ParameterIndex("rotor.modes")]), "uniform_beam, finite_element");
  EXPECT_EQ(AppliesText(ModelParameters()[ParameterIndex("rotor.mass")]), "jeffcott");
  EXPECT_EQ(AppliesText(ModelParameters()[ParameterIndex("stator.stiffness")]), "point_mass, rotor_only, seal");
  EXPECT_EQ(AppliesText(ModelParameters()[ParameterIndex("stator.layers")]), "nested");
  EXPECT_EQ(AppliesText(ModelParameters()[ParameterIndex("rotor.radius")]), "all");
  // A record list's fields are its record type's Serialize.
  const ParameterSpec& bearings = ModelParameters()[ParameterIndex("rotor.bearings")];
  ASSERT_EQ(bearings.fields.size(), 17u);
  EXPECT_EQ(bearings.fields[2].name, "damping");
  EXPECT_EQ(bearings.fields[2].fallback, 0.0);
  EXPECT_EQ(bearings.fields[10].name, "cyy");
  EXPECT_EQ(bearings.released_fields, 3u);  // the eight coefficients came later
  EXPECT_EQ(bearings.fields[11].name, "table_rows");  // a table's rows (written by the reader from speeds_rpm)
  EXPECT_EQ(bearings.fields[14].name, "pedestal_mass");  // a pedestal under the bearing (later still)
  EXPECT_EQ(ModelParameters()[ParameterIndex("rotor.seals")].fields.size(), 17u);
}

TEST(ModelForm, TheReleasedParametersKeepTheirEncodingOrder) {
  // The order of the hash encoding (parameters.cc kEncodingOrder): a
  // parameter added to the form comes after these.
  const auto& specs = ModelParameters();
  ASSERT_GE(specs.size(), kReleasedParameters);
  EXPECT_EQ(specs[0].path, "rotor.type");
  EXPECT_EQ(specs[kFirstReleaseParameters - 1].path, "contact.slip_velocity");
  EXPECT_EQ(specs[kFirstReleaseParameters].path, "rotor.beam");
  EXPECT_EQ(specs[kFiniteElementParameters].path, "stator.type");
  EXPECT_EQ(specs[kReleasedParameters - 1].path, "stator.modes");
}

TEST(ModelForm, AnAbsentOptionalKeyIsDerivedFromTheOthers) {
  ParameterSet values(ModelParameters().size());
  Model m = DistinctFiniteElementModel();
  Writer writer(values);
  m.Serialize(&writer);
  values[ParameterIndex("rotor.imbalance_location")] = std::monostate{};
  values[ParameterIndex("rotor.material.shear_modulus")] = std::monostate{};
  values[ParameterIndex("rotor.material.poisson_ratio")] = 0.25;
  values[ParameterIndex("rotor.damping_ratio")] = 0.02;  // one value for every mode
  const Model built = BuildValidModel(values);
  const auto& fe = *built.rotor.As<FiniteElementRotor>();
  EXPECT_EQ(fe.imbalance_location, 6.02);
  EXPECT_DOUBLE_EQ(fe.shear_modulus, 2.068e11 / 2.5);
  EXPECT_EQ(fe.damping_ratio, std::vector<double>(3, 0.02));
  EXPECT_EQ(built.rotor.As<UniformBeamRotor>(), nullptr);  // a model holds its own kind only
}

}  // namespace
}  // namespace studyrun::model
