#include "engine/analytic/static_deflection.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "engine/model/bearing_coefficients.h"
#include "engine/model/fe_rotor.h"
#include "engine/model/modal_rotor.h"
#include "engine/model/model.h"
#include "engine/model/two_plane.h"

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
    // kyy: the shorthand's stiffness, or the eight coefficients' (equal direct terms here).
    out.bearing_loads.push_back({static_cast<int>(b + 1), bearing.location, -model::Coefficients(bearing).k(1, 1) * y});
  }
  return out;
}

// Anisotropic or cross-coupled constant bearings, or pedestals: the two-plane
// model's physical matrices, K q = -g M r_y (r_y: 1 on every y displacement,
// the pedestals' included), solved with pivoting (K is not symmetric with
// cross terms). The load on a bearing is the y component of what it passes
// on, K_b (u_shaft - u_pedestal), downward positive.
StaticResult TwoPlane(const model::FiniteElementRotor& rotor) {
  const model::TwoPlaneMatrices t = model::AssembleTwoPlane(rotor);
  const auto n = t.mass.rows();
  const auto nodes = static_cast<Eigen::Index>(t.mesh.nodes.size());
  Eigen::VectorXd up = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < nodes; ++i) up(model::TwoPlaneDof(static_cast<int>(i), 2)) = 1;
  for (Eigen::Index d = 4 * nodes + 1; d < n; d += 2) up(d) = 1;  // each pedestal's y
  const Eigen::VectorXd q = t.stiffness.partialPivLu().solve(-kStandardGravity * (t.mass * up));
  StaticResult out;
  for (Eigen::Index i = 0; i < nodes; ++i)
    out.deflection.push_back({static_cast<int>(i), t.mesh.nodes[static_cast<size_t>(i)], q(model::TwoPlaneDof(static_cast<int>(i), 2))});
  Eigen::Index pedestal = 4 * nodes;
  for (size_t b = 0; b < rotor.bearings.size(); ++b) {
    const auto& bearing = rotor.bearings[b];
    const int node = t.mesh.NodeAt(bearing.location);
    double dx = q(model::TwoPlaneDof(node, 0)), dy = q(model::TwoPlaneDof(node, 2));
    if (bearing.HasPedestal()) {
      dx -= q(pedestal);
      dy -= q(pedestal + 1);
      pedestal += 2;
    }
    const model::SupportCoefficients c = model::Coefficients(bearing);
    out.bearing_loads.push_back({static_cast<int>(b + 1), bearing.location, -(c.k(1, 0) * dx + c.k(1, 1) * dy)});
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
  if (const auto* fe = m.rotor.As<model::FiniteElementRotor>())
    return model::HasIsotropicSupports(*fe) ? FiniteElement(*fe) : TwoPlane(*fe);
  if (const auto* beam = m.rotor.As<model::UniformBeamRotor>()) return Beam(*beam);
  const auto& j = *m.rotor.As<model::JeffcottRotor>();
  const double weight = j.mass * kStandardGravity;
  return {{{0, 0.0, -weight / j.stiffness}}, {{1, 0.0, weight}}};
}

}  // namespace studyrun::analytic
