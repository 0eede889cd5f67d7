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

StatorDescription DescribeStator(const Stator& s) {
  StatorDescription d;
  switch (s.type) {
    case StatorType::kRotorOnly:
      d.form = StatorDescription::Form::kSeriesSpring;
      d.stiffness = s.stiffness;
      d.static_stiffness = std::numeric_limits<double>::infinity();
      return d;
    case StatorType::kPointMass:
      d.lumped = true;
      d.mass = s.mass;
      d.stiffness = s.stiffness;
      d.damping = s.damping;
      d.static_stiffness = s.stiffness;
      d.damped = s.damping > 0;
      if (s.mass == 0) {  // Black's massless stator
        d.form = StatorDescription::Form::kMassless;
        return d;
      }
      d.form = StatorDescription::Form::kDynamic;
      d.dof_noun = "masses";
      d.masses = {s.mass};
      d.springs = {{0, StatorSpring::kGround, s.stiffness, s.damping}};
      d.contact = {1};
      d.terms.push_back({s.stiffness / s.mass, s.damping / s.mass, 1 / s.mass});
      d.resonances.push_back({std::sqrt(s.stiffness / s.mass), s.damping / (2 * std::sqrt(s.stiffness * s.mass))});
      return d;
    case StatorType::kModal: {
      // Each mode its own degree of freedom, all driven by the contact force.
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
    case StatorType::kNested: {
      // Layer i's spring joins layer i to layer i + 1, the last to ground.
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
  }
  return d;
}

std::vector<double> StatorNaturalFrequencies(const Stator& stator) {
  std::vector<double> out;
  for (const auto& r : DescribeStator(stator).resonances) out.push_back(r.frequency);
  return out;
}

}  // namespace studyrun::model
