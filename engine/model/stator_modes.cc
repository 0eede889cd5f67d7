#include "engine/model/stator_modes.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "engine/common/units.h"

namespace studyrun::model {

ChainModes NestedChainModes(const std::vector<StatorLayer>& layers) {
  const auto n = static_cast<Eigen::Index>(layers.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n), m = Eigen::MatrixXd::Zero(n, n), c = Eigen::MatrixXd::Zero(n, n);
  auto spring = [&](Eigen::MatrixXd& a, Eigen::Index i, double value) {
    a(i, i) += value;
    if (i + 1 < n) {  // joins layer i to layer i + 1; the last one to ground
      a(i + 1, i + 1) += value;
      a(i, i + 1) -= value;
      a(i + 1, i) -= value;
    }
  };
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& l = layers[static_cast<size_t>(i)];
    m(i, i) = l.mass;
    spring(k, i, l.stiffness);
    spring(c, i, l.damping);
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, m);
  return {solver.eigenvalues(), solver.eigenvectors(), c};
}

std::vector<double> StatorNaturalFrequencies(const Stator& s) {
  std::vector<double> out;
  switch (s.type) {
    case StatorType::kPointMass:
      if (s.mass > 0) out.push_back(std::sqrt(s.stiffness / s.mass));
      break;
    case StatorType::kModal:
      for (const auto& m : s.modes) out.push_back(kTwoPi * m.frequency_hz);
      break;
    case StatorType::kNested: {
      const ChainModes modes = NestedChainModes(s.layers);
      for (Eigen::Index j = 0; j < modes.w2.size(); ++j) out.push_back(std::sqrt(modes.w2(j)));
      break;
    }
    case StatorType::kRotorOnly: break;
  }
  return out;
}

}  // namespace studyrun::model
