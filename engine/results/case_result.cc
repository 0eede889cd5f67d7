#include "engine/results/case_result.h"

#include <fmt/format.h>

namespace studyrun::results {

bool CaseResult::Failed() const {
  if (failed) return true;
  for (const auto& t : transient)
    if (t.failed) return true;
  return false;
}

std::string CaseResult::FailureReason() const {
  if (failed) return error;
  for (const auto& t : transient)
    if (t.failed) return fmt::format("transient at {:g} rpm: {}", t.speed_rpm, t.error);
  return {};
}

bool CaseResult::Interrupted() const {
  if (modal && modal->interrupted) return true;
  for (const auto& t : transient)
    if (t.interrupted) return true;
  return false;
}

}  // namespace studyrun::results
