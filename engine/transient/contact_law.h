#pragma once
// The normal force of the contact, N(delta, delta') >= 0 (the contract's
// "Transient model"): linear N = k_L delta + c_L delta', or Hunt-Crossley
// N = k_NL delta^m + c_NL delta^m delta'. Against a rotor-only stator (Yu et
// al.'s Eq. 17: the stator does not move) the stator spring k_s acts in
// series with the contact: the force balance k_s x = N(delta - x) is solved
// at each call.
#include "engine/model/model.h"

namespace studyrun::transient {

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
