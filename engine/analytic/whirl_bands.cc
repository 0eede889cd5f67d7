#include "engine/analytic/whirl_bands.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>

#include "engine/common/units.h"

namespace studyrun::analytic {

namespace {

// Samples per decade of the background geometric grid. The grid is anchored
// at fixed frequencies (10^(k/16) rad/s), so the samples below any frequency,
// and hence the bands found there, do not depend on where the sweep ends.
constexpr int kSamplesPerDecade = 16;
// The grid starts this far below the lowest resonance: S is static-like there
// (Re S > 0, g > 0), whatever max_frequency is.
constexpr double kLowestRelativeToResonance = 1e-3;
// Without any resonance (massless stator, every mode shape zero at the
// contact) S is constant; sample a token range below max_frequency.
constexpr double kLowestRelativeFrequency = 1e-5;
// Around a resonance omega_n with damping ratio zeta the peak has half-width
// zeta*omega_n: samples start at zeta/8 from it and grow by this ratio.
constexpr double kResonanceStepRatio = 1.4;
constexpr double kResonanceFirstOffset = 0.125;
// Floor for the relative peak width of (nearly) undamped resonances.
constexpr double kMinimumRelativeWidth = 1e-10;
// Root and minimum refinement: relative precision in bits (~1e-14).
constexpr int kRootBits = 46;
constexpr std::uintmax_t kMaxIterations = 200;

// The anchored grid point 10^(k/16) [rad/s]: a table over +-30 decades (the
// same pow, computed once), pow itself beyond.
double GridPoint(long k) {
  constexpr long kTableHalf = 30 * kSamplesPerDecade;
  static const std::vector<double> table = [] {
    std::vector<double> t(2 * kTableHalf + 1);
    for (long i = -kTableHalf; i <= kTableHalf; ++i)
      t[static_cast<size_t>(i + kTableHalf)] = std::pow(10.0, static_cast<double>(i) / kSamplesPerDecade);
    return t;
  }();
  if (k >= -kTableHalf && k <= kTableHalf) return table[static_cast<size_t>(k + kTableHalf)];
  return std::pow(10.0, static_cast<double>(k) / kSamplesPerDecade);
}

// Sample frequencies in (0, max_w], ascending: the anchored geometric grid and,
// around each resonance, offsets growing geometrically from a fraction of its
// peak half-width. Built as sorted runs and merged (cheaper than a sort).
template <class Response>
void SampleFrequencies(const Response& s, double max_w, std::vector<double>& w, std::vector<double>& scratch) {
  const auto resonances = s.Resonances();
  double lowest = HUGE_VAL;
  for (const auto& r : resonances) lowest = std::min(lowest, r.frequency);
  const double lo = std::isfinite(lowest) ? lowest * kLowestRelativeToResonance : max_w * kLowestRelativeFrequency;
  w.clear();
  const auto first = static_cast<long>(std::floor(kSamplesPerDecade * std::log10(lo)));
  for (long k = first;; ++k) {
    const double x = GridPoint(k);
    if (x >= max_w) break;
    w.push_back(x);
  }
  if (w.empty()) w.push_back(0.5 * max_w);
  w.push_back(max_w);
  const double low_end = w.front();
  for (const auto& r : resonances) {
    if (r.frequency - r.frequency * kResonanceFirstOffset * r.damping_ratio > max_w) continue;
    const double width = std::max(r.damping_ratio, kMinimumRelativeWidth) * r.frequency;
    const size_t run_start = w.size();
    for (double d = kResonanceFirstOffset * width; d < r.frequency; d *= kResonanceStepRatio) w.push_back(r.frequency - d);
    std::reverse(w.begin() + static_cast<long>(run_start), w.end());
    w.push_back(r.frequency);
    for (double d = kResonanceFirstOffset * width; d < r.frequency; d *= kResonanceStepRatio) w.push_back(r.frequency + d);
    scratch.resize(w.size());
    std::merge(w.begin(), w.begin() + static_cast<long>(run_start), w.begin() + static_cast<long>(run_start), w.end(),
               scratch.begin());
    w.swap(scratch);
  }
  w.erase(std::remove_if(w.begin(), w.end(), [&](double f) { return !(f >= low_end && f <= max_w); }), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
}

// A sign change of f in [a, b] (f(a) and f(b) on either side of 0), refined
// with TOMS 748. Should TOMS 748 refuse (a value that is not finite, rounding
// that loses the bracket), bisection on the sign finishes the job: a solver's
// complaint never becomes a case failure.
template <class F>
double Root(F f, double a, double b, double fa, double fb) {
  if (std::isfinite(fa) && std::isfinite(fb) && (fa <= 0) != (fb <= 0) && fa != 0 && fb != 0) {
    try {
      std::uintmax_t iterations = kMaxIterations;
      auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(kRootBits),
                                                 iterations);
      return 0.5 * (r.first + r.second);
    } catch (const std::exception&) {
    }
  }
  if (fa == 0) return a;
  if (fb == 0) return b;
  const bool a_inside = fa <= 0;
  for (int i = 0; i < 200 && b - a > 1e-15 * std::abs(b); ++i) {
    const double m = 0.5 * (a + b);
    (((f(m) <= 0) == a_inside) ? a : b) = m;
  }
  return 0.5 * (a + b);
}

template <class F>
std::pair<double, double> Minimum(F f, double a, double b, int bits = kRootBits / 2) {
  std::uintmax_t iterations = kMaxIterations;
  return boost::math::tools::brent_find_minima(f, a, b, bits, iterations);
}
// The any-band threshold's minimum: f is flat there, so 2^-12 in frequency
// is ~1e-7 in mu* and takes half the evaluations of the first band's.
constexpr int kAnyBandMinimumBits = 12;

// What the analysis reads of a response: a Receptance (one contact, its
// inline and vectorised sweep) or any BackwardResponse (whirl_bands.h).
Complex PoleFreeOf(const Receptance& s, double x) { return s.BackwardPoleFree(x); }
Complex PoleFreeOf(const BackwardResponse& s, double x) { return s.PoleFree(x); }
double PoleWeightOf(const Receptance& s, double x) { return s.PoleWeight(x); }
double PoleWeightOf(const BackwardResponse&, double) { return 1; }
void PoleFreeOf(const Receptance& s, const double* x, size_t n, double* re, double* im) { s.BackwardPoleFree(x, n, re, im); }
void PoleFreeOf(const BackwardResponse& s, const double* x, size_t n, double* re, double* im) { s.PoleFree(x, n, re, im); }
// On anisotropic supports a frequency where the contact gap's orbit has a
// forward circle at least as large as its backward one (|a_fb| >= |S|,
// anisotropy_coupling.h) does not precess backward at all (a Receptance's
// only; a several-contact response is isotropic).
bool BackwardOrbitOf(const Receptance& s, double w) {
  return !s.Anisotropic() || std::abs(s.BackwardCoupling(w)) < std::abs(s.Backward(w));
}
bool BackwardOrbitOf(const BackwardResponse&, double) { return true; }

// The parts of (w.front(), max_w] where f <= 0, from its samples fs on w:
// sign changes between samples, plus pairs hidden between samples around a
// local extremum of f (a narrow band, or a narrow gap in a band), each root
// refined with TOMS 748. An interval still open at max_w is clipped there.
template <class F>
std::vector<WhirlBand> NonPositiveIntervals(F gf, const std::vector<double>& w, const std::vector<double>& g,
                                            double max_frequency_hz) {
  const size_t n = w.size();
  std::vector<double> roots;
  for (size_t i = 0; i + 1 < n; ++i) {
    if ((g[i] <= 0) != (g[i + 1] <= 0)) roots.push_back(Root(gf, w[i], w[i + 1], g[i], g[i + 1]));
    if (i == 0 || i + 1 >= n) continue;
    const bool valley = g[i] > 0 && g[i] < g[i - 1] && g[i] <= g[i + 1];
    const bool peak = g[i] <= 0 && g[i] > g[i - 1] && g[i] >= g[i + 1];
    if (!valley && !peak) continue;
    const double sign = valley ? 1.0 : -1.0;
    const auto m = Minimum([&](double x) { return sign * gf(x); }, w[i - 1], w[i + 1]);
    const double gm = sign * m.second;  // the extreme value of g near sample i
    if (valley ? gm < 0 : gm > 0) {     // it crosses zero: two roots around m.first
      roots.push_back(Root(gf, w[i - 1], m.first, g[i - 1], gm));
      roots.push_back(Root(gf, m.first, w[i + 1], gm, g[i + 1]));
    }
  }
  std::sort(roots.begin(), roots.end());
  // Roots alternate entry / exit from the low end's side.
  std::vector<WhirlBand> out;
  bool inside = g.front() <= 0;
  double entry = w.front();
  for (double r : roots) {
    if (!inside) {
      entry = r;
    } else if (r > entry) {
      out.push_back({entry / kTwoPi, r / kTwoPi, false});
    }
    inside = !inside;
  }
  if (inside) out.push_back({entry / kTwoPi, max_frequency_hz, true});
  return out;
}

}  // namespace

bool NormalCompliance::HuntCrossleyIsLinear() const { return hc_stiffness > 0 && hc_exponent == 1; }

double NormalCompliance::LinearSprings() const { return springs + (HuntCrossleyIsLinear() ? 1 / hc_stiffness : 0.0); }

double NormalCompliance::FoldSlope() const {
  if (!(hc_stiffness > 0) || !(hc_exponent < 1)) return 0;
  // max over N of a N - (N/k)^p is a N* (1 - 1/p) at N* = (a k^p / p)^(1/(p-1)),
  // increasing in a; it reaches C_r at this a.
  const double p = 1 / hc_exponent;
  return std::pow(clearance * p / (p - 1), (p - 1) / p) * std::pow(p, 1 / p) / hc_stiffness;
}

std::optional<double> NormalCompliance::FoldForce() const {
  const double a = FoldSlope();
  if (!(a > 0)) return std::nullopt;
  const double p = 1 / hc_exponent;
  return std::pow(a * std::pow(hc_stiffness, p) / p, 1 / (p - 1));
}

double NormalCompliance::Deflection(double n) const {
  if (HuntCrossleyIsLinear() || !(hc_stiffness > 0)) return LinearSprings() * n;
  return springs * n + std::pow(n / hc_stiffness, 1 / hc_exponent);
}

std::optional<double> NormalCompliance::RollingForce(Complex s) const {
  if (!(s.real() < 0)) return std::nullopt;
  // a N = C_r + delta(N), a = |S|^2 / (-Re S): the slope left after the springs.
  const double slope = std::norm(s) / -s.real() - LinearSprings();
  if (!(slope > 0)) return std::nullopt;
  const double linear = clearance / slope;
  if (!(hc_stiffness > 0) || HuntCrossleyIsLinear()) return linear;
  const double p = 1 / hc_exponent;
  auto f = [&](double n) { return slope * n - clearance - std::pow(n / hc_stiffness, p); };
  if (p > 1) {
    // f is concave, increasing up to its maximum at N* (beyond a double's range
    // as m -> 1): the smaller root (the orbit that tends to the rigid one as
    // k_NL grows), doubling from the rigid orbit's force but never past N*.
    const double top = std::exp((std::log(slope) + p * std::log(hc_stiffness) - std::log(p)) / (p - 1));
    double lo = 0, hi = std::min(linear, top);
    for (int i = 0; i < 2000 && f(hi) <= 0 && hi < top; ++i) {
      lo = hi;
      hi = std::min(2 * hi, top);
    }
    if (!(f(hi) > 0)) return std::nullopt;
    return Root(f, lo, hi, f(lo), f(hi));
  }
  // f is convex from f(0) = -C_r: one root, beyond the rigid orbit's force.
  double lo = 0, hi = linear;
  for (int i = 0; i < 200 && f(hi) <= 0; ++i) {
    lo = hi;
    hi *= 2;
  }
  if (f(hi) <= 0) return std::nullopt;
  return Root(f, lo, hi, f(lo), f(hi));
}

double RequiredFriction(const Receptance& s, double frequency_hz) {
  const Complex v = s.Backward(kTwoPi * frequency_hz);
  return -v.imag() / v.real();
}

double RollingSpeedRpm(double precession_hz, double clearance, double radius) {
  return precession_hz * 60.0 * clearance / radius;
}

namespace {

// The parts of `bands` where the rolling amplitude exists (h > 0 on the
// samples, edges refined): the band edges the normal compliance adds.
std::vector<WhirlBand> WhereAmplitudeExists(const std::vector<WhirlBand>& bands, const std::vector<double>& w,
                                            const std::vector<double>& h, const std::function<double(double)>& hf,
                                            double max_w, std::optional<double>& first_divergence) {
  std::vector<std::pair<double, double>> exists;  // [rad/s]
  const size_t n = w.size();
  bool inside = h.front() > 0;
  double entry = w.front();
  for (size_t i = 0; i + 1 < n; ++i) {
    if ((h[i] > 0) == (h[i + 1] > 0)) continue;
    // hf <= 0 marks "no orbit", the side Root treats as inside.
    const double r = Root([&](double x) { return -hf(x); }, w[i], w[i + 1], -h[i], -h[i + 1]);
    if (inside) {
      exists.emplace_back(entry, r);
      if (!first_divergence) first_divergence = r / kTwoPi;
    } else {
      entry = r;
    }
    inside = !inside;
  }
  if (inside) exists.emplace_back(entry, max_w);
  std::vector<WhirlBand> out;
  for (const auto& b : bands)
    for (const auto& e : exists) {
      const double lo = std::max(b.low_hz, e.first / kTwoPi), hi = std::min(b.high_hz, e.second / kTwoPi);
      const bool cut = e.second / kTwoPi < b.high_hz;  // the amplitude limit ends it, not mu*
      if (lo < hi) out.push_back({lo, hi, b.clipped && !cut, cut});
    }
  return out;
}

}  // namespace

WhirlAnalysis AnalyzeWhirl(const Receptance& s, double mu, double max_frequency_hz) {
  NormalCompliance normal;
  normal.springs = s.StatorNormalCompliance();
  return AnalyzeWhirl(s, mu, max_frequency_hz, normal);
}

namespace {

// The analysis of Eq. (12) over one response. `rolling_sense`: the response
// is not known to have Im > 0 (a BackwardResponse): a band also needs
// Im >= 0 (friction in the backward-rolling sense, mu* >= 0), the jump an
// upward Re crossing where Im > 0 (a +inf -> -inf jump, not -inf -> +inf),
// and the friction thresholds (defined for Im > 0) are left out.
template <class Response>
WhirlAnalysis AnalyzeOver(const Response& s, double mu, double max_frequency_hz, const NormalCompliance& normal,
                          bool rolling_sense) {
  WhirlAnalysis out;
  // Without damping Im S = 0, so mu* = 0 wherever Re S < 0: Eq. (12) asks 0 < mu*.
  if (!s.IsDamped()) return out;
  const double max_w = kTwoPi * max_frequency_hz;
  // Per-thread buffers: no allocation per case once warm.
  thread_local std::vector<double> w, scratch, g, re, im;
  SampleFrequencies(s, max_w, w, scratch);
  const size_t n = w.size();
  g.resize(n);
  re.resize(n);
  im.resize(n);
  // W S (Receptance::BackwardPoleFree): finite at undamped resonances, with
  // the signs of S, so g = Im + mu Re keeps its roots and loses its poles.
  PoleFreeOf(s, w.data(), n, re.data(), im.data());
  for (size_t i = 0; i < n; ++i) g[i] = im[i] + mu * re[i];
  auto gf = [&](double x) {
    const Complex v = PoleFreeOf(s, x);
    return v.imag() + mu * v.real();
  };
  auto ref = [&](double x) { return PoleFreeOf(s, x).real(); };

  // g > 0 at the low end (static compliance, Re S > 0) for one contact's S.
  out.bands = NonPositiveIntervals(gf, w, g, max_frequency_hz);
  if (rolling_sense) {  // and Im >= 0: -Im <= 0
    thread_local std::vector<double> minus_im;
    minus_im.resize(n);
    for (size_t i = 0; i < n; ++i) minus_im[i] = -im[i];
    out.bands = IntersectBands(out.bands, NonPositiveIntervals([&](double x) { return -PoleFreeOf(s, x).imag(); }, w, minus_im,
                                                          max_frequency_hz));
  }

  // The normal compliance's amplitude limit, h = |S|^2 + springs Re S > 0,
  // in the pole-free form W^2 h = |W S|^2 + springs W Re(W S) (same sign).
  // A Hunt-Crossley law of exponent < 1 moves the limit by its fold slope.
  const double springs = normal.LinearSprings() + normal.FoldSlope();
  auto hf = [&](double x) {
    const Complex v = PoleFreeOf(s, x);
    return std::norm(v) + springs * PoleWeightOf(s, x) * v.real();
  };
  thread_local std::vector<double> h;
  std::optional<double> divergence_hz;
  if (springs > 0) {
    h.resize(n);
    for (size_t i = 0; i < n; ++i) h[i] = std::norm(Complex(re[i], im[i])) + springs * PoleWeightOf(s, w[i]) * re[i];
    out.bands = WhereAmplitudeExists(out.bands, w, h, hf, max_w, divergence_hz);
  }
  auto orbit_exists = [&](size_t i) { return springs <= 0 || h[i] > 0; };

  if (rolling_sense) {
    // The first upward crossing of Re = 0 with Im > 0 on both sides: mu*
    // jumps from +inf to -inf there (with Im < 0 it would jump the other way).
    for (size_t i = 0; i + 1 < n; ++i)
      if (re[i] < 0 && re[i + 1] >= 0 && im[i] > 0 && im[i + 1] > 0) {
        out.sign_change_hz = Root(ref, w[i], w[i + 1], re[i], re[i + 1]) / kTwoPi;
        break;
      }
    if (out.sign_change_hz)
      for (const auto& band : out.bands)
        if (!band.clipped && band.high_hz <= *out.sign_change_hz) out.whip_hz = band.high_hz;
    return out;
  }

  // First region where Re S < 0: its upward zero crossing is the first
  // +inf -> -inf jump of mu*, and its lowest mu* is the friction threshold.
  // On anisotropic supports a sample where the contact gap's orbit has a
  // forward circle at least as large as its backward one (|a_fb| >= |S|,
  // anisotropy_coupling.h) does not precess backward at all: Black's model
  // says nothing there, and the brief Re S < 0 dip between the split x and y
  // resonances of a mode is not the first region (nor its upward crossing
  // the pinned frequency).
  auto backward_orbit = [&](size_t i) { return BackwardOrbitOf(s, w[i]); };
  size_t first = 0;
  while (first < n && (re[first] >= 0 || !backward_orbit(first))) ++first;
  if (first < n) {
    size_t last = first;
    while (last + 1 < n && re[last + 1] < 0) ++last;
    if (last + 1 < n) out.sign_change_hz = Root(ref, w[last], w[last + 1], re[last], re[last + 1]) / kTwoPi;
    size_t best = first;
    while (best < last && !orbit_exists(best)) ++best;
    for (size_t i = first; i <= last; ++i)
      if (orbit_exists(i) && -im[i] / re[i] < -im[best] / re[best]) best = i;
    const double a = w[best > 0 ? best - 1 : 0];
    const double b = w[std::min(best + 1, n - 1)];
    if (orbit_exists(best)) {
    const auto m = Minimum(
        [&](double x) {
          const Complex v = PoleFreeOf(s, x);
          return v.real() < 0 && (springs <= 0 || hf(x) > 0) ? -v.imag() / v.real() : HUGE_VAL;
        },
        a, b);
    const double sampled = -im[best] / re[best];
    out.friction_threshold = std::min(m.second, sampled);
    out.friction_threshold_hz = (m.second < sampled ? m.first : w[best]) / kTwoPi;
    }
  }

  // The any-band threshold: the lowest sampled mu* over every Re S < 0
  // sample where an orbit exists, refined between its neighbours. Where that
  // sample lies in the first region it is the first region's threshold
  // itself, so the two agree to the bit there.
  {
    size_t best = n;
    for (size_t i = 0; i < n; ++i)
      if (re[i] < 0 && orbit_exists(i) && (best == n || -im[i] / re[i] < -im[best] / re[best])) best = i;
    if (best < n) {
      const double sampled = -im[best] / re[best];
      if (out.friction_threshold && !(sampled < *out.friction_threshold)) {
        out.any_band_friction_threshold = out.friction_threshold;
        out.any_band_friction_threshold_hz = out.friction_threshold_hz;
      } else {
        const auto m = Minimum(
            [&](double x) {
              const Complex v = PoleFreeOf(s, x);
              return v.real() < 0 && (springs <= 0 || hf(x) > 0) ? -v.imag() / v.real() : HUGE_VAL;
            },
            w[best > 0 ? best - 1 : 0], w[std::min(best + 1, n - 1)], kAnyBandMinimumBits);
        out.any_band_friction_threshold = std::min(m.second, sampled);
        out.any_band_friction_threshold_hz = (m.second < sampled ? m.first : w[best]) / kTwoPi;
        if (out.friction_threshold && *out.friction_threshold < *out.any_band_friction_threshold) {
          out.any_band_friction_threshold = out.friction_threshold;
          out.any_band_friction_threshold_hz = out.friction_threshold_hz;
        }
      }
    }
  }

  if (divergence_hz && (!out.sign_change_hz || *divergence_hz < *out.sign_change_hz)) out.sign_change_hz = divergence_hz;
  if (out.sign_change_hz) {
    for (const auto& band : out.bands)
      if (!band.clipped && band.high_hz <= *out.sign_change_hz) out.whip_hz = band.high_hz;
  }
  return out;
}

}  // namespace

WhirlAnalysis AnalyzeWhirl(const Receptance& s, double mu, double max_frequency_hz, const NormalCompliance& normal) {
  return AnalyzeOver(s, mu, max_frequency_hz, normal, false);
}

std::vector<WhirlBand> IntersectBands(const std::vector<WhirlBand>& a, const std::vector<WhirlBand>& b) {
  std::vector<WhirlBand> out;
  for (size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    const double lo = std::max(a[i].low_hz, b[j].low_hz), hi = std::min(a[i].high_hz, b[j].high_hz);
    if (lo < hi) out.push_back({lo, hi, a[i].clipped && b[j].clipped, false});
    (a[i].high_hz < b[j].high_hz ? i : j)++;
  }
  return out;
}

void BackwardResponse::PoleFree(const double* omega, size_t n, double* re, double* im) const {
  for (size_t i = 0; i < n; ++i) {
    const Complex v = PoleFree(omega[i]);
    re[i] = v.real();
    im[i] = v.imag();
  }
}

WhirlAnalysis AnalyzeBackwardResponse(const BackwardResponse& x, double mu, double max_frequency_hz) {
  return AnalyzeOver(x, mu, max_frequency_hz, NormalCompliance{}, true);
}

}  // namespace studyrun::analytic
