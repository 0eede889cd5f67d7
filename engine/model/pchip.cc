#include "engine/model/pchip.h"

#include <algorithm>
#include <cmath>

namespace studyrun::model {

namespace {
bool SameSign(double a, double b) { return (a > 0 && b > 0) || (a < 0 && b < 0); }
}  // namespace

std::vector<double> PchipSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  std::vector<double> h(n - 1), secant(n - 1), d(n, 0.0);
  for (size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    secant[k] = (y[k + 1] - y[k]) / h[k];
  }
  if (n == 2) return {secant[0], secant[0]};  // a straight line
  for (size_t k = 1; k + 1 < n; ++k) {
    if (!SameSign(secant[k - 1], secant[k])) continue;  // a local extremum (or flat): d = 0
    const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
    d[k] = (w1 + w2) / (w1 / secant[k - 1] + w2 / secant[k]);
  }
  // One end: first the non-centred three-point estimate, then shape limits.
  auto end = [](double h0, double h1, double m0, double m1) {
    double e = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if (!SameSign(e, m0)) return 0.0;
    if (!SameSign(m0, m1) && std::abs(e) > 3 * std::abs(m0)) return 3 * m0;
    return e;
  };
  d[0] = end(h[0], h[1], secant[0], secant[1]);
  d[n - 1] = end(h[n - 2], h[n - 3], secant[n - 2], secant[n - 3]);
  return d;
}

double PchipAt(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& d, double t) {
  if (t <= x.front()) return y.front();
  if (t >= x.back()) return y.back();
  const size_t k = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin()) - 1;
  const double h = x[k + 1] - x[k], s = (t - x[k]) / h;
  // Cubic Hermite basis on [x_k, x_k+1].
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return h00 * y[k] + h10 * h * d[k] + h01 * y[k + 1] + h11 * h * d[k + 1];
}

}  // namespace studyrun::model
