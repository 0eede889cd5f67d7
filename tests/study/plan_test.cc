#include "engine/study/plan.h"

#include <cmath>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/study/analysis_settings.h"
#include "engine/study/study_reader.h"
#include "tests/test_support.h"

namespace studyrun::study {
namespace {

using model::ParameterIndex;

std::string StudyText(const std::string& sweep, const std::string& analyses = "analyses:\n  analytic:\n    max_frequency_hz: 50\n") {
  return "study: plan-test\n" + studyrun::testing::SimpleShaftModelYaml() + analyses + sweep;
}

double Value(const model::CaseValues& v, const char* path) { return std::get<double>(v.model[ParameterIndex(path)]); }

TEST(Plan, NoSweepIsOneCase) {
  const Study s = ParseStudy(StudyText(""), "t.yaml");
  EXPECT_EQ(Plan(s).size(), 1u);
}

TEST(Plan, GridIsTheCartesianProductWithTheLastAxisFastest) {
  const Study s = ParseStudy(StudyText("sweep:\n  grid:\n    model.rotor.contact_location: [6.02, 3.01]\n"
                                       "    model.rotor.modes: {range: [1, 7, 3]}\n"),
                             "t.yaml");
  const Plan plan(s);
  ASSERT_EQ(plan.size(), 6u);
  const double expected[6][2] = {{6.02, 1}, {6.02, 4}, {6.02, 7}, {3.01, 1}, {3.01, 4}, {3.01, 7}};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(Value(plan.Case(i), "rotor.contact_location"), expected[i][0]);
    EXPECT_EQ(Value(plan.Case(i), "rotor.modes"), expected[i][1]);
  }
}

TEST(Plan, ZipVariesItsAxesTogetherAndSlowestWithAGrid) {
  const Study s = ParseStudy(StudyText("sweep:\n  grid:\n    model.rotor.modes: [1, 7]\n  zip:\n"
                                       "    model.stator.mass: {linspace: [100, 300, 3]}\n"
                                       "    model.stator.stiffness: {logspace: [1e6, 1e8, 3]}\n"),
                             "t.yaml");
  const Plan plan(s);
  ASSERT_EQ(plan.size(), 6u);
  EXPECT_EQ(Value(plan.Case(0), "stator.mass"), 100);
  EXPECT_EQ(Value(plan.Case(1), "stator.mass"), 100);
  EXPECT_EQ(Value(plan.Case(1), "rotor.modes"), 7);
  EXPECT_EQ(Value(plan.Case(4), "stator.mass"), 300);
  EXPECT_EQ(Value(plan.Case(4), "stator.stiffness"), 1e8);
  EXPECT_NEAR(Value(plan.Case(2), "stator.stiffness"), 1e7, 1e-3);
}

TEST(Plan, ListValuedParameterCanBeAnAxis) {
  const Study s = ParseStudy(StudyText("sweep:\n  grid:\n    model.rotor.modes: [2]\n"
                                       "    model.rotor.damping_ratio: [0.01, [0.01, 0.02]]\n"),
                             "t.yaml");
  const Plan plan(s);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(std::get<std::vector<double>>(plan.Case(1).model[ParameterIndex("rotor.damping_ratio")]), (std::vector<double>{0.01, 0.02}));
}

TEST(Plan, HashesAreStableAcrossReplanningAndDistinctAcrossCases) {
  const std::string text = StudyText("sweep:\n  grid:\n    model.rotor.contact_location: {linspace: [1, 11, 11]}\n"
                                     "    model.rotor.modes: [1, 3, 7]\n");
  const Study a = ParseStudy(text, "a.yaml"), b = ParseStudy(text, "b.yaml");
  const Plan pa(a), pb(b);
  std::set<std::string> hashes;
  for (size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa.Hash(pa.Case(i)), pb.Hash(pb.Case(i)));
    hashes.insert(pa.Hash(pa.Case(i)));
  }
  EXPECT_EQ(hashes.size(), pa.size());
}

