#pragma once
// The modal analysis (analyses.modal, the `modes` view, the Campbell
// diagram): the whirl modes of the rotor's full model (every mode of a
// finite-element mesh, not the truncated set the rub analyses keep) at each
// requested running speed, with the gyroscopic moments at that speed.
#include <vector>

#include "engine/model/model.h"

namespace studyrun::analytic {

struct ModalConfig {
  std::vector<double> speeds_rpm;  ///< running speeds >= 0 [rpm]
  int modes = 16;                  ///< frequencies kept per whirl direction at each speed
};

struct WhirlModePoint {
  double speed_rpm = 0;
  bool forward = true;
  bool mixed = false;        ///< two-plane model: the nodes' orbits turn both ways (`forward` then false)
  int k = 1;                 ///< 1 = the lowest of its direction at its speed
  double frequency_hz = 0;
  double damping_ratio = 0;
};

/// The modal analysis of one case, speeds in the order given. A
/// finite-element rotor on anisotropic or cross-coupled bearings or seals is
/// solved on the two-plane model (two_plane.h); every other rotor on its
/// one-plane complex model.
std::vector<WhirlModePoint> EvaluateModal(const ModalConfig& config, const model::Model& model);

}  // namespace studyrun::analytic
