#pragma once
// Strict study-file reader: unknown keys (with the nearest valid key
// suggested), wrong types, unphysical values, malformed sweep forms and zip
// axes of unequal length are all collected, each with file:line:col and the
// key path, and thrown together as one InputError.
#include <string>
#include <vector>

#include "engine/study/study.h"

namespace studyrun::study {

/// Keys the reader accepts outside `model` (also listed in schemas/study.schema.json).
const std::vector<std::string>& TopLevelKeys();
const std::vector<std::string>& AnalyticKeys();
const std::vector<std::string>& TransientKeys();
const std::vector<std::string>& TransientInitialKeys();

/// Reads and validates a study file; throws InputError.
Study ReadStudyFile(const std::string& path);

/// Same, from text (the file name is used in messages).
Study ParseStudy(const std::string& text, const std::string& file);

}  // namespace studyrun::study
