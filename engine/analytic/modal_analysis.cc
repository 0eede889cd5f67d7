#include "engine/analytic/modal_analysis.h"

#include "engine/common/units.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/whirl_modes.h"

namespace studyrun::analytic {

std::vector<WhirlModePoint> EvaluateModal(const ModalConfig& config, const model::Model& m) {
  const model::ModalRotor full = model::MakeFullModalRotor(m.rotor, config.modes);
  std::vector<WhirlModePoint> out;
  for (double rpm : config.speeds_rpm) {
    int forward = 0, backward = 0;
    for (const auto& mode : model::WhirlModes(full, RpmToRadS(rpm), config.modes))
      out.push_back({rpm, mode.forward, mode.forward ? ++forward : ++backward, mode.frequency_hz, mode.damping_ratio});
  }
  return out;
}

}  // namespace studyrun::analytic
