#pragma once
// The normal force of the contact, N(delta, delta') >= 0 (the contract's
// "Transient model"): linear N = k_L delta + c_L delta', or Hunt-Crossley
// N = k_NL delta^m + c_NL delta^m delta'. Against a massless stator (Yu et
// al.'s rotor-only model, Eq. 17) the stator spring k_s acts in series with
// the contact: the force balance k_s x = N(delta - x) is solved at each call.
#include "engine/model/model.h"

namespace studyrun::transient {

class ContactLaw {
 public:
  ContactLaw(const model::Contact& contact, const model::Stator& stator);
  /// N for a penetration delta [m] and its rate [m/s]; 0 without contact.
  double NormalForce(double delta, double rate) const;

 private:
  model::Contact contact_;
  model::Stator stator_;
};

}  // namespace studyrun::transient
