// The README's study-file reference is the registries written out: every
// model parameter and every analysis setting has its row, with the unit, the
// default, the rule and the meaning the engine itself uses. The model
// parameters' table is generated from the model's form (parameter_docs.h).
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/model/parameter_docs.h"
#include "engine/model/parameters.h"
#include "engine/study/analysis_settings.h"

namespace studyrun::study {
namespace {

std::string Readme() {
  std::ifstream in(STUDYRUN_SOURCE_DIR "/README.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ReadmeTables, EveryAnalysisSettingHasItsRow) {
  const std::string readme = Readme();
  for (const auto& s : AnalysisSettings()) {
    const std::string row = "| `" + std::string(s.key()) + "` | " + std::string(s.unit) + " | " +
                            std::string(s.default_text) + " | " + std::string(s.doc) + " |";
    EXPECT_NE(readme.find(row), std::string::npos) << "README lacks the row\n" << row;
  }
}

// The committed README holds exactly the table the form generates.
TEST(ReadmeTables, ModelParameterTableIsTheGeneratedOne) {
  const std::string readme = Readme();
  const auto generated = model::WithReadmeParameterTable(readme);
  ASSERT_TRUE(generated) << "README.md lacks the markers " << model::kReadmeParametersBegin << "... "
                         << model::kReadmeParametersEnd;
  EXPECT_TRUE(*generated == readme) << "README.md's model-parameter table is not the one the model's form gives: "
                                       "run scripts/regenerate-docs and commit README.md";
}

TEST(ReadmeTables, GeneratedTableHasARowPerModelParameterAndField) {
  const std::string readme = model::ReadmeParameterTable();
  for (const auto& spec : model::ModelParameters()) {
    if (spec.path == "more_contacts") {  // written as model.contacts: a row per key of an entry
      EXPECT_NE(readme.find("| `model.contacts` |"), std::string::npos);
      for (const auto& f : spec.fields) {
        const std::string name(f.name);
        const std::string key = name.rfind("stator_", 0) == 0 ? "stator." + name.substr(7) : name;
        EXPECT_NE(readme.find(fmt::format("| `model.contacts[].{}` | {} |", key, f.unit.empty() ? "-" : std::string(f.unit))),
                  std::string::npos)
            << key;
      }
      continue;
    }
    const std::string rule = model::ToString(spec.rule);
    const std::string applies = model::AppliesText(spec);
    const std::string start = "| `model." + std::string(spec.path) + "` | " + (spec.unit.empty() ? "-" : std::string(spec.unit)) + " | ";
    const std::string end = " | " + std::string(rule) + " | " + applies + " | " + std::string(spec.doc) + " |";
    const size_t at = readme.find(start);
    ASSERT_NE(at, std::string::npos) << "the table lacks the row of model." << spec.path;
    const std::string line = readme.substr(at, readme.find('\n', at) - at);
    EXPECT_NE(line.find(end), std::string::npos) << "row\n" << line << "\nshould end\n" << end;
    for (const auto& t : model::TableKeys(spec))  // a table's keys: a row each
      EXPECT_NE(readme.find(fmt::format("| `model.{}[].{}` |", spec.path, t.name)), std::string::npos) << t.name;
    for (const auto& f : spec.fields) {  // a list of records: a row per field
      if (model::IsReaderWrittenField(spec, f.name)) {
        EXPECT_EQ(readme.find(fmt::format("| `model.{}[].{}` |", spec.path, f.name)), std::string::npos) << f.name;
        continue;
      }
      const std::string row = fmt::format("| `model.{}[].{}` | {} | {} | {} | {} | {} |", spec.path, f.name,
                                          f.unit.empty() ? "-" : std::string(f.unit),
                                          f.fallback ? fmt::format("{:g}", *f.fallback) : "required",
                                          model::ToString(f.rule), applies, f.doc);
      EXPECT_NE(readme.find(row), std::string::npos) << "the table lacks the row\n" << row;
    }
  }
}

}  // namespace
}  // namespace studyrun::study
