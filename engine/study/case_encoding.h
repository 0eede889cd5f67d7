#pragma once
// The bytes of a case that its content hash digests: the encoding of the
// model's form (model/form.h) as 244eeee wrote it, kept so that every case of
// every existing database keeps its hash. Parameters in registry order, a
// kind tag each, IEEE bits of numbers, length-prefixed words and lists; then
// the study's swept analysis settings. Its special cases are those of the
// releases it must stay compatible with, each said where it is written.
#include <cstddef>
#include <string>

#include "engine/model/parameters.h"

namespace studyrun::study {

/// Appends the encoding of a case to `bytes`: its model parameters (indexed
/// like ModelParameters()), then the value of each swept analysis setting.
void EncodeCase(const model::CaseValues& values, std::string& bytes);

}  // namespace studyrun::study
