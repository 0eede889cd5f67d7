#include "engine/study/sampling.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include <boost/random/sobol.hpp>

namespace studyrun::study {

namespace {

constexpr double kTwoTo64 = 18446744073709551616.0;

// Seed-derived streams: one generator per purpose, so that adding one use
// never moves another's numbers.
std::mt19937_64 Stream(uint64_t seed, uint64_t purpose) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), static_cast<uint32_t>(purpose)};
  return std::mt19937_64(seq);
}

std::vector<double> Sobol(size_t count, size_t dims, uint64_t seed) {
  boost::random::sobol engine(dims);
  std::vector<uint64_t> shift(dims, 0);
  if (seed != 0) {
    auto rng = Stream(seed, 1);
    for (auto& s : shift) s = rng();
  }
  std::vector<double> out(count * dims);
  for (size_t k = 0; k < count; ++k)
    for (size_t j = 0; j < dims; ++j) out[k * dims + j] = static_cast<double>(engine() ^ shift[j]) / kTwoTo64;
  return out;
}

double RadicalInverse(uint64_t n, unsigned base) {
  double inverse = 0, scale = 1.0 / base;
  for (; n > 0; n /= base, scale /= base) inverse += static_cast<double>(n % base) * scale;
  return inverse;
}

std::vector<unsigned> Primes(size_t n) {
  std::vector<unsigned> primes;
  for (unsigned c = 2; primes.size() < n; ++c)
    if (std::all_of(primes.begin(), primes.end(), [&](unsigned p) { return c % p != 0; })) primes.push_back(c);
  return primes;
}

std::vector<double> Halton(size_t count, size_t dims, uint64_t seed) {
  const auto primes = Primes(dims);
  std::vector<double> shift(dims, 0);
  if (seed != 0) {
    auto rng = Stream(seed, 2);
    std::uniform_real_distribution<double> u(0, 1);
    for (auto& s : shift) s = u(rng);
  }
  std::vector<double> out(count * dims);
  for (size_t k = 0; k < count; ++k)
    for (size_t j = 0; j < dims; ++j) {
      const double x = RadicalInverse(k + 1, primes[j]) + shift[j];  // k + 1: skip the zero point, as Sobol
      out[k * dims + j] = x - std::floor(x);
    }
  return out;
}

std::vector<double> LatinHypercube(size_t count, size_t dims, uint64_t seed) {
  auto rng = Stream(seed, 3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> out(count * dims);
  std::vector<size_t> strata(count);
  for (size_t j = 0; j < dims; ++j) {
    std::iota(strata.begin(), strata.end(), 0);
    std::shuffle(strata.begin(), strata.end(), rng);
    for (size_t k = 0; k < count; ++k)
      out[k * dims + j] = (static_cast<double>(strata[k]) + u(rng)) / static_cast<double>(count);
  }
  return out;
}

std::vector<double> Random(size_t count, size_t dims, uint64_t seed) {
  auto rng = Stream(seed, 4);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> out(count * dims);
  for (auto& x : out) x = u(rng);
  return out;
}

std::vector<double> Saltelli(size_t n, size_t dims, uint64_t seed) {
  // Always digitally shifted (seed + 1 is never 0): unshifted Sobol points
  // share coordinates across dimensions (the first is all 0.5), which would
  // make A_k = B_k in a column and AB_i a copy of A, the same case twice.
  const std::vector<double> ab = Sobol(n, 2 * dims, seed + 1);  // row k: A_k then B_k
  std::vector<double> out;
  out.reserve(n * (dims + 2) * dims);
  auto a = [&](size_t k, size_t j) { return ab[k * 2 * dims + j]; };
  auto b = [&](size_t k, size_t j) { return ab[k * 2 * dims + dims + j]; };
  for (size_t k = 0; k < n; ++k)
    for (size_t j = 0; j < dims; ++j) out.push_back(a(k, j));
  for (size_t k = 0; k < n; ++k)
    for (size_t j = 0; j < dims; ++j) out.push_back(b(k, j));
  for (size_t i = 0; i < dims; ++i)
    for (size_t k = 0; k < n; ++k)
      for (size_t j = 0; j < dims; ++j) out.push_back(j == i ? b(k, j) : a(k, j));
  return out;
}

}  // namespace

const char* ToString(SampleMethod m) {
  switch (m) {
    case SampleMethod::kSobol: return "sobol";
    case SampleMethod::kHalton: return "halton";
    case SampleMethod::kLatinHypercube: return "latin_hypercube";
    case SampleMethod::kRandom: return "random";
    default: return "saltelli";
  }
}

bool ParseSampleMethod(std::string_view word, SampleMethod& out) {
  for (SampleMethod m : {SampleMethod::kSobol, SampleMethod::kHalton, SampleMethod::kLatinHypercube, SampleMethod::kRandom,
                         SampleMethod::kSaltelli})
    if (word == ToString(m)) {
      out = m;
      return true;
    }
  return false;
}

size_t DesignPoints(SampleMethod method, size_t count, size_t dims) {
  return method == SampleMethod::kSaltelli ? count * (dims + 2) : count;
}

std::vector<double> UnitDesign(SampleMethod method, size_t count, size_t dims, uint64_t seed) {
  if (dims == 0 || dims > kMaxSampleAxes) throw std::invalid_argument("a design needs 1 to 64 axes");
  switch (method) {
    case SampleMethod::kSobol: return Sobol(count, dims, seed);
    case SampleMethod::kHalton: return Halton(count, dims, seed);
    case SampleMethod::kLatinHypercube: return LatinHypercube(count, dims, seed);
    case SampleMethod::kRandom: return Random(count, dims, seed);
    default: return Saltelli(count, dims, seed);
  }
}

double MapToRange(double u, double low, double high, bool log_scale) {
  if (!log_scale) return low + u * (high - low);
  return std::exp(std::log(low) + u * (std::log(high) - std::log(low)));
}

double L2StarDiscrepancy(const std::vector<double>& x, size_t d) {
  // T^2 = 3^-d - 2^(1-d)/n sum_k prod_j (1 - x_kj^2) + 1/n^2 sum_k sum_l prod_j (1 - max(x_kj, x_lj)).
  const size_t n = x.size() / d;
  double a = 0, b = 0;
  for (size_t k = 0; k < n; ++k) {
    double p = 1;
    for (size_t j = 0; j < d; ++j) p *= 1 - x[k * d + j] * x[k * d + j];
    a += p;
    for (size_t l = 0; l < n; ++l) {
      double q = 1;
      for (size_t j = 0; j < d; ++j) q *= 1 - std::max(x[k * d + j], x[l * d + j]);
      b += q;
    }
  }
  const double nn = static_cast<double>(n);
  return std::sqrt(std::pow(3.0, -static_cast<double>(d)) - std::pow(2.0, 1 - static_cast<double>(d)) / nn * a + b / (nn * nn));
}

}  // namespace studyrun::study
