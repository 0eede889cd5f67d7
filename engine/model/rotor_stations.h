#pragma once
// The full modal model of a rotor together with the way back to physical
// displacements: what the modal analysis (mode shapes, whirl direction from
// each mode's orbit) and the unbalance response read. One plane (the rotor is
// axisymmetric and its supports isotropic, so Z = x + j y carries both);
// the two-plane model reuses the same stations with separate x and y rows.
//   Z(z, t) = S(z) eta(t),  eta'' + (D - j Omega G) eta' + Lambda eta = S(z_F)^T F
// with eta the modal coordinates of modal_rotor.h.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/model/modal_rotor.h"
#include "engine/model/model.h"

namespace studyrun::model {

/// A support of the rotor to ground: where it is, its isotropic spring and
/// damper, and the displacement there per unit modal coordinate.
struct Support {
  double z = 0;
  double stiffness = 0;  ///< [N/m]
  double damping = 0;    ///< [N s/m]
  Eigen::RowVectorXd shape;
};

struct FullModalModel {
  ModalRotor modal;                 ///< every mode of a mesh; a beam's asked-for modes; a Jeffcott's one
  std::vector<double> station_z;    ///< output stations [m]: the mesh's nodes, 21 points of a beam, z = 0 for a Jeffcott
  Eigen::MatrixXd station_shapes;   ///< stations x modes: displacement per unit eta [1/sqrt(kg)]
  std::vector<Support> supports;    ///< bearings of a finite-element rotor, the spring of a Jeffcott rotor
  bool located = true;              ///< false for a Jeffcott rotor: forces and probes take no location
  double length = 0;                ///< [m], 0 for a Jeffcott rotor

  /// The displacement at z per unit eta: the finite element's own cubic
  /// (Hermite) interpolation of its nodes' displacements and slopes, exact at
  /// a node; the closed-form shapes of a beam. The same row gives the
  /// work-equivalent modal force of a point force at z. A Jeffcott rotor
  /// ignores z. Throws std::invalid_argument for z outside [0, length].
  Eigen::RowVectorXd ShapeAt(std::optional<double> z) const;

  // The finite element's nodes and mode shapes (dof 2i: displacement of node i, 2i + 1: slope).
  std::vector<double> nodes;
  Eigen::MatrixXd phi;
  // A uniform beam's modal amplitude and wave numbers (Eq. 20).
  double beam_amplitude = 0;
  std::vector<double> beam_wave_numbers;
};

/// The full modal model (at least `modes` modes of a uniform beam).
FullModalModel MakeFullModalModel(const Rotor& rotor, int modes);

/// Cubic Hermite shape functions of a beam element of length l at xi = (z - z_a) / l:
/// the displacement from (v_a, theta_a, v_b, theta_b), theta = dv/dz.
Eigen::RowVector4d HermiteShape(double xi, double l);

}  // namespace studyrun::model