TEST(Plan, HashIsThatOfTheParametersNotOfTheirPlaceInTheFile) {
  // The same case reached through a sweep or written in the model hashes alike.
  const Study swept = ParseStudy(StudyText("sweep:\n  grid:\n    model.contact.friction: [0.1, 0.25]\n"), "t.yaml");
  const Study fixed = ParseStudy(StudyText(""), "t.yaml");
  const Plan ps(swept), pf(fixed);
  EXPECT_EQ(ps.Hash(ps.Case(1)), pf.Hash(pf.Case(0)));
  EXPECT_NE(ps.Hash(ps.Case(0)), pf.Hash(pf.Case(0)));
}

TEST(Plan, HashCoversAnalysisSettings) {
  const Study a = ParseStudy(StudyText(""), "t.yaml");
  const Study b = ParseStudy(StudyText("", "analyses:\n  analytic:\n    max_frequency_hz: 60\n"), "t.yaml");
  const Plan pa(a), pb(b);
  EXPECT_NE(pa.Hash(pa.Case(0)), pb.Hash(pb.Case(0)));
}

TEST(Plan, KeysOfTheOtherRotorTypeAreUnset) {
  const Study s = ParseStudy(StudyText(""), "t.yaml");
  const auto v = Plan(s).Case(0).model;
  EXPECT_FALSE(model::IsSet(v[ParameterIndex("rotor.mass")]));
  EXPECT_FALSE(model::IsSet(v[ParameterIndex("rotor.damping")]));
  EXPECT_TRUE(model::IsSet(v[ParameterIndex("rotor.inner_diameter")]));
}

}  // namespace
}  // namespace studyrun::study

