#include "engine/analytic/modal_analysis.h"

#include "engine/common/units.h"
#include "engine/model/bearing_coefficients.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/two_plane.h"
#include "engine/model/whirl_modes.h"

namespace studyrun::analytic {

namespace {

std::vector<WhirlModePoint> TwoPlaneModal(const ModalConfig& config, const model::FiniteElementRotor& fe) {
  const model::TwoPlaneRotor rotor(fe);
  std::vector<WhirlModePoint> out;
  for (double rpm : config.speeds_rpm) {
    int k[3] = {0, 0, 0};
    for (const auto& mode : rotor.WhirlModes(RpmToRadS(rpm), config.modes)) {
      const bool forward = mode.whirl == model::Whirl::kForward, mixed = mode.whirl == model::Whirl::kMixed;
      out.push_back({rpm, forward, mixed, ++k[static_cast<int>(mode.whirl)], mode.frequency_hz, mode.damping_ratio});
    }
  }
  return out;
}

}  // namespace

std::vector<WhirlModePoint> EvaluateModal(const ModalConfig& config, const model::Model& m) {
  if (m.rotor.type == model::RotorType::kFiniteElement && !model::HasIsotropicSupports(m.rotor.fe))
    return TwoPlaneModal(config, m.rotor.fe);
  const model::ModalRotor full = model::MakeFullModalRotor(m.rotor, config.modes);
  std::vector<WhirlModePoint> out;
  for (double rpm : config.speeds_rpm) {
    int forward = 0, backward = 0;
    for (const auto& mode : model::WhirlModes(full, RpmToRadS(rpm), config.modes))
      out.push_back({rpm, mode.forward, false, mode.forward ? ++forward : ++backward, mode.frequency_hz, mode.damping_ratio});
  }
  return out;
}

}  // namespace studyrun::analytic
