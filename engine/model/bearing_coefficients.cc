#include "engine/model/bearing_coefficients.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "engine/model/pchip.h"

namespace studyrun::model {

namespace {
// stiffness, damping, kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy.
SupportCoefficients FromValues(const std::array<double, 10>& v) {
  SupportCoefficients s;
  s.k << v[0] + v[2], v[3], v[4], v[0] + v[5];
  s.c << v[1] + v[6], v[7], v[8], v[1] + v[9];
  return s;
}
}  // namespace

SupportCoefficients Coefficients(const Bearing& b) {
  return FromValues({b.stiffness, b.damping, b.kxx, b.kxy, b.kyx, b.kyy, b.cxx, b.cxy, b.cyx, b.cyy});
}

std::string CheckTableCovers(const Bearing& b, double rpm) {
  if (!b.table || b.table->hold) return {};
  const auto& x = b.table->speeds_rpm;
  // A speed at a table's end may come back from rad/s a rounding below or
  // above it (1000 rpm as 999.9999999999999): that is the end row.
  const double slack = 1e-9 * std::max(std::abs(x.front()), std::abs(x.back()));
  if (rpm >= x.front() - slack && rpm <= x.back() + slack) return {};
  return fmt::format("its table covers {:g} to {:g} rpm, not {:g} rpm: extend speeds_rpm or set extrapolate: hold",
                     x.front(), x.back(), rpm);
}

SupportCoefficients CoefficientsAt(const Bearing& b, double rpm) {
  if (!b.table) return Coefficients(b);
  if (auto rule = CheckTableCovers(b, rpm); !rule.empty()) throw std::invalid_argument(rule);
  const Bearing::Table& t = *b.table;
  if (!t.hold) rpm = std::clamp(rpm, t.speeds_rpm.front(), t.speeds_rpm.back());
  std::array<double, 10> v{};
  std::vector<double> column(t.values.size());
  for (size_t c = 0; c < v.size(); ++c) {
    for (size_t r = 0; r < t.values.size(); ++r) column[r] = t.values[r][c];
    v[c] = PchipAt(t.speeds_rpm, column, PchipSlopes(t.speeds_rpm, column), rpm);
  }
  return FromValues(v);
}

bool IsIsotropic(const Bearing& b) {
  if (b.table) return false;
  const SupportCoefficients s = Coefficients(b);
  return s.k(0, 0) == s.k(1, 1) && s.c(0, 0) == s.c(1, 1) && s.k(0, 1) == 0 && s.k(1, 0) == 0 && s.c(0, 1) == 0 &&
         s.c(1, 0) == 0;
}

bool HasIsotropicCoefficients(const FiniteElementRotor& rotor) {
  for (const auto* list : {&rotor.bearings, &rotor.seals})
    for (const auto& b : *list)
      if (!IsIsotropic(b)) return false;
  return true;
}

bool HasIsotropicSupports(const FiniteElementRotor& rotor) {
  for (const auto& b : rotor.bearings)
    if (!IsIsotropic(b) || b.HasPedestal()) return false;  // a pedestal's degrees of freedom: the two-plane model's
  for (const auto& s : rotor.seals)
    if (!IsIsotropic(s)) return false;
  return true;
}

std::string CheckCoefficientForms(const Bearing& b) {
  auto forms = [](const std::array<double, 10>& v) {
    return std::pair{v[0] != 0 || v[1] != 0, std::any_of(v.begin() + 2, v.end(), [](double x) { return x != 0; })};
  };
  bool shorthand = false, general = false;
  const auto rows = b.table ? b.table->values
                            : std::vector<std::array<double, 10>>{
                                  {b.stiffness, b.damping, b.kxx, b.kxy, b.kyx, b.kyy, b.cxx, b.cxy, b.cyx, b.cyy}};
  for (const auto& row : rows) {
    const auto [s, g] = forms(row);
    shorthand = shorthand || s;
    general = general || g;
  }
  if (shorthand && general)
    return "names both the isotropic shorthand (stiffness, damping) and the eight coefficients (kxx ... cyy): give one "
           "form";
  return {};
}

}  // namespace studyrun::model
