#include "engine/analytic/stator_receptance.h"

#include <utility>

namespace studyrun::analytic {

using Form = model::StatorDescription::Form;

StatorReceptance::StatorReceptance(const model::Stator& s) : StatorReceptance(model::DescribeStator(s)) {}

StatorReceptance::StatorReceptance(model::StatorDescription d) : description_(std::move(d)) {
  const auto& desc = description_;
  if (desc.form == Form::kSeriesSpring) normal_compliance_ = 1 / desc.stiffness;
  for (const auto& t : desc.terms) terms_.push_back({t.w2, t.two_zeta_w, t.residue});
  for (const auto& r : desc.resonances) resonances_.push_back({r.frequency, r.damping_ratio});
  recursion_ = desc.chain && desc.terms.empty();
}

StatorReceptance::Complex StatorReceptance::Rest(double w) const {
  const auto& d = description_;
  if (d.form == Form::kMassless) return 1.0 / Complex(d.stiffness, d.damping * w);
  if (!recursion_) return 0;
  // D_N = -m_N w^2 + s_N, then inward D_i = -m_i w^2 + s_i D_{i+1} / (s_i + D_{i+1}),
  // s_i = k_i + j w c_i the spring from dof i outward.
  const auto& m = d.masses;
  const auto& k = d.springs;
  Complex dn = -m.back() * w * w + Complex(k.back().stiffness, w * k.back().damping);
  for (size_t i = m.size() - 1; i-- > 0;) {
    const Complex s(k[i].stiffness, w * k[i].damping);
    dn = -m[i] * w * w + s * dn / (s + dn);
  }
  return 1.0 / dn;
}

StatorReceptance::Complex StatorReceptance::At(double w) const {
  Complex sum = Rest(w);
  for (const auto& t : terms_) sum += t.residue / Complex(t.w2 - w * w, t.two_zeta_w * w);
  return sum;
}

}  // namespace studyrun::analytic
