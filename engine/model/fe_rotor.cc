#include "engine/model/fe_rotor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/model/bearing_coefficients.h"
#include "engine/model/fe_eigen.h"
#include "engine/model/fe_soft_support.h"
#include "engine/model/shaft_element.h"

namespace studyrun::model {

double FiniteElementRotor::Length() const {
  double z = 0;
  for (const auto& s : sections) z += s.length;
  return z;
}

int FeMesh::NodeAt(double z) const {
  const auto it = std::lower_bound(nodes.begin(), nodes.end(), z);
  if (it == nodes.end()) return static_cast<int>(nodes.size()) - 1;
  if (it != nodes.begin() && std::abs(*(it - 1) - z) < std::abs(*it - z)) return static_cast<int>(it - nodes.begin()) - 1;
  return static_cast<int>(it - nodes.begin());
}

FeMesh BuildMesh(const FiniteElementRotor& rotor) {
  FeMesh mesh;
  mesh.nodes.push_back(0);
  std::vector<double> section_end;
  double z = 0;
  for (const auto& s : rotor.sections) {
    for (int e = 1; e < s.elements; ++e) mesh.nodes.push_back(z + s.length * e / s.elements);
    z += s.length;
    mesh.nodes.push_back(z);
    section_end.push_back(z);
  }
  mesh.length = z;
  const double tolerance = 1e-9 * mesh.length;
  std::vector<double> extra = {rotor.contact_location, rotor.imbalance_location};
  extra.insert(extra.end(), rotor.more_contact_locations.begin(), rotor.more_contact_locations.end());
  for (const auto& d : rotor.disks) extra.push_back(d.location);
  for (const auto& b : rotor.bearings) extra.push_back(b.location);
  for (const auto& b : rotor.seals) extra.push_back(b.location);
  for (double x : extra) {
    const auto it = std::lower_bound(mesh.nodes.begin(), mesh.nodes.end(), x);
    const bool near_next = it != mesh.nodes.end() && std::abs(*it - x) <= tolerance;
    const bool near_previous = it != mesh.nodes.begin() && std::abs(*(it - 1) - x) <= tolerance;
    if (!near_next && !near_previous && x > 0 && x < mesh.length) mesh.nodes.insert(it, x);
  }
  for (size_t e = 0; e + 1 < mesh.nodes.size(); ++e) {
    const double middle = 0.5 * (mesh.nodes[e] + mesh.nodes[e + 1]);
    const auto s = std::lower_bound(section_end.begin(), section_end.end(), middle) - section_end.begin();
    mesh.section_of.push_back(static_cast<int>(std::min<ptrdiff_t>(s, static_cast<ptrdiff_t>(section_end.size()) - 1)));
  }
  return mesh;
}

FeMatrices Assemble(const FiniteElementRotor& rotor) {
  FeMatrices out;
  out.mesh = BuildMesh(rotor);
  const int n = 2 * static_cast<int>(out.mesh.nodes.size());
  out.mass = out.stiffness = out.damping = out.gyroscopic = BandMatrix(n);
  for (size_t e = 0; e + 1 < out.mesh.nodes.size(); ++e) {
    const ShaftSection& s = rotor.sections[static_cast<size_t>(out.mesh.section_of[e])];
    const ShaftElementMatrices m =
        ShaftElement({out.mesh.nodes[e + 1] - out.mesh.nodes[e], s.diameter, s.inner_diameter, rotor.density,
                      rotor.youngs_modulus, rotor.shear_modulus, rotor.beam == BeamTheory::kTimoshenko});
    const int first = 2 * static_cast<int>(e);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j <= i; ++j) {
        out.mass.At(first + i, first + j) += m.mass(i, j);
        out.stiffness.At(first + i, first + j) += m.stiffness(i, j);
        out.gyroscopic.At(first + i, first + j) += m.gyroscopic(i, j);
      }
  }
  for (const auto& d : rotor.disks) {  // rigid disk lumped at its node
    const int u = 2 * out.mesh.NodeAt(d.location);
    out.mass.At(u, u) += d.mass;
    out.mass.At(u + 1, u + 1) += d.diametral_inertia;
    out.gyroscopic.At(u + 1, u + 1) += d.polar_inertia;
  }
  // Springs and dampers to ground: the one plane carries each record's mean
  // direct terms, exact for an isotropic one (an anisotropic or cross-coupled
  // record needs the two-plane model, two_plane.h).
  for (const auto* list : {&rotor.bearings, &rotor.seals})
    for (const auto& b : *list) {
      const SupportCoefficients s = Coefficients(b);
      const int u = 2 * out.mesh.NodeAt(b.location);
      out.stiffness.At(u, u) += s.MeanStiffness();
      out.damping.At(u, u) += s.MeanDamping();
    }
  return out;
}

