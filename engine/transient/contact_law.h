#pragma once
// The normal force of the contact, N(delta, delta') >= 0 (the contract's
// "Transient model"): linear N = k_L delta + c_L delta', or Hunt-Crossley
// N = k_NL delta^m + c_NL delta^m delta'. Against a rotor-only stator (Yu et
// al.'s Eq. 17: the stator does not move) the stator spring k_s acts in
// series with the contact: the force balance k_s x = N(delta - x) is solved
// at each call.
#include <cmath>

#include "engine/model/model.h"

namespace studyrun::transient {

/// tanh(x), the regularised sgn of the slip law, without the library call
/// where it saturates: for |x| >= 22 tanh(x) rounds to +-1 exactly (1 -
/// tanh(22) = 1.6e-19, far below half an ulp of 1), which is what glibc's
/// tanh returns there too (the same bits), and sliding contacts sit there
/// (V_t / v_s of a whip is in the hundreds). Called at every right-hand side.
inline double SlipSign(double x) {
  if (x >= 22) return 1.0;
  if (x <= -22) return -1.0;
  return std::tanh(x);
}

class ContactLaw {
 public:
  ContactLaw(const model::Contact& contact, const model::Stator& stator);
  /// N for a penetration delta [m] and its rate [m/s]; 0 without contact.
  double NormalForce(double delta, double rate) const;
  /// N = Elastic(delta) + Viscous(delta) * rate before the N >= 0 clamp (no
  /// stator spring in series): the parts the massless stator's solve needs.
  double Elastic(double delta) const;
  double Viscous(double delta) const;
  /// dElastic/ddelta [N/m].
  double ElasticSlope(double delta) const;
  /// The contact's share d of a normal deflection delta shared with a spring
  /// k_s in series: k_s (delta - d) = Elastic(d).
  double ContactShare(double delta, double ks) const;

 private:
  model::Contact contact_;
  bool series_ = false;  // a series-spring stator (rotor_only): k_s in series with the contact
  double series_stiffness_ = 0;
};

}  // namespace studyrun::transient
