#include "engine/results/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

namespace studyrun::results {

namespace {

struct Estimate {
  std::vector<double> first, total;
};

// The estimators over the base rows `rows` (indices into 0..N-1, repeats allowed).
Estimate Estimators(const std::vector<double>& f, size_t n, size_t d, const std::vector<size_t>& rows, double& variance) {
  auto a = [&](size_t j) { return f[j]; };
  auto b = [&](size_t j) { return f[n + j]; };
  auto ab = [&](size_t i, size_t j) { return f[(2 + i) * n + j]; };
  double mean = 0;
  for (size_t j : rows) mean += a(j) + b(j);
  mean /= 2.0 * static_cast<double>(rows.size());
  double v = 0;
  for (size_t j : rows) v += (a(j) - mean) * (a(j) - mean) + (b(j) - mean) * (b(j) - mean);
  v /= 2.0 * static_cast<double>(rows.size()) - 1;
  variance = v;
  Estimate e;
  for (size_t i = 0; i < d; ++i) {
    double s = 0, t = 0;
    for (size_t j : rows) {
      s += (b(j) - mean) * (ab(i, j) - a(j));  // centred: the same mean, far less variance
      t += (a(j) - ab(i, j)) * (a(j) - ab(i, j));
    }
    const double m = static_cast<double>(rows.size());
    e.first.push_back(s / m / v);
    e.total.push_back(t / (2 * m) / v);
  }
  return e;
}

double Percentile(std::vector<double> xs, double p) {
  std::sort(xs.begin(), xs.end());
  const double at = p * static_cast<double>(xs.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(at));
  const size_t hi = std::min(lo + 1, xs.size() - 1);
  return xs[lo] + (at - static_cast<double>(lo)) * (xs[hi] - xs[lo]);
}

}  // namespace

SensitivityResult SobolIndices(const std::vector<double>& f, size_t d, size_t bootstrap) {
  if (d == 0 || f.size() % (d + 2) != 0) throw std::invalid_argument("outputs must hold N (d + 2) values");
  const size_t n = f.size() / (d + 2);
  std::vector<size_t> rows;
  for (size_t j = 0; j < n; ++j) {
    bool complete = std::isfinite(f[j]) && std::isfinite(f[n + j]);
    for (size_t i = 0; i < d; ++i) complete = complete && std::isfinite(f[(2 + i) * n + j]);
    if (complete) rows.push_back(j);
  }
  if (rows.size() < 2)
    throw std::invalid_argument(fmt::format("{} of {} design rows have the output everywhere: too few for indices", rows.size(), n));
  SensitivityResult out;
  out.rows = rows.size();
  const Estimate e = Estimators(f, n, d, rows, out.variance);
  if (!(out.variance > 0)) throw std::invalid_argument("the output does not vary over the design: no indices");
  std::vector<std::vector<double>> first(d), total(d);
  std::mt19937_64 rng(20071);  // fixed: the intervals depend on the data only
  std::uniform_int_distribution<size_t> pick(0, rows.size() - 1);
  std::vector<size_t> resample(rows.size());
  for (size_t b = 0; b < bootstrap; ++b) {
    for (auto& r : resample) r = rows[pick(rng)];
    double v = 0;
    const Estimate eb = Estimators(f, n, d, resample, v);
    if (!(v > 0)) continue;
    for (size_t i = 0; i < d; ++i) {
      first[i].push_back(eb.first[i]);
      total[i].push_back(eb.total[i]);
    }
  }
  for (size_t i = 0; i < d; ++i) {
    SensitivityIndex x;
    x.first = e.first[i];
    x.total = e.total[i];
    if (!first[i].empty()) {
      x.first_low = Percentile(first[i], 0.025);
      x.first_high = Percentile(first[i], 0.975);
      x.total_low = Percentile(total[i], 0.025);
      x.total_high = Percentile(total[i], 0.975);
    }
    out.indices.push_back(x);
  }
  return out;
}

}  // namespace studyrun::results
