// schemas/study.schema.json (for editors) must list exactly the keys the
// reader accepts. JSON is YAML, so yaml-cpp reads it.
#include <set>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "engine/model/parameters.h"
#include "engine/study/study_reader.h"

namespace studyrun::study {
namespace {

std::set<std::string> Keys(const YAML::Node& properties) {
  std::set<std::string> out;
  for (const auto& entry : properties) out.insert(entry.first.Scalar());
  return out;
}

std::set<std::string> AsSet(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

class StudySchema : public ::testing::Test {
 protected:
  YAML::Node schema_ = YAML::LoadFile(STUDYRUN_SOURCE_DIR "/schemas/study.schema.json");
};

TEST_F(StudySchema, ListsEveryModelParameterOfTheRegistryAndNoOther) {
  std::set<std::string> in_schema;
  for (const auto& section : schema_["properties"]["model"]["properties"])
    for (const auto& key : section.second["properties"]) in_schema.insert(section.first.Scalar() + "." + key.first.Scalar());
  std::set<std::string> in_registry;
  for (const auto& spec : model::ModelParameters()) in_registry.insert(std::string(spec.path));
  EXPECT_EQ(in_schema, in_registry);
}

TEST_F(StudySchema, WordParametersListTheSameWords) {
  for (const auto& spec : model::ModelParameters()) {
    if (spec.kind != model::ParameterKind::kWord) continue;
    const auto dot = spec.path.find('.');
    const auto node = schema_["properties"]["model"]["properties"][std::string(spec.path.substr(0, dot))]["properties"]
                             [std::string(spec.path.substr(dot + 1))]["enum"];
    std::set<std::string> words;
    for (const auto& w : node) words.insert(w.Scalar());
    std::set<std::string> expected;
    for (auto w : spec.words) expected.insert(std::string(w));
    EXPECT_EQ(words, expected) << spec.path;
  }
}

TEST_F(StudySchema, ListsTheReadersTopLevelAndAnalysisKeys) {
  EXPECT_EQ(Keys(schema_["properties"]), AsSet(TopLevelKeys()));
  const auto analyses = schema_["properties"]["analyses"]["properties"];
  EXPECT_EQ(Keys(analyses["analytic"]["properties"]), AsSet(AnalyticKeys()));
  EXPECT_EQ(Keys(analyses["transient"]["properties"]), AsSet(TransientKeys()));
  EXPECT_EQ(Keys(analyses["transient"]["properties"]["initial"]["properties"]), AsSet(TransientInitialKeys()));
}

}  // namespace
}  // namespace studyrun::study
