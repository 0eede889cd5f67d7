#pragma once
// Independent reference for band finding: where a condition holds on a dense
// uniform grid over [lo, hi] Hz, with each change of the condition bisected to
// machine precision. Knows nothing of the band finder's sampling.
#include <utility>
#include <vector>

namespace studyrun::analytic::reference {

template <class InBand>
std::vector<std::pair<double, double>> DenseBands(InBand in_band, double lo, double hi, int n) {
  auto bisect = [&](double a, double b) {
    const bool a_in = in_band(a);
    for (int i = 0; i < 200 && b - a > 1e-15 * b; ++i) {
      const double m = 0.5 * (a + b);
      (in_band(m) == a_in ? a : b) = m;
    }
    return 0.5 * (a + b);
  };
  std::vector<std::pair<double, double>> bands;
  double prev = lo, entry = lo;
  bool inside = in_band(lo);
  for (int i = 1; i <= n; ++i) {
    const double x = lo + (hi - lo) * i / n;
    const bool now = in_band(x);
    if (now != inside) {
      const double edge = bisect(prev, x);
      if (now) entry = edge;
      else bands.push_back({entry, edge});
      inside = now;
    }
    prev = x;
  }
  if (inside) bands.push_back({entry, hi});  // a band still open at hi ends there (clipped)
  return bands;
}

}  // namespace studyrun::analytic::reference
