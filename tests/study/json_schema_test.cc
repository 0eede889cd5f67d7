// schemas/study.schema.json (for editors) must list exactly the keys the
// reader accepts. JSON is YAML, so yaml-cpp reads it.
#include <fstream>
#include <functional>
#include <sstream>
#include <set>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "engine/model/parameter_docs.h"
#include "engine/model/parameters.h"
#include "engine/study/analysis_settings.h"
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

// The leaf keys of a schema object, as dotted paths (groups such as
// rotor.material are walked into; a list of records is one key).
void Leaves(const YAML::Node& properties, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& entry : properties) {
    const std::string path = prefix + entry.first.Scalar();
    const YAML::Node value = entry.second;
    const YAML::Node type = value["type"];
    if (type && type.IsScalar() && type.Scalar() == "object" && value["properties"])
      Leaves(entry.second["properties"], path + ".", out);
    else
      out.insert(path);
  }
}

// The schema node of a parameter path.
YAML::Node SchemaNode(const YAML::Node& schema, std::string_view path) {
  YAML::Node node = schema["properties"]["model"];
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    node.reset(node["properties"][std::string(path.substr(start, dot - start))]);  // reset: = would assign into the tree
    if (dot == std::string_view::npos) return node;
    start = dot + 1;
  }
}

