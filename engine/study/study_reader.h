#pragma once
// Strict study-file reader: unknown keys (with the nearest valid key
// suggested), wrong types, unphysical values, malformed sweep forms and zip
// axes of unequal length are all collected, each with file:line:col and the
// key path, and thrown together as one InputError.
#include <string>
#include <vector>

#include "engine/study/study.h"

namespace studyrun::study {

/// Top-level keys of a study file (the analysis settings are in
/// analysis_settings.h, the model keys in model/parameters.h).
const std::vector<std::string>& TopLevelKeys();

/// Reads and validates a study file; throws InputError.
Study ReadStudyFile(const std::string& path);

/// Same, from text (the file name is used in messages).
Study ParseStudy(const std::string& text, const std::string& file);

}  // namespace studyrun::study
