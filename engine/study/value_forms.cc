#include "engine/study/value_forms.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace studyrun::study {

namespace {
size_t Count(double count) {
  if (!(count >= 1) || count != std::floor(count) || count > kMaxFormValues)
    throw std::invalid_argument(fmt::format("count must be a whole number in [1, {:g}], got {:g}", kMaxFormValues, count));
  return static_cast<size_t>(count);
}
// The double nearest to x's 15-significant-digit decimal: a point a user
// would write as a short decimal (0.3, 1e-4, 2.5e6) is stored as exactly the
// double that decimal reads as, not 0.30000000000000004 (so that
// `WHERE contact_friction = 0.3` finds it). x is computed in long double, and
// 15 digits are within double precision, so no value moves by more than
// 5e-16 of itself.
double ShortDecimal(long double x) { return std::stod(fmt::format("{:.15g}", static_cast<double>(x))); }

void Finite(double start, double stop) {
  if (!std::isfinite(start) || !std::isfinite(stop))
    throw std::invalid_argument("start and stop must be finite numbers");
}
}  // namespace

std::vector<double> Linspace(double start, double stop, double count) {
  Finite(start, stop);
  const size_t n = Count(count);
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i) {
    const long double a = start, b = stop;
    out[i] = n == 1 ? start : ShortDecimal(a + (b - a) * static_cast<long double>(i) / static_cast<long double>(n - 1));
  }
  out.front() = start;           // the end points exactly as written
  if (n > 1) out.back() = stop;
  return out;
}

std::vector<double> Logspace(double start, double stop, double count) {
  Finite(start, stop);
  if (start == 0 || stop == 0 || (start < 0) != (stop < 0))
    throw std::invalid_argument(
        fmt::format("start and stop must be non-zero and of one sign (geometric spacing cannot pass through zero), got {:g} and {:g}",
                    start, stop));
  const size_t n = Count(count);
  std::vector<double> out(n);
  const long double ratio = static_cast<long double>(stop) / start;
  for (size_t i = 0; i < n; ++i)
    out[i] = n == 1 ? start
                    : ShortDecimal(start * std::pow(ratio, static_cast<long double>(i) / static_cast<long double>(n - 1)));
  out.front() = start;
  if (n > 1) out.back() = stop;
  return out;
}

std::vector<double> Range(double start, double stop, double step) {
  Finite(start, stop);
  if (!std::isfinite(step) || step == 0) throw std::invalid_argument(fmt::format("step must be non-zero, got {:g}", step));
  const double span = (stop - start) / step;
  if (span < 0)
    throw std::invalid_argument(fmt::format("step {:g} goes away from stop {:g} (start {:g})", step, stop, start));
  // Stop is included when reached, up to rounding of the step count.
  const double n = std::floor(span * (1 + 1e-12) + 1e-9);
  if (n + 1 > kMaxFormValues) throw std::invalid_argument(fmt::format("gives more than {:g} values", kMaxFormValues));
  std::vector<double> out;
  for (size_t i = 0; i <= static_cast<size_t>(n); ++i)
    out.push_back(ShortDecimal(static_cast<long double>(start) + static_cast<long double>(i) * step));
  out.front() = start;
  if (std::abs(out.back() - stop) <= 1e-9 * std::abs(step)) out.back() = stop;
  return out;
}

}  // namespace studyrun::study
