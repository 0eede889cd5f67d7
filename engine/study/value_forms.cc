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
void Finite(double start, double stop) {
  if (!std::isfinite(start) || !std::isfinite(stop))
    throw std::invalid_argument("start and stop must be finite numbers");
}
}  // namespace

std::vector<double> Linspace(double start, double stop, double count) {
  Finite(start, stop);
  const size_t n = Count(count);
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i)
    out[i] = n == 1 ? start : start + (stop - start) * static_cast<double>(i) / static_cast<double>(n - 1);
  if (n > 1) out.back() = stop;  // exact end point, no rounding drift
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
  const double ratio = stop / start;
  for (size_t i = 0; i < n; ++i)
    out[i] = n == 1 ? start : start * std::pow(ratio, static_cast<double>(i) / static_cast<double>(n - 1));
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
  for (size_t i = 0; i <= static_cast<size_t>(n); ++i) out.push_back(start + static_cast<double>(i) * step);
  if (std::abs(out.back() - stop) <= 1e-9 * std::abs(step)) out.back() = stop;
  return out;
}

}  // namespace studyrun::study