namespace {

// Phi^T A Phi, row-major, or empty when A is zero.
std::vector<double> Project(const BandMatrix& a, const Eigen::MatrixXd& phi) {
  if (a.IsZero()) return {};
  const Eigen::MatrixXd p = phi.transpose() * a.TimesColumns(phi);
  std::vector<double> out(static_cast<size_t>(p.size()));
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    for (Eigen::Index j = 0; j < p.cols(); ++j) out[static_cast<size_t>(i * p.cols() + j)] = 0.5 * (p(i, j) + p(j, i));
  return out;
}

// The supports' anisotropic and cross-coupled part on the basis phi (kept
// modes), modal_rotor.h: each record's k_f beyond its mean direct term and its
// k_b, as Phi_u Phi_u^T at its node u. A table's first row (the rub analyses
// refuse tables, preflight_supports.cc).
void ProjectAnisotropy(const FiniteElementRotor& rotor, const FeMesh& mesh, const Eigen::MatrixXd& phi, ModalRotor& out) {
  if (HasIsotropicCoefficients(rotor)) return;
  const auto n = static_cast<size_t>(phi.cols());
  for (auto* m : {&out.forward_stiffness, &out.forward_damping, &out.backward_stiffness, &out.backward_damping})
    m->assign(n * n, 0.0);
  const std::complex<double> j(0, 1);
  for (const auto* list : {&rotor.bearings, &rotor.seals})
    for (const auto& b : *list) {
      const SupportCoefficients s = Coefficients(b);
      const auto forward = [&](const Eigen::Matrix2d& k) { return j * 0.5 * (k(1, 0) - k(0, 1)); };
      const auto backward = [&](const Eigen::Matrix2d& k) {
        return 0.5 * (k(0, 0) - k(1, 1)) + j * 0.5 * (k(1, 0) + k(0, 1));
      };
      const std::complex<double> fk = forward(s.k), fc = forward(s.c), bk = backward(s.k), bc = backward(s.c);
      const Eigen::VectorXd u = phi.row(2 * mesh.NodeAt(b.location)).transpose();
      for (size_t r = 0; r < n; ++r)
        for (size_t c = 0; c < n; ++c) {
          const double p = u(static_cast<Eigen::Index>(r)) * u(static_cast<Eigen::Index>(c));
          out.forward_stiffness[r * n + c] += fk * p;
          out.forward_damping[r * n + c] += fc * p;
          out.backward_stiffness[r * n + c] += bk * p;
          out.backward_damping[r * n + c] += bc * p;
        }
    }
}

}  // namespace

std::string CheckFinite(const FiniteElementRotor& rotor, const FeMatrices& fe) {
  // A value far beyond any material (E = 1e300 Pa) overflows an element's
  // entries (12 E I / l^3, or Timoshenko's phi = 12 E I / (kappa G A l^2) in
  // the mass as well): name the value, not the solve that would fail on it.
  for (size_t e = 0; e + 1 < fe.mesh.nodes.size(); ++e) {
    const ShaftSection& s = rotor.sections[static_cast<size_t>(fe.mesh.section_of[e])];
    const ShaftElementMatrices m =
        ShaftElement({fe.mesh.nodes[e + 1] - fe.mesh.nodes[e], s.diameter, s.inner_diameter, rotor.density,
                      rotor.youngs_modulus, rotor.shear_modulus, rotor.beam == BeamTheory::kTimoshenko});
    const bool stiffness = m.stiffness.allFinite(), mass = m.mass.allFinite() && m.gyroscopic.allFinite();
    if (!stiffness || (!mass && !std::isfinite(m.phi * m.phi)))
      return fmt::format(
          "model.rotor.material.youngs_modulus: E = {:g} Pa overflows the shaft's finite-element matrices (12 E I / l^3{} "
          "beyond 1.8e308 for its {:g} m elements): steel is 2.1e11 Pa and no material exceeds ~1.2e12; check the value "
          "and its unit (Pa)",
          rotor.youngs_modulus, rotor.beam == BeamTheory::kTimoshenko ? " or the shear parameter 12 E I / (kappa G A l^2)" : "",
          fe.mesh.nodes[e + 1] - fe.mesh.nodes[e]);
    if (!mass)
      return fmt::format("model.rotor.material.density: {:g} kg/m^3 overflows the shaft's mass matrix: check the value and "
                         "its unit (kg/m^3)",
                         rotor.density);
  }
  for (int i = 0; i < fe.dofs(); ++i)
    if (!std::isfinite(fe.stiffness(i, i)) || !std::isfinite(fe.mass(i, i)))
      return "model.rotor: a disk's or bearing's value overflows the assembled matrices (beyond 1.8e308)";
  return {};
}

