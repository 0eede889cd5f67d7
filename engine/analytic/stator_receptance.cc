#include "engine/analytic/stator_receptance.h"

#include <cmath>
#include <limits>

#include "engine/common/units.h"
#include "engine/model/stator_modes.h"

namespace studyrun::analytic {

using model::StatorType;

StatorReceptance::StatorReceptance(const model::Stator& s) : stator_(s) {
  switch (s.type) {
    case StatorType::kPointMass:
      static_stiffness_ = s.stiffness;
      damped_ = s.damping > 0;
      if (s.mass > 0) {
        const double w = std::sqrt(s.stiffness / s.mass);
        terms_.push_back({s.stiffness / s.mass, s.damping / s.mass, 1 / s.mass});
        resonances_.push_back({w, s.damping / (2 * std::sqrt(s.stiffness * s.mass))});
      }
      break;
    case StatorType::kRotorOnly:
      normal_compliance_ = 1 / s.stiffness;
      static_stiffness_ = std::numeric_limits<double>::infinity();
      break;
    case StatorType::kModal: {
      double compliance = 0;
      for (const auto& m : s.modes) {
        const double w = kTwoPi * m.frequency_hz;
        terms_.push_back({w * w, 2 * m.damping_ratio * w, 1 / m.modal_mass});
        resonances_.push_back({w, m.damping_ratio});
        compliance += 1 / (m.modal_mass * w * w);
        damped_ = damped_ || m.damping_ratio > 0;
      }
      static_stiffness_ = 1 / compliance;
      break;
    }
    case StatorType::kNested: {
      double compliance = 0;
      for (const auto& l : s.layers) {
        compliance += 1 / l.stiffness;  // springs in series
        damped_ = damped_ || l.damping > 0;
      }
      static_stiffness_ = 1 / compliance;
      const model::ChainModes modes = model::NestedChainModes(s.layers);
      const Eigen::MatrixXd& c = modes.damping;
      recursion_ = damped_;
      for (Eigen::Index j = 0; j < modes.w2.size(); ++j) {
        const double w = std::sqrt(modes.w2(j));
        const Eigen::VectorXd phi = modes.shapes.col(j);
        resonances_.push_back({w, phi.dot(c * phi) / (2 * w)});
        if (!recursion_) terms_.push_back({modes.w2(j), 0.0, phi(0) * phi(0)});
      }
      break;
    }
  }
}

StatorReceptance::Complex StatorReceptance::Rest(double w) const {
  if (stator_.type == StatorType::kPointMass && stator_.mass == 0) return 1.0 / Complex(stator_.stiffness, stator_.damping * w);
  if (!recursion_) return 0;
  // D_N = -m_N w^2 + s_N, then inward D_i = -m_i w^2 + s_i D_{i+1} / (s_i + D_{i+1}).
  const auto& layers = stator_.layers;
  Complex d = -layers.back().mass * w * w + Complex(layers.back().stiffness, w * layers.back().damping);
  for (size_t i = layers.size() - 1; i-- > 0;) {
    const Complex s(layers[i].stiffness, w * layers[i].damping);
    d = -layers[i].mass * w * w + s * d / (s + d);
  }
  return 1.0 / d;
}

StatorReceptance::Complex StatorReceptance::At(double w) const {
  Complex sum = Rest(w);
  for (const auto& t : terms_) sum += t.residue / Complex(t.w2 - w * w, t.two_zeta_w * w);
  return sum;
}

}  // namespace studyrun::analytic
