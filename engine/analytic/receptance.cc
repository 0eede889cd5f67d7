#include "engine/analytic/receptance.h"

#include <cmath>

namespace studyrun::analytic {

Receptance::Receptance(const model::ModalRotor& rotor, const model::Stator& stator) : stator_(stator) {
  terms_.reserve(rotor.modes.size());
  for (const auto& m : rotor.modes) {
    const double w = m.natural_frequency;
    terms_.push_back({w * w, 2.0 * m.damping_ratio * w, m.shape_at_contact * m.shape_at_contact,
                      m.shape_at_contact * m.shape_at_imbalance, w, m.damping_ratio});
  }
  for (const auto& t : terms_)
    if (t.two_zeta_w == 0 && t.residue > 0) poles_.push_back(t.w2);
  stator_pole_ = stator_.damping == 0 && stator_.mass > 0;
  if (stator_pole_) poles_.push_back(stator_.stiffness / stator_.mass);
}

// Modes outer, samples inner: each sample's sums are built in mode order,
// exactly as Rotor() and Stator() do one sample at a time.
__attribute__((target_clones("avx2", "default"))) void Receptance::BackwardPoleFree(const double* omega, size_t n,
                                                                                   double* re, double* im) const {
  if (!poles_.empty()) {
    for (size_t i = 0; i < n; ++i) {
      const Complex v = BackwardPoleFreeWithPoles(omega[i]);
      re[i] = v.real();
      im[i] = v.imag();
    }
    return;
  }
  for (size_t i = 0; i < n; ++i) re[i] = im[i] = 0;
  for (const auto& t : terms_) {
    for (size_t i = 0; i < n; ++i) {
      const double w = -omega[i];
      const double a = t.w2 - w * w;
      const double c = t.two_zeta_w * w;
      const double scale = t.residue / (a * a + c * c);
      re[i] += a * scale;
      im[i] -= c * scale;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const double w = -omega[i];
    const double a = stator_.stiffness - stator_.mass * w * w;
    const double c = stator_.damping * w;
    const double d = a * a + c * c;
    re[i] += a / d;
    im[i] += -c / d;
  }
}

Complex Receptance::BackwardPoleFreeWithPoles(double omega) const {
  const double o2 = omega * omega;
  thread_local std::vector<double> d;
  d.resize(poles_.size());
  double weight = 1;
  for (size_t p = 0; p < poles_.size(); ++p) {
    d[p] = (poles_[p] - o2) / (poles_[p] + o2);
    weight *= d[p] * d[p];
  }
  // prod_{q != p} d_q^2, without dividing by a d_p that may be 0.
  auto weight_without = [&](size_t p) {
    double w = 1;
    for (size_t q = 0; q < d.size(); ++q)
      if (q != p) w *= d[q] * d[q];
    return w;
  };
  Complex sum = 0;
  size_t pole = 0;
  for (const auto& t : terms_) {
    if (t.residue == 0) continue;
    if (t.two_zeta_w == 0) {  // residue / (omega_p^2 - Omega^2) times d_p^2
      sum += t.residue * d[pole] / (t.w2 + o2) * weight_without(pole);
      ++pole;
    } else {
      sum += weight * (t.residue / Complex(t.w2 - o2, -t.two_zeta_w * omega));
    }
  }
  if (stator_pole_)  // 1 / (m_s (omega_s^2 - Omega^2)) times d_s^2
    sum += d.back() / (stator_.mass * (poles_.back() + o2)) * weight_without(poles_.size() - 1);
  else
    sum += weight * Stator(-omega);
  return sum;
}

Complex Receptance::RotorCross(double w) const {
  Complex sum = 0;
  for (const auto& t : terms_) sum += t.cross / Complex(t.w2 - w * w, t.two_zeta_w * w);
  return sum;
}

std::vector<Receptance::Resonance> Receptance::Resonances() const {
  std::vector<Resonance> out;
  for (const auto& t : terms_)
    if (t.residue > 0) out.push_back({t.w, t.zeta});
  if (stator_.mass > 0) {
    const double ws = std::sqrt(stator_.stiffness / stator_.mass);
    out.push_back({ws, stator_.damping / (2.0 * std::sqrt(stator_.stiffness * stator_.mass))});
  }
  return out;
}

bool Receptance::IsDamped() const {
  if (stator_.damping > 0) return true;
  for (const auto& t : terms_)
    if (t.zeta > 0 && t.residue > 0) return true;
  return false;
}

}  // namespace studyrun::analytic
