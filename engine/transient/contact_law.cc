#include "engine/transient/contact_law.h"

#include <cmath>

namespace studyrun::transient {

ContactLaw::ContactLaw(const model::Contact& contact, const model::Stator& stator) : contact_(contact), stator_(stator) {}

double ContactLaw::NormalForce(double delta, double rate) const {
  if (delta <= 0) return 0;
  const double k = contact_.stiffness, c = contact_.damping;
  double n;
  if (stator_.mass > 0) {
    if (contact_.law == model::ContactLaw::kLinear) {
      n = k * delta + c * rate;
    } else {
      const double dm = std::pow(delta, contact_.exponent);
      n = k * dm + c * dm * rate;
    }
  } else if (contact_.law == model::ContactLaw::kLinear) {
    // Massless stator: k_s in series with k_L (Yu et al.'s rotor-only model).
    const double ks = stator_.stiffness;
    n = ks * k / (ks + k) * delta + c * rate;
  } else {
    // Series with Hunt-Crossley: k_s x = k_NL (delta - x)^m, solved by Newton on
    // the contact share d = delta - x (monotone, bracketed in (0, delta]).
    const double ks = stator_.stiffness, e = contact_.exponent;
    double d = delta * 0.5, lo = 0, hi = delta;
    for (int i = 0; i < 60; ++i) {
      const double g = k * std::pow(d, e) - ks * (delta - d);
      (g > 0 ? hi : lo) = d;
      const double dg = k * e * std::pow(d, e - 1) + ks;
      double next = d - g / dg;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - d) <= 1e-15 * delta) {
        d = next;
        break;
      }
      d = next;
    }
    const double dm = std::pow(d, e);
    n = k * dm + c * dm * rate;
  }
  return n > 0 ? n : 0;
}

}  // namespace studyrun::transient
