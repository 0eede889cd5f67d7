#include "engine/analytic/static_deflection.h"

#include <Eigen/Cholesky>

#include "engine/model/fe_rotor.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/model.h"

namespace studyrun::analytic {

namespace {

constexpr int kBeamStations = 21;  // as the mode shapes of a uniform beam

StaticResult FiniteElement(const model::FiniteElementRotor& rotor) {
  const model::FeMatrices fe = model::Assemble(rotor);
  const int n = fe.dofs();
  Eigen::VectorXd translation = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; i += 2) translation(i) = 1;
  const Eigen::VectorXd load = -kStandardGravity * fe.mass.Times(translation);
  const Eigen::VectorXd q = fe.stiffness.Dense().ldlt().solve(load);
  StaticResult out;
  for (size_t i = 0; i < fe.mesh.nodes.size(); ++i)
    out.deflection.push_back({static_cast<int>(i), fe.mesh.nodes[i], q(static_cast<Eigen::Index>(2 * i))});
  for (size_t b = 0; b < rotor.bearings.size(); ++b) {
    const auto& bearing = rotor.bearings[b];
    const double y = q(2 * fe.mesh.NodeAt(bearing.location));
    out.bearing_loads.push_back({static_cast<int>(b + 1), bearing.location, -bearing.stiffness * y});
  }
  return out;
}

StaticResult Beam(const model::UniformBeamRotor& b) {
  const double q = b.density * model::SectionArea(b) * kStandardGravity;
  const double ei = b.youngs_modulus * model::SectionInertia(b), l = b.length;
  StaticResult out;
  for (int s = 0; s < kBeamStations; ++s) {
    const double z = l * s / (kBeamStations - 1);
    out.deflection.push_back({s, z, -q * z * (l * l * l - 2 * l * z * z + z * z * z) / (24 * ei)});
  }
  out.bearing_loads = {{1, 0.0, q * l / 2}, {2, l, q * l / 2}};
  return out;
}

}  // namespace

StaticResult EvaluateStatic(const StaticConfig& config, const model::Model& m) {
  if (!config.gravity) return {};
  if (const auto* fe = m.rotor.As<model::FiniteElementRotor>()) return FiniteElement(*fe);
  if (const auto* beam = m.rotor.As<model::UniformBeamRotor>()) return Beam(*beam);
  const auto& j = *m.rotor.As<model::JeffcottRotor>();
  const double weight = j.mass * kStandardGravity;
  return {{{0, 0.0, -weight / j.stiffness}}, {{1, 0.0, weight}}};
}

}  // namespace studyrun::analytic
