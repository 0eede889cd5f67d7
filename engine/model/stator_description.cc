#include "engine/model/stator_description.h"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "engine/common/units.h"

namespace studyrun::model {

StatorModes DynamicModes(const std::vector<double>& masses, const std::vector<StatorSpring>& springs) {
  const auto n = static_cast<Eigen::Index>(masses.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n), m = Eigen::MatrixXd::Zero(n, n), c = Eigen::MatrixXd::Zero(n, n);
  auto add = [](Eigen::MatrixXd& a, const StatorSpring& s, double value) {
    a(s.from, s.from) += value;
    if (s.to != StatorSpring::kGround) {
      a(s.to, s.to) += value;
      a(s.from, s.to) -= value;
      a(s.to, s.from) -= value;
    }
  };
  for (Eigen::Index i = 0; i < n; ++i) m(i, i) = masses[static_cast<size_t>(i)];
  for (const auto& s : springs) {
    add(k, s, s.stiffness);
    add(c, s, s.damping);
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, m);
  return {solver.eigenvalues(), solver.eigenvectors(), c};
}

namespace {

// One mass on one spring and damper to ground (Eq. 7; Eq. 13 with m = 0).
StatorDescription Lumped(double mass, double stiffness, double damping) {
  StatorDescription d;
  d.lumped = true;
  d.mass = mass;
  d.stiffness = stiffness;
  d.damping = damping;
  d.static_stiffness = stiffness;
  d.damped = damping > 0;
  if (mass == 0) {  // Black's massless stator
    d.form = StatorDescription::Form::kMassless;
    return d;
  }
  d.form = StatorDescription::Form::kDynamic;
  d.dof_noun = "masses";
  d.masses = {mass};
  d.springs = {{0, StatorSpring::kGround, stiffness, damping}};
  d.contact = {1};
  d.terms.push_back({stiffness / mass, damping / mass, 1 / mass});
  d.resonances.push_back({std::sqrt(stiffness / mass), damping / (2 * std::sqrt(stiffness * mass))});
  return d;
}

StatorDescription Describe(const RotorOnlyStator& s) {
  StatorDescription d;
  d.form = StatorDescription::Form::kSeriesSpring;
  d.stiffness = s.stiffness;
  d.static_stiffness = std::numeric_limits<double>::infinity();
  return d;
}

StatorDescription Describe(const PointMassStator& s) { return Lumped(s.mass, s.stiffness, s.damping); }

// The seal ring on its mount: one mass (Check refuses a massless ring), its
// mount the spring and damper to the casing.
StatorDescription Describe(const SealStator& s) {
  StatorDescription d = Lumped(s.mass, s.stiffness, s.damping);
  d.dof_noun = "seal rings";
  return d;
}

StatorDescription Describe(const ModalStator& s) {
  // Each mode its own degree of freedom, all driven by the contact force.
  StatorDescription d;
  d.form = StatorDescription::Form::kDynamic;
  d.dof_noun = "modes";
  double compliance = 0;
  for (size_t j = 0; j < s.modes.size(); ++j) {
    const auto& m = s.modes[j];
    const double w = kTwoPi * m.frequency_hz;
    d.masses.push_back(m.modal_mass);
    d.springs.push_back({static_cast<int>(j), StatorSpring::kGround, m.modal_mass * w * w,
                         2 * m.damping_ratio * w * m.modal_mass});
    d.contact.push_back(1);
    d.terms.push_back({w * w, 2 * m.damping_ratio * w, 1 / m.modal_mass});
    d.resonances.push_back({w, m.damping_ratio});
    compliance += 1 / (m.modal_mass * w * w);
    d.damped = d.damped || m.damping_ratio > 0;
  }
  d.static_stiffness = 1 / compliance;
  return d;
}

StatorDescription Describe(const NestedStator& s) {
  // Layer i's spring joins layer i to layer i + 1, the last to ground.
  StatorDescription d;
  d.form = StatorDescription::Form::kDynamic;
  d.dof_noun = "layers";
  d.chain = true;
  double compliance = 0;
  const int n = static_cast<int>(s.layers.size());
  for (int i = 0; i < n; ++i) {
    const auto& l = s.layers[static_cast<size_t>(i)];
    d.masses.push_back(l.mass);
    d.springs.push_back({i, i + 1 < n ? i + 1 : StatorSpring::kGround, l.stiffness, l.damping});
    d.contact.push_back(i == 0 ? 1 : 0);
    compliance += 1 / l.stiffness;  // springs in series
    d.damped = d.damped || l.damping > 0;
  }
  d.static_stiffness = 1 / compliance;
  // The modal form is exact for an undamped chain (a damped one is not
  // proportionally damped: its recursion); each mode's damping share.
  const StatorModes modes = DynamicModes(d.masses, d.springs);
  for (Eigen::Index j = 0; j < modes.w2.size(); ++j) {
    const double w = std::sqrt(modes.w2(j));
    const Eigen::VectorXd phi = modes.shapes.col(j);
    d.resonances.push_back({w, phi.dot(modes.damping * phi) / (2 * w)});
    if (!d.damped) d.terms.push_back({modes.w2(j), 0.0, phi(0) * phi(0)});
  }
  return d;
}

}  // namespace

// One Describe per stator type: a type without one does not compile.
StatorDescription DescribeStator(const Stator& s) {
  return std::visit([](const auto& kind) { return Describe(kind); }, s.kind);
}

std::vector<double> StatorNaturalFrequencies(const Stator& stator) {
  std::vector<double> out;
  for (const auto& r : DescribeStator(stator).resonances) out.push_back(r.frequency);
  return out;
}

}  // namespace studyrun::model
