#pragma once
// The two-plane model of a finite-element rotor (issue 21): four degrees of
// freedom per node, the displacement and slope in the x-z plane and in the
// y-z plane, with real matrices
//   M q'' + (C + Omega G) q' + K q = F,
// M, K the shaft's Nelson elements (shaft_element.h) and the rigid disks in
// both planes, G = [0 G1; -G1 0] from the one-plane gyroscopic matrix G1
// (the real and imaginary parts of the one-plane M Z'' + (C - j Omega G1) Z'
// + K Z = F, Z = x + j y), and every bearing's and seal's eight coefficients
// (bearing_coefficients.h) coupling the two planes. The one-plane complex
// model cannot hold kxx != kyy or cross terms; this one holds any linear
// support. For an isotropic rotor both give the same modes (the real system's
// eigenvalues are the one-plane's and their conjugates).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/model/bearing_coefficients.h"
#include "engine/model/fe_rotor.h"
#include "engine/model/model.h"

namespace studyrun::model {

/// Degree of freedom of node i: 4i + 0 x, 4i + 1 x' (slope in x-z), 4i + 2 y,
/// 4i + 3 y' (slope in y-z).
inline int TwoPlaneDof(int node, int which) { return 4 * node + which; }

/// The physical matrices, dense (the independent reference; the modal solve
/// below works in the modal coordinates of the one-plane basis). `damping`
/// holds the bearings' and seals' dampers only (no modal damping ratio);
/// tabulated supports at `speed_rpm` (unset: their first row).
struct TwoPlaneMatrices {
  FeMesh mesh;
  Eigen::MatrixXd mass, damping, stiffness, gyroscopic;
};
TwoPlaneMatrices AssembleTwoPlane(const FiniteElementRotor& rotor, std::optional<double> speed_rpm = std::nullopt);

enum class Whirl { kForward, kBackward, kMixed };

struct TwoPlaneMode {
  double frequency_hz = 0;   ///< Im s / 2 pi of the eigenvalue s (Im s > 0)
  double damping_ratio = 0;  ///< -Re s / |s|
  double log_decrement = 0;  ///< -2 pi Re s / Im s
  Whirl whirl = Whirl::kForward;
  /// With vectors asked for: every node's displacement phasors against
  /// e^{j Im(s) t}, x(t) = Re(X e^{j w t}), y(t) = Re(Y e^{j w t}) (unscaled).
  Eigen::VectorXcd x, y;
};

/// The rotor in the modal coordinates of its one-plane undamped modes (every
/// mode of the mesh, fe_rotor.h SolveModalBasis: a complete basis, so the
/// model is the physical one), each plane on the same basis. The modal
/// damping ratio zeta_i acts on mode i in each plane, as in the one-plane
/// model; the supports enter through their nodes' rows of the basis.
class TwoPlaneRotor {
 public:
  explicit TwoPlaneRotor(const FiniteElementRotor& rotor);
  /// The whirl modes at spin `spin_rad_s` (a tabulated support at that
  /// speed: bearing_coefficients.h CoefficientsAt, which throws outside its
  /// table unless it holds): the `count` lowest of each
  /// direction (forward, backward, mixed: the orbits of the nodes turn both
  /// ways; a mode of line orbits alone counts as forward), in that order, each ascending in frequency; overdamped
  /// (real) eigenvalues are left out.
  std::vector<TwoPlaneMode> WhirlModes(double spin_rad_s, int count, bool vectors = false) const;
  int modes() const { return static_cast<int>(omega_.size()); }
  /// Degrees of freedom: 2 modes() modal coordinates (x plane, then y), then
  /// x and y of each pedestal (Bearing::pedestal_mass), in bearing order.
  int dofs() const { return static_cast<int>(mass_.size()); }

  /// The steady response q to a force F e^{j w t} at w = spin (synchronous:
  /// the unbalance), F given in the modal coordinates of each plane
  /// (2 modes(); the pedestals carry none): solves
  ///   (K(w) - w^2 M + j w (C(w) + w G)) q = F;
  /// returns the full q (dofs()). Throws std::runtime_error where that is
  /// singular (an undamped resonance), with the speed.
  Eigen::VectorXcd SynchronousResponse(double spin_rad_s, const Eigen::VectorXcd& modal_force) const;
  /// The x and y displacement phasors at node `node` of a response q.
  std::pair<std::complex<double>, std::complex<double>> NodeOf(const Eigen::VectorXcd& q, int node) const;
  /// The force a bearing passes to ground, or to its pedestal, at spin w of a
  /// response q: (K + j w C)(u_shaft - u_pedestal) (x, y phasors).
  std::pair<std::complex<double>, std::complex<double>> BearingLoad(const Eigen::VectorXcd& q, size_t bearing,
                                                                    double spin_rad_s) const;

 private:
  struct Support {
    Bearing record;
    Eigen::VectorXd shape;   // the basis at the support's node's displacement
    double basis_stiffness;  // the mean direct stiffness the basis holds
    int pedestal = -1;       // index of its pedestal's x dof in the state (its y: + 1), or -1
  };
  /// Adds a support's coefficients c (its pedestal's coupling included) to
  /// the stiffness and damping matrices (dofs() square).
  void Add(const Support& s, const SupportCoefficients& c, Eigen::MatrixXd& stiffness, Eigen::MatrixXd& damping) const;
  /// The stiffness and damping at spin w: the constant part and each table's share.
  void AtSpeed(double spin_rad_s, Eigen::MatrixXd& stiffness, Eigen::MatrixXd& damping) const;

  std::vector<Support> bearings_;   // every bearing in order (BearingLoad)
  std::vector<Support> tabulated_;  // supports tabulated against speed
  Eigen::VectorXd omega_;      // natural frequencies of the basis [rad/s]
  Eigen::VectorXd own_damping_; // 2 zeta_i omega_i
  Eigen::MatrixXd gyroscopic_;  // Phi^T G1 Phi (zero when rotor.gyroscopic is false)
  Eigen::MatrixXd displacement_;  // the basis at every node's displacement: nodes x modes
  Eigen::MatrixXd stiffness_, damping_;  // dofs() square: the constant supports less the basis's mean direct stiffness, and dampers
  Eigen::VectorXd mass_;       // the diagonal mass: 1 for a modal coordinate, m_p for a pedestal's
  Eigen::VectorXd base_;       // the diagonal stiffness the basis holds: omega_i^2 (modal), 0 (pedestal)
};

}  // namespace studyrun::model
