#pragma once
// The README's model-parameter table, written out from the registry (itself a
// walk of the model's form, form.h): a new parameter gets its row by being in
// the form. `studyrun_docs` (engine/cli/docs_main.cc, run by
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

}  // namespace studyrun::model
