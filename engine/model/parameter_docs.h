#pragma once
// The README's model-parameter table and the JSON schema's `model` section,
// written out from the registry (itself a walk of the model's form, form.h):
// a new parameter gets its row and its schema entry by being in the form. `studyrun_docs` (engine/cli/docs_main.cc, run by
// scripts/regenerate-docs) writes it into README.md between the markers below;
// tests/study/readme_tables_test.cc checks that the committed README equals it.
#include <optional>
#include <string>
#include <string_view>

namespace studyrun::model {

inline constexpr std::string_view kReadmeParametersBegin = "<!-- generated: model parameters -->\n";
inline constexpr std::string_view kReadmeParametersEnd = "<!-- end generated -->\n";

/// The table (header, separator, a row per parameter and per record field).
std::string ReadmeParameterTable();

/// `readme` with the text between the markers replaced by the table, or
/// nullopt when the markers are missing or out of order.
std::optional<std::string> WithReadmeParameterTable(std::string_view readme);

/// The JSON schema (2020-12) of the study file's `model` section, as the
/// registry describes it: each key with its type, words, rule, unit and
/// meaning; groups and records closed to other keys. Pretty-printed with two
/// spaces a level, its first line not indented and the others by `indent`.
std::string ModelSchemaJson(int indent);

/// `schema` (the text of schemas/study.schema.json) with the object of its
/// top-level `"model":` key replaced by ModelSchemaJson, or nullopt when the
/// key is missing. The rest of the file (the study's other sections) is
/// kept as written.
std::optional<std::string> WithModelSchema(std::string_view schema);

}  // namespace studyrun::model
