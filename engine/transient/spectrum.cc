#include "engine/transient/spectrum.h"

#include <algorithm>
#include <cmath>

#include "engine/common/units.h"

namespace studyrun::transient {

void Fft(std::vector<std::complex<double>>& x) {
  const size_t n = x.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(x[i], x[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const std::complex<double> w = std::polar(1.0, -kTwoPi / static_cast<double>(len));
    for (size_t i = 0; i < n; i += len) {
      std::complex<double> wk = 1;
      for (size_t k = 0; k < len / 2; ++k, wk *= w) {
        const auto u = x[i + k], v = x[i + k + len / 2] * wk;
        x[i + k] = u + v;
        x[i + k + len / 2] = u - v;
      }
    }
  }
}

FullSpectrumPeaks FindFullSpectrumPeaks(std::vector<std::complex<double>> z, double rate) {
  const size_t n = z.size();
  FullSpectrumPeaks p;
  if (n < 8) return p;
  std::complex<double> mean = 0;
  for (const auto& v : z) mean += v;
  mean /= static_cast<double>(n);
  for (size_t i = 0; i < n; ++i) z[i] = (z[i] - mean) * (0.5 - 0.5 * std::cos(kTwoPi * static_cast<double>(i) / static_cast<double>(n)));
  Fft(z);
  auto magnitude = [&](long k) { return std::abs(z[static_cast<size_t>((k % static_cast<long>(n) + n) % n)]); };
  auto refine = [&](long k) {
    const double a = std::log(magnitude(k - 1) + 1e-300), b = std::log(magnitude(k) + 1e-300),
                 c = std::log(magnitude(k + 1) + 1e-300);
    const double denom = a - 2 * b + c;
    const double shift = denom != 0 ? 0.5 * (a - c) / denom : 0;
    return (static_cast<double>(k) + std::clamp(shift, -0.5, 0.5)) * rate / static_cast<double>(n);
  };
  const long half = static_cast<long>(n / 2);
  long best_f = 0, best_b = 0;
  for (long k = 2; k < half; ++k)
    if (magnitude(k) > magnitude(best_f)) best_f = k;
  for (long k = 2; k < half; ++k)
    if (magnitude(-k) > magnitude(-best_b)) best_b = k;
  if (best_f > 0) {
    p.forward_hz = refine(best_f);
    p.forward_amplitude = magnitude(best_f);
  }
  if (best_b > 0) {
    p.backward_hz = refine(-best_b);
    p.backward_amplitude = magnitude(-best_b);
  }
  return p;
}

}  // namespace studyrun::transient
