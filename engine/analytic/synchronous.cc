#include "engine/analytic/synchronous.h"

#include <cmath>

namespace studyrun::analytic {

std::vector<SynchronousRub> SolveSynchronousRub(const Receptance& s, double omega, double imbalance, double clearance,
                                                double mu, double normal_compliance) {
  std::vector<SynchronousRub> out;
  // (alpha + beta)(1 + j mu) + gamma: gamma deflects along the normal only.
  const Complex b = (s.Rotor(omega) + s.Stator(omega)) * Complex(1, mu) + normal_compliance;
  const Complex drive = s.RotorCross(omega) * imbalance * omega * omega;  // alpha_u m a omega^2
  // |C_r + b N|^2 = |drive|^2:  |b|^2 N^2 + 2 C_r Re(b) N + C_r^2 - |drive|^2 = 0
  const double qa = std::norm(b), qb = 2 * clearance * b.real(), qc = clearance * clearance - std::norm(drive);
  const double disc = qb * qb - 4 * qa * qc;
  if (qa == 0 || disc < 0 || std::abs(drive) == 0) return out;
  const double root = std::sqrt(disc);
  // Stable quadratic roots (no cancellation).
  const double q = -0.5 * (qb + std::copysign(root, qb));
  double roots[2] = {q / qa, q != 0 ? qc / q : -qb / qa};
  if (roots[0] < roots[1]) std::swap(roots[0], roots[1]);
  for (int i = 0; i < 2; ++i) {
    const double n = roots[i];
    if (!(n > 0) || (i == 1 && disc == 0)) continue;
    out.push_back({n, std::arg((clearance + b * n) / drive)});
  }
  return out;
}

}  // namespace studyrun::analytic