TEST_F(StudySchema, CommittedModelSectionIsTheGeneratedOne) {
  std::ifstream in(STUDYRUN_SOURCE_DIR "/schemas/study.schema.json", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const auto generated = model::WithModelSchema(text.str());
  ASSERT_TRUE(generated);
  EXPECT_TRUE(*generated == text.str()) << "schemas/study.schema.json's model section is not the generated one: run "
                                           "scripts/regenerate-docs";
}

TEST_F(StudySchema, NumbersCarryTheirRulesEnds) {
  // [0, 1): a damping ratio; (-1, 0.5): a Poisson ratio; (0, 64]: a mode count.
  const auto zeta = SchemaNode(schema_, "rotor.damping_ratio")["oneOf"][0];
  EXPECT_EQ(zeta["minimum"].as<double>(), 0);
  EXPECT_EQ(zeta["exclusiveMaximum"].as<double>(), 1);
  const auto nu = SchemaNode(schema_, "rotor.material.poisson_ratio");
  EXPECT_EQ(nu["exclusiveMinimum"].as<double>(), -1);
  EXPECT_EQ(nu["exclusiveMaximum"].as<double>(), 0.5);
  const auto modes = SchemaNode(schema_, "rotor.modes");
  EXPECT_EQ(modes["type"].Scalar(), "integer");
  EXPECT_EQ(modes["exclusiveMinimum"].as<double>(), 0);
  EXPECT_EQ(modes["maximum"].as<double>(), 64);
}

TEST_F(StudySchema, ListsEveryModelParameterOfTheRegistryAndNoOther) {
  std::set<std::string> in_schema;
  Leaves(schema_["properties"]["model"]["properties"], "", in_schema);
  std::set<std::string> in_registry;
  // The contacts after the first are written as model.contacts (its entry 0
  // is the shorthand's keys): the schema names the key of the file.
  for (const auto& spec : model::ModelParameters())
    in_registry.insert(spec.path == "more_contacts" ? std::string("contacts") : std::string(spec.path));
  EXPECT_EQ(in_schema, in_registry);
}

// model.contacts: each entry has a contact's keys, its place and radius, and
// the stator section's schema.
TEST_F(StudySchema, ContactsListTheContactKeysAndAStator) {
  const auto items = SchemaNode(schema_, "contacts")["items"];
  std::set<std::string> fields, expected = {"location", "radius", "stator"};
  for (const auto& f : items["properties"]) fields.insert(f.first.Scalar());
  for (const auto& spec : model::ModelParameters())
    if (spec.path.rfind("contact.", 0) == 0) expected.insert(spec.path.substr(8));
  EXPECT_EQ(fields, expected);
  std::set<std::string> stator_keys, stator_expected;
  for (const auto& f : items["properties"]["stator"]["properties"]) stator_keys.insert(f.first.Scalar());
  for (const auto& f : schema_["properties"]["model"]["properties"]["stator"]["properties"]) stator_expected.insert(f.first.Scalar());
  EXPECT_EQ(stator_keys, stator_expected);
  // Every field of a later contact's record is a key of an entry (stator_x: stator.x).
  const auto& more = model::ModelParameters()[model::ParameterIndex("more_contacts")];
  for (const auto& f : more.fields) {
    const std::string name(f.name);
    if (name.rfind("stator_", 0) == 0)
      EXPECT_TRUE(stator_keys.count(name.substr(7))) << name;
    else
      EXPECT_TRUE(fields.count(name)) << name;
  }
}

TEST_F(StudySchema, WordParametersListTheSameWords) {
  for (const auto& spec : model::ModelParameters()) {
    if (spec.kind != model::ParameterKind::kWord) continue;
    const auto node = SchemaNode(schema_, spec.path)["enum"];
    std::set<std::string> words;
    for (const auto& w : node) words.insert(w.Scalar());
    std::set<std::string> expected;
    for (auto w : spec.words) expected.insert(std::string(w));
    EXPECT_EQ(words, expected) << spec.path;
  }
}

TEST_F(StudySchema, RecordParametersListTheSameFields) {
  for (const auto& spec : model::ModelParameters()) {
    if (spec.kind != model::ParameterKind::kRecords || spec.path == "more_contacts") continue;  // (test above)
    std::set<std::string> fields, expected, required, expected_required;
    const auto items = SchemaNode(schema_, spec.path)["items"];
    for (const auto& f : items["properties"]) fields.insert(f.first.Scalar());
    for (const auto& f : items["required"]) required.insert(f.Scalar());
    for (const auto& f : spec.fields) {
      if (model::IsReaderWrittenField(spec, f.name)) continue;  // written from a table, not a key of the file
      expected.insert(std::string(f.name));
      if (!f.fallback) expected_required.insert(std::string(f.name));
    }
    for (const auto& t : model::TableKeys(spec)) expected.insert(std::string(t.name));
    EXPECT_EQ(fields, expected) << spec.path;
    EXPECT_EQ(required, expected_required) << spec.path;
  }
}

TEST_F(StudySchema, ListsTheTopLevelKeys) { EXPECT_EQ(Keys(schema_["properties"]), AsSet(TopLevelKeys())); }

// Every analysis setting of the registry is in the schema with the JSON type
// of its kind, and the schema has no setting the registry lacks.
TEST_F(StudySchema, ListsEveryAnalysisSettingOfTheRegistryWithItsTypeAndNoOther) {
  std::set<std::string> registered;
  for (const auto& setting : AnalysisSettings()) {
    registered.insert(std::string(setting.path));
    YAML::Node node;
    node.reset(schema_["properties"]);  // reset rebinds; = would overwrite the schema's node
    std::string path(setting.path);
    for (size_t start = 0;;) {
      const size_t dot = path.find('.', start);
      const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      node.reset(node[part]);
      ASSERT_TRUE(node) << setting.path << ": no " << part << " in the schema";
      if (dot == std::string::npos) break;
      node.reset(node["properties"]);
      start = dot + 1;
    }
    switch (setting.kind) {
      case SettingKind::kNumber: EXPECT_EQ(node["type"].Scalar(), "number") << setting.path; break;
      case SettingKind::kCount: EXPECT_EQ(node["type"].Scalar(), "integer") << setting.path; break;
      case SettingKind::kSpeeds:
      case SettingKind::kSpeedsFromRest: EXPECT_EQ(node["$ref"].Scalar(), "#/$defs/list") << setting.path; break;
      case SettingKind::kStartFrom: EXPECT_EQ(node["enum"].size(), 2u) << setting.path; break;
      case SettingKind::kBoolean: EXPECT_EQ(node["type"].Scalar(), "boolean") << setting.path; break;
      case SettingKind::kSpeedProfile: EXPECT_EQ(Keys(node["properties"]), (std::set<std::string>{"from_rpm", "to_rpm"})); break;
      case SettingKind::kUnbalances:
        EXPECT_EQ(Keys(node["items"]["properties"]), (std::set<std::string>{"location", "magnitude", "phase_deg"})) << setting.path;
        break;
      case SettingKind::kProbes:
        EXPECT_EQ(Keys(node["items"]["properties"]), (std::set<std::string>{"location", "angle_deg"})) << setting.path;
        break;
    }
  }
  // Leaves of the schema below analyses (a group such as initial is not a leaf).
  std::set<std::string> in_schema;
  std::function<void(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& properties, const std::string& prefix) {
    for (const auto& entry : properties) {
      const std::string path = prefix + entry.first.Scalar();
      if (entry.second["properties"] && !registered.count(path))
        walk(entry.second["properties"], path + ".");
      else
        in_schema.insert(path);
    }
  };
  walk(schema_["properties"]["analyses"]["properties"], "analyses.");
  EXPECT_EQ(in_schema, registered);
}

}  // namespace
}  // namespace studyrun::study
