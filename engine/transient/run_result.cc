#include "engine/transient/run_result.h"

namespace studyrun::transient {

const std::vector<RegimeInfo>& Regimes() {
  static const std::vector<RegimeInfo> regimes = {
      {Regime::kNoContact, "no_contact", "no contact in the settled window"},
      {Regime::kPartialRub, "partial_rub", "intermittent contact: contact fraction < 0.99"},
      {Regime::kForwardRub, "forward_rub", "full contact, forward precession"},
      {Regime::kBackwardWhirl, "backward_whirl", "full contact, backward precession rolling: slip ratio < 0.05"},
      {Regime::kBackwardWhip, "backward_whip", "full contact, backward precession slipping: slip ratio >= 0.05"},
      {Regime::kFailed, "failed", "the run failed (diverged, integrator breakdown); see its error"},
  };
  return regimes;
}

const char* Name(Regime r) { return Regimes()[static_cast<size_t>(r)].name; }

}  // namespace studyrun::transient
