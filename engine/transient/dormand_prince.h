#pragma once
// Adaptive Dormand-Prince 5(4) integrator (Hairer, Norsett & Wanner, "Solving
// ODEs I", with its continuous extension of order 4) for the rub model, with
// contact events: a step across which the contact state (delta > 0) changes is
// cut back to end just past the crossing, located on the dense output, so
// contact onset and separation are never stepped over blindly and every step
// integrates one smooth force law. With several contacts the contact state is
// the set of contacts that touch: a change at any of them is an event, and
// the step is cut back to end just past it.
//
// The system provides size(), Derivative(t, y, dy) (no throw, no allocation)
// and InContact(y) (a bool, or a set of contacts as bits: compared with ==).
// The observer is called on every accepted step with the
// step's dense output and returns an empty string to go on, or the reason to
// stop (a diverging motion, say), which ends the run as failed.
//
// A stop flag (set by Ctrl-C) is read every kStopCheckSteps attempted steps:
// a run of millions of steps then ends within a fraction of a second,
// marked interrupted (it is not a result).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "engine/transient/rub_system.h"

namespace studyrun::transient {

struct IntegratorOptions {
  double relative_tolerance = 1e-7;
  State absolute_scale;        ///< per-component absolute error scale
  double initial_step = 1e-5;  ///< [s]
  double max_step = 1e-2;      ///< [s]
  long max_steps = 50'000'000;
  const std::atomic<bool>* stop = nullptr;  ///< when set, the run ends at once as interrupted
};

/// Attempted steps between two reads of the stop flag: a relaxed load every
/// 64 steps of 7 derivative evaluations costs nothing, and 64 steps take
/// well under a millisecond.
inline constexpr long kStopCheckSteps = 64;

struct IntegrationOutcome {
  bool ok = true;
  bool interrupted = false;  ///< stopped by the stop flag before t1 (not ok)
  std::string error;
  double t_end = 0;
  long steps = 0, rejected = 0, events = 0;
};

/// Dense output of one accepted step [t0, t0 + h].
class DenseStep {
 public:
  double t0 = 0, h = 0;
  /// y(t0 + theta h), theta in [0, 1].
  void Eval(double theta, State& out) const {
    const double u = 1 - theta;
    out = r1 + theta * (r2 + u * (r3 + theta * (r4 + u * r5)));
  }
  State r1, r2, r3, r4, r5;
};

template <class System, class Observer>
IntegrationOutcome IntegrateDormandPrince(const System& sys, State y, double t0, double t1, const IntegratorOptions& o,
                                          Observer& observer) {
  // Butcher tableau of DOPRI5 and its error and dense-output weights.
  constexpr double c2 = 1. / 5, c3 = 3. / 10, c4 = 4. / 5, c5 = 8. / 9;
  constexpr double a21 = 1. / 5;
  constexpr double a31 = 3. / 40, a32 = 9. / 40;
  constexpr double a41 = 44. / 45, a42 = -56. / 15, a43 = 32. / 9;
  constexpr double a51 = 19372. / 6561, a52 = -25360. / 2187, a53 = 64448. / 6561, a54 = -212. / 729;
  constexpr double a61 = 9017. / 3168, a62 = -355. / 33, a63 = 46732. / 5247, a64 = 49. / 176, a65 = -5103. / 18656;
  constexpr double a71 = 35. / 384, a73 = 500. / 1113, a74 = 125. / 192, a75 = -2187. / 6784, a76 = 11. / 84;
  constexpr double e1 = 71. / 57600, e3 = -71. / 16695, e4 = 71. / 1920, e5 = -17253. / 339200, e6 = 22. / 525,
                   e7 = -1. / 40;
  constexpr double d1 = -12715105075. / 11282082432, d3 = 87487479700. / 32700410799, d4 = -10690763975. / 1880347072,
                   d5 = 701980252875. / 199316789632, d6 = -1453857185. / 822651844, d7 = 69997945. / 29380423;
  // Step-size control (PI controller, Hairer's constants).
  constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 10.0, kBeta = 0.04, kAlpha = 0.2 - kBeta * 0.75;

  IntegrationOutcome out;
  const int n = sys.size();
  State k1(n), k2(n), k3(n), k4(n), k5(n), k6(n), k7(n), ytmp(n), ynew(n), err(n), probe(n);
  DenseStep dense;
  double t = t0, h = std::min(o.initial_step, t1 - t0), err_old = 1e-4;
  auto contact = sys.InContact(y);
  sys.Derivative(t, y, k1);
  auto stages = [&](double step) {
    ytmp = y + step * a21 * k1;
    sys.Derivative(t + c2 * step, ytmp, k2);
    ytmp = y + step * (a31 * k1 + a32 * k2);
    sys.Derivative(t + c3 * step, ytmp, k3);
    ytmp = y + step * (a41 * k1 + a42 * k2 + a43 * k3);
    sys.Derivative(t + c4 * step, ytmp, k4);
    ytmp = y + step * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
    sys.Derivative(t + c5 * step, ytmp, k5);
    ytmp = y + step * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
    sys.Derivative(t + step, ytmp, k6);
    ynew = y + step * (a71 * k1 + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
    sys.Derivative(t + step, ynew, k7);
    err = step * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double scale = o.absolute_scale[i] + o.relative_tolerance * std::max(std::abs(y[i]), std::abs(ynew[i]));
      const double r = err[i] / scale;
      sum += r * r;
    }
    return std::sqrt(sum / n);
  };
  auto build_dense = [&](double step) {
    dense.t0 = t;
    dense.h = step;
    dense.r1 = y;
    dense.r2 = ynew - y;
    dense.r3 = step * k1 - dense.r2;
    dense.r4 = dense.r2 - step * k7 - dense.r3;
    dense.r5 = step * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
  };

  while (t < t1) {
    if (o.stop && (out.steps + out.rejected) % kStopCheckSteps == 0 && o.stop->load(std::memory_order_relaxed)) {
      out.ok = false;
      out.interrupted = true;
      out.error = "interrupted at t = " + std::to_string(t) + " s";
      break;
    }
    if (out.steps + out.rejected >= o.max_steps) {
      out.ok = false;
      out.error = "too many integration steps (" + std::to_string(o.max_steps) + ") at t = " + std::to_string(t) + " s";
      break;
    }
    h = std::min(h, t1 - t);
    const double e = stages(h);
    if (!std::isfinite(e)) {
      if (h <= 1e-14 * std::max(1.0, t)) {
        out.ok = false;
        out.error = "non-finite state at t = " + std::to_string(t) + " s";
        break;
      }
      h *= 0.1;
      ++out.rejected;
      continue;
    }
    if (e > 1.0) {
      h *= std::max(kMinFactor, kSafety * std::pow(e, -kAlpha));
      ++out.rejected;
      if (h < 1e-14 * std::max(1.0, t)) {
        out.ok = false;
        out.error = "step size underflow at t = " + std::to_string(t) + " s";
        break;
      }
      continue;
    }
    // Contact state changes inside the step: cut it back to the crossing.
    auto contact_new = sys.InContact(ynew);
    if (contact_new != contact) {
      build_dense(h);
      double lo = 0, hi = 1;
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        dense.Eval(mid, probe);
        (sys.InContact(probe) == contact ? lo : hi) = mid;
      }
      if (hi < 1 - 1e-12) {
        const double cut = h * hi * (1 + 1e-9);
        if (cut < h) {
          stages(cut);  // smaller than an accepted step: its error is smaller
          h = cut;
          contact_new = sys.InContact(ynew);
        }
      }
      ++out.events;
    }
    build_dense(h);
    t += h;
    y = ynew;
    k1 = k7;  // first-same-as-last
    contact = contact_new;  // of y (ynew, or the cut step's end)
    ++out.steps;
    if (std::string stop = observer(dense, y); !stop.empty()) {
      out.ok = false;
      out.error = std::move(stop);
      break;
    }
    const double factor = std::clamp(kSafety * std::pow(std::max(e, 1e-10), -kAlpha) * std::pow(err_old, kBeta),
                                     kMinFactor, kMaxFactor);
    err_old = std::max(e, 1e-4);
    h = std::min(h * factor, o.max_step);
  }
  out.t_end = t;
  return out;
}

}  // namespace studyrun::transient