std::string CheckSupports(const FiniteElementRotor& rotor, const FeMesh& mesh) {
  // The free beam's stiffness vanishes on its two rigid motions (translation
  // and tilt); point springs at two different nodes remove both, one cannot.
  std::vector<int> nodes;
  // A bearing holds its node when it is stiff in both planes (x and y).
  for (const auto& b : rotor.bearings)
    if (const SupportCoefficients s = Coefficients(b); s.k(0, 0) > 0 && s.k(1, 1) > 0) nodes.push_back(mesh.NodeAt(b.location));
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  if (nodes.size() >= 2) return {};
  return fmt::format("the rotor is free to move as a rigid body ({}): support it on bearings of stiffness > 0 at two "
                     "or more locations",
                     nodes.empty() ? "no bearing holds it" : "one bearing location lets it tilt");
}

ModalBasis SolveModalBasis(const FiniteElementRotor& rotor, bool all_modes) {
  ModalBasis out{Assemble(rotor), {}, {}};
  const FeMatrices& fe = out.fe;
  const int dofs = fe.dofs();
  const int kept = all_modes ? dofs : rotor.modes;
  if (auto rule = CheckModeCount(rotor, fe.mesh); !all_modes && !rule.empty())
    throw std::invalid_argument("model.rotor.modes: " + rule);
  if (auto rule = CheckSupports(rotor, fe.mesh); !rule.empty()) throw std::invalid_argument("model.rotor.bearings: " + rule);
  if (auto reason = CheckFinite(rotor, fe); !reason.empty()) throw std::invalid_argument(reason);
  // Bearings far softer than the shaft (a rotor nearly free) defeat the direct
  // solve: split off the rigid-body motions (fe_soft_support.h).
  BandMatrix bearings(dofs);
  for (const auto* list : {&rotor.bearings, &rotor.seals})
    for (const auto& bearing : *list) {
      const int u = 2 * fe.mesh.NodeAt(bearing.location);
      bearings.At(u, u) += Coefficients(bearing).MeanStiffness();
    }
  const Eigen::MatrixXd rigid = RigidBodyMotions(fe.mesh.nodes);
  const LowestModes solved = SolveSupportedRotorModes(fe.stiffness, fe.mass, bearings, rigid, kept);
  out.lambda = solved.lambda;
  out.shapes = solved.shapes;
  Eigen::MatrixXd& phi = out.shapes;
  const int b = 2 * fe.mesh.NodeAt(rotor.contact_location);
  for (int i = 0; i < kept; ++i) {
    // A deterministic sign: Phi_i(b) >= 0, or (a node of mode i at b) the
    // largest displacement positive.
    double reference = phi(b, i);
    if (std::abs(reference) <= 1e-12 * phi.col(i).cwiseAbs().maxCoeff()) {
      Eigen::Index largest = 0;
      for (Eigen::Index r = 0; r < dofs; r += 2)
        if (std::abs(phi(r, i)) > std::abs(phi(largest, i))) largest = r;
      reference = phi(largest, i);
    }
    if (reference < 0) phi.col(i) = -phi.col(i);
  }
  return out;
}

ModalRotor ReduceFiniteElementRotor(const FiniteElementRotor& rotor, bool all_modes, FeModeShapes* shapes) {
  const ModalBasis basis = SolveModalBasis(rotor, all_modes);
  const FeMatrices& fe = basis.fe;
  const Eigen::MatrixXd& phi = basis.shapes;
  const int b = 2 * fe.mesh.NodeAt(rotor.contact_location);
  const int u = 2 * fe.mesh.NodeAt(rotor.imbalance_location);
  ModalRotor out;
  for (int i = 0; i < static_cast<int>(basis.lambda.size()); ++i) {
    const size_t zeta_index = std::min(static_cast<size_t>(i), rotor.damping_ratio.size() - 1);
    out.modes.push_back({std::sqrt(basis.lambda(i)), phi(b, i), phi(u, i), rotor.damping_ratio[zeta_index]});
  }
  for (double z : rotor.more_contact_locations) {
    const int c = 2 * fe.mesh.NodeAt(z);
    auto& shapes = out.more_contact_shapes.emplace_back();
    for (int i = 0; i < static_cast<int>(basis.lambda.size()); ++i) shapes.push_back(phi(c, i));
  }
  out.damping_coupling = Project(fe.damping, phi);
  if (rotor.gyroscopic) out.gyroscopic = Project(fe.gyroscopic, phi);
  ProjectAnisotropy(rotor, fe.mesh, phi, out);
  if (shapes) *shapes = {fe, phi};
  return out;
}

std::string CheckModeCount(const FiniteElementRotor& rotor, const FeMesh& mesh) {
  const int dofs = 2 * static_cast<int>(mesh.nodes.size());
  if (rotor.modes > dofs)
    return fmt::format("must be <= the mesh's {} degrees of freedom ({} nodes x 2), got {}: add elements or keep fewer modes",
                       dofs, mesh.nodes.size(), rotor.modes);
  return {};
}

}  // namespace studyrun::model
