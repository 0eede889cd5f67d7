#include "engine/transient/contact_law.h"

#include <algorithm>
#include <cmath>

#include "engine/model/stator_description.h"

namespace studyrun::transient {

ContactLaw::ContactLaw(const model::Contact& contact, const model::Stator& stator)
    : contact_(contact) {
  const model::StatorDescription d = model::DescribeStator(stator);
  series_ = d.form == model::StatorDescription::Form::kSeriesSpring;
  series_stiffness_ = d.stiffness;
}

double ContactLaw::Elastic(double delta) const {
  if (delta <= 0) return 0;
  return contact_.law == model::ContactLaw::kLinear ? contact_.stiffness * delta
                                                    : contact_.stiffness * std::pow(delta, contact_.exponent);
}

double ContactLaw::Viscous(double delta) const {
  if (delta <= 0) return 0;
  return contact_.law == model::ContactLaw::kLinear ? contact_.damping : contact_.damping * std::pow(delta, contact_.exponent);
}

double ContactLaw::ContactShare(double delta, double ks) const {
  if (delta <= 0) return delta;
  const double k = contact_.stiffness;
  if (contact_.law == model::ContactLaw::kLinear) return ks * delta / (ks + k);
  // k_s x = k_NL (delta - x)^m, solved by Newton on the contact share
  // d = delta - x (monotone, bracketed in (0, delta]).
  const double e = contact_.exponent;
  double d = delta * 0.5, lo = 0, hi = delta;
  for (int i = 0; i < 60; ++i) {
    const double g = k * std::pow(d, e) - ks * (delta - d);
    (g > 0 ? hi : lo) = d;
    const double dg = k * e * std::pow(d, e - 1) + ks;
    double next = d - g / dg;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - d) <= 1e-15 * delta) return next;
    d = next;
  }
  return d;
}

double ContactLaw::ElasticSlope(double delta) const {
  if (delta <= 0) return 0;
  return contact_.law == model::ContactLaw::kLinear
             ? contact_.stiffness
             : contact_.stiffness * contact_.exponent * std::pow(delta, contact_.exponent - 1);
}

double ContactLaw::NormalForce(double delta, double rate) const {
  if (delta <= 0) return 0;
  if (!series_) {  // written out (not Elastic + Viscous): called at every right-hand side
    double n;
    if (contact_.law == model::ContactLaw::kLinear) {
      n = contact_.stiffness * delta + contact_.damping * rate;
    } else {
      const double dm = std::pow(delta, contact_.exponent);
      n = contact_.stiffness * dm + contact_.damping * dm * rate;
    }
    return n > 0 ? n : 0;
  }
  // Rotor-only stator: k_s in series with the contact (Yu et al.'s Eq. 17);
  // the contact's damping acts on the whole rate.
  const double d = ContactShare(delta, series_stiffness_);
  return std::max(0.0, Elastic(d) + Viscous(d) * rate);
}

}  // namespace studyrun::transient