namespace studyrun::study {
namespace {

TEST(Plan, NegativeZeroIsZeroInTheHash) {
  std::string with_minus = StudyText("");
  with_minus.replace(with_minus.find("damping: 216"), 12, "damping: -0.0");
  std::string with_zero = StudyText("");
  with_zero.replace(with_zero.find("damping: 216"), 12, "damping: 0");
  const Study a = ParseStudy(with_minus, "a.yaml"), b = ParseStudy(with_zero, "b.yaml");
  const Plan pa(a), pb(b);
  EXPECT_EQ(pa.Hash(pa.Case(0)), pb.Hash(pb.Case(0)));
  EXPECT_FALSE(std::signbit(Value(pa.Case(0), "stator.damping")));
  // Also for a value that reaches the hash without the reader.
  model::CaseValues values = pb.Case(0);
  values.model[ParameterIndex("stator.damping")] = -0.0;
  EXPECT_EQ(pb.Hash(values), pb.Hash(pb.Case(0)));
}

// Every analysis setting enters the case hash: changing any one of them, to
// the registry's example value, changes the hash of the same model.
TEST(Plan, EveryAnalysisSettingChangesTheCaseHash) {
  // Every analysis present with its one required key; each setting in turn
  // set to its example value (replacing the required key when it is that one).
  const std::vector<std::pair<std::string, std::vector<std::string>>> required = {
      {"analytic", {"max_frequency_hz: 50"}},
      {"transient", {"speeds_rpm: [180]"}},
      {"modal", {"speeds_rpm: [0]"}},
      {"unbalance", {"speeds_rpm: [500]", "unbalances: [{magnitude: 1.0e-3}]", "probes: [{angle_deg: 0}]"}},
      {"static", {}}};
  auto analyses = [&](const std::string& section, const std::string& key, const std::string& yaml) {
    std::string text = "analyses:\n";
    for (const auto& [name, lines] : required) {
      text += "  " + name + ":\n";
      for (const auto& line : lines) {
        const bool replaced = name == section && line.rfind(key + ":", 0) == 0;
        if (!replaced) text += "    " + line + "\n";
      }
      if (name == section) text += "    " + yaml + "\n";
    }
    return text;
  };
  // An imbalance, which the synchronous rub (analytic.speeds_rpm) needs.
  const std::string imbalance = "sweep:\n  grid:\n    model.rotor.imbalance: [0.01]\n";
  const Study base_study = ParseStudy(StudyText(imbalance, analyses("", "", "")), "base.yaml");
  const Plan base(base_study);
  std::set<std::string> hashes = {base.Hash(base.Case(0))};
  for (const auto& setting : AnalysisSettings()) {
    // The setting's YAML, nested under its groups: analyses.transient.initial.x -> initial: {x: v}.
    std::string key(setting.key()), value(setting.example), yaml;
    for (size_t dot; (dot = key.find('.')) != std::string::npos; key = key.substr(dot + 1))
      yaml += key.substr(0, dot) + ": {", value += "}";
    yaml += key + ": " + value;
    // A speed profile replaces the transient speeds.
    const std::string replaces = setting.kind == SettingKind::kSpeedProfile ? "speeds_rpm" : key;
    const Study changed_study =
        ParseStudy(StudyText(imbalance, analyses(std::string(setting.section()), replaces, yaml)), "changed.yaml");
    const Plan changed(changed_study);
    EXPECT_TRUE(hashes.insert(changed.Hash(changed.Case(0))).second) << setting.path << " does not change the hash";
  }
  EXPECT_EQ(hashes.size(), AnalysisSettings().size() + 1);
}

TEST(Plan, AHugeSweepIsRefusedBeforeAnyListIsExpanded) {
  // 1e7 x 1e7 x zip 2: expanding it would take gigabytes; refusing it must not.
  const Study* never = nullptr;
  try {
    const Study s = ParseStudy(StudyText("sweep:\n  grid:\n    model.contact.friction: {linspace: [0.1, 0.4, 1e7]}\n"
                                         "    model.stator.damping: {linspace: [0, 400, 1e7]}\n"
                                         "  zip:\n    model.stator.mass: [139, 278]\n"),
                               "t.yaml");
    never = &s;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("asks for 2e+14 cases"), std::string::npos) << e.what();
  }
  EXPECT_EQ(never, nullptr);
}

// The transient's limit of 8 stator coordinates is the transient's alone:
// the analytic receptance of a 9-layer or 9-mode stator plans and evaluates.
TEST(Plan, AStatorBeyondTheTransientsLimitPlansForTheAnalyticAnalysis) {
  std::string layers, modes;
  for (int i = 0; i < 9; ++i) {
    layers += fmt::format("{}{{mass: 10, stiffness: 1e7}}", i ? ", " : "");
    modes += fmt::format("{}{{frequency_hz: {}, modal_mass: 100}}", i ? ", " : "", 20 + i);
  }
  const std::string rotor = "  rotor: {type: jeffcott, mass: 1171, stiffness: 2.832e5, damping: 182, radius: 0.0889}\n";
  const std::string rest = "  contact: {clearance: 0.04445, friction: 0.25}\nanalyses:\n  analytic: {}\n";
  for (const std::string& stator : {"  stator: {type: nested, layers: [" + layers + "]}\n",
                                    "  stator: {type: modal, modes: [" + modes + "]}\n"}) {
    const Study s = ParseStudy("study: s\nmodel:\n" + rotor + stator + rest, "t.yaml");
    EXPECT_EQ(Plan(s).size(), 1u);
  }
}

// A switch is the plain word true or false (any YAML 1.2 case); the quoted
// and YAML 1.1 forms are refused (fixtures boolean-*.yaml).
TEST(Plan, SwitchesAreThePlainWordsTrueAndFalse) {
  for (const auto& [word, on] : {std::pair{"true", true}, {"True", true}, {"TRUE", true}, {"false", false}, {"False", false}}) {
    const Study s = ParseStudy(StudyText("", std::string("analyses:\n  analytic:\n    contact_compliance: ") + word + "\n"), "t.yaml");
    EXPECT_EQ(s.analytic->contact_compliance, on) << word;
  }
}

}  // namespace
}  // namespace studyrun::study
