#include "engine/model/parameter_value.h"

#include <fmt/format.h>

namespace studyrun::model {
namespace {
std::string Join(const std::vector<double>& xs, const char* format) {
  std::string out = "[";
  for (size_t i = 0; i < xs.size(); ++i) {
    if (i) out += ",";
    out += fmt::format(fmt::runtime(format), xs[i]);
  }
  return out + "]";
}
}  // namespace

std::string CanonicalText(const ParameterValue& v) {
  if (auto* d = std::get_if<double>(&v)) return fmt::format("{:.17g}", *d);
  if (auto* s = std::get_if<std::string>(&v)) return *s;
  if (auto* l = std::get_if<std::vector<double>>(&v)) return Join(*l, "{:.17g}");
  return "null";
}

std::string DisplayText(const ParameterValue& v) {
  if (auto* d = std::get_if<double>(&v)) return fmt::format("{:g}", *d);
  if (auto* s = std::get_if<std::string>(&v)) return *s;
  if (auto* l = std::get_if<std::vector<double>>(&v)) return Join(*l, "{:g}");
  return "(unset)";
}

}  // namespace studyrun::model
