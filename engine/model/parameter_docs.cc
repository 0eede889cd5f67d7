#include "engine/model/parameter_docs.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "engine/model/parameters.h"

namespace studyrun::model {
namespace {

std::string UnitText(std::string_view unit) { return unit.empty() ? "-" : std::string(unit); }

// A number as a study file (YAML) writes it: always with a decimal point,
// in exponent form beside very large or small magnitudes: 0.0, 1.5, 1.0e9, 5.0e-3.
std::string YamlNumber(double v) {
  const double m = std::fabs(v);
  if (m == 0 || (m >= 1e-2 && m < 1e6)) {
    std::string s = fmt::format("{}", v);
    return s.find_first_of(".e") == std::string::npos ? s + ".0" : s;
  }
  const std::string e = fmt::format("{:e}", v);  // d.dddddde[+-]XX, shortened below
  const size_t at = e.find('e');
  std::string mantissa = e.substr(0, at);
  while (mantissa.back() == '0' && mantissa[mantissa.size() - 2] != '.') mantissa.pop_back();
  return mantissa + "e" + std::to_string(std::stoi(e.substr(at + 1)));
}

// The default column: the fallback as a study file would write it; a key
// without one is "required", or what the engine derives it from (unset_text).
std::string DefaultText(const ParameterSpec& spec) {
  if (!IsSet(spec.fallback)) return spec.optional ? std::string(spec.unset_text) : "required";
  if (spec.kind == ParameterKind::kBoolean) return std::get<double>(spec.fallback) != 0 ? "true" : "false";
  if (const auto* d = std::get_if<double>(&spec.fallback)) return YamlNumber(*d);
  return ValueText(spec, spec.fallback, /*display=*/true);
}

// The registry's indices in the order the form lists the fields (the README
// reads struct by struct; the registry's own order is the frozen column order).
std::vector<size_t> FormOrder() {
  std::vector<size_t> order;
  for (size_t p : FormLayout())
    if (std::find(order.begin(), order.end(), p) == order.end()) order.push_back(p);
  return order;
}

}  // namespace

std::string ReadmeParameterTable() {
  std::string out =
      "| key | unit | default | rule | rotor type | meaning |\n"
      "|---|---|---|---|---|---|\n";
  for (size_t p : FormOrder()) {
    const ParameterSpec& spec = ModelParameters()[p];
    const std::string applies = AppliesText(spec);
    out += fmt::format("| `model.{}` | {} | {} | {} | {} | {} |\n", spec.path, UnitText(spec.unit), DefaultText(spec),
                       ToString(spec.rule), applies, spec.doc);
    for (const auto& t : TableKeys(spec))
      out += fmt::format("| `model.{}[].{}` | {} | {} |  | {} | {} |\n", spec.path, t.name, UnitText(t.unit),
                         t.name == "extrapolate" ? "refuse" : "none", applies, t.doc);
    for (const auto& f : spec.fields)  // a list of records: a row per field
      if (!IsReaderWrittenField(spec, f.name))
      out += fmt::format("| `model.{}[].{}` | {} | {} | {} | {} | {} |\n", spec.path, f.name, UnitText(f.unit),
                         f.fallback ? fmt::format("{:g}", *f.fallback) : "required", ToString(f.rule), applies, f.doc);
  }
  return out;
}

std::optional<std::string> WithReadmeParameterTable(std::string_view readme) {
  const size_t begin = readme.find(kReadmeParametersBegin);
  if (begin == std::string_view::npos) return std::nullopt;
  const size_t body = begin + kReadmeParametersBegin.size();
  const size_t end = readme.find(kReadmeParametersEnd, body);
  if (end == std::string_view::npos) return std::nullopt;
  return std::string(readme.substr(0, body)) + ReadmeParameterTable() + std::string(readme.substr(end));
}

}  // namespace studyrun::model
