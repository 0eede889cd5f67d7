#pragma once
// The nonlinear rub model of the contract's "Transient model" section, reduced
// to modes (the paper's numerical model):
//   rotor:  eta_i'' + 2 zeta_i w_i eta_i' + w_i^2 eta_i = Phi_i(b) F_r + Phi_i(z_u) F_u,
//           plus, for a coupled rotor (modal_rotor.h), (C_m - j omega G_m) eta' on the left,
//           plus, on anisotropic or cross-coupled supports (ModalRotor::Anisotropic),
//           F_k eta + F_c eta' + B_k conj(eta) + B_c conj(eta') on the left (elliptical orbits),
//           Z_r(b) = sum_i Phi_i(b) eta_i
//   stator: its type's equations (stator_dynamics.h), e.g. m_s Z_s'' + c_s Z_s' + k_s Z_s = -F_r
//   contact: e = Z_r - Z_s = |e| e^{j gamma}, delta = |e| - C_r,
//            delta' = Re(e' e^{-j gamma}), V_t = omega r + Im(e' e^{-j gamma}),
//            N = k_L delta + c_L delta'  or  k_NL delta^m + c_NL delta^m delta'  (>= 0),
//            f = mu N sgn(V_t)  (slip; sgn regularised as tanh(V_t / v_s))  or  mu N (fixed),
//            F_r = -(N + j f) e^{j gamma}
//   imbalance: F_u = m a (omega^2 - j omega') e^{j phi}, phi' = omega
//   spin: omega imposed (constant or a linear ramp), or free with polar
//         inertia I_p: I_p omega' = T_drive - r f.
// A rotor-only stator (Yu et al., Eq. 17) stays at the origin and its spring
// k_s acts in series with the contact spring, so the normal force follows
// from the force balance at each instant (no stator ODE).
//
// State layout (no heap: a fixed-capacity Eigen vector): eta (re, im per mode),
// eta', the stator's slots (StatorDynamics), phi, omega.
#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "engine/model/directional_system.h"
#include "engine/model/modal_rotor.h"
#include "engine/transient/config.h"
#include "engine/transient/contact_law.h"
#include "engine/transient/stator_dynamics.h"

namespace studyrun::transient {

using Complex = std::complex<double>;

inline constexpr int kMaxTransientModes = 32;
inline constexpr int kMaxStateSize = 4 * kMaxTransientModes + 4 * kMaxStatorDofs + 2;
using State = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStateSize, 1>;

/// How the running speed evolves.
struct SpeedSchedule {
  double start_rad_s = 0;  ///< omega at t = 0 [rad/s]
  double ramp_rad_s2 = 0;  ///< d omega / dt for an imposed ramp [rad/s^2] (0 = constant)
  bool free_spin = false;  ///< omega is a state driven by drive torque and friction torque
};

/// What drives the spin and loads the rotor besides the contact.
struct Drive {
  double radius = 0;         ///< r [m] at the rub
  double imbalance = 0;      ///< m a [kg m]
  double polar_inertia = 0;  ///< I_p [kg m^2], 0 = imposed speed
  double drive_torque = 0;   ///< T_drive [N m]
};
Drive DriveOf(const model::Rotor& rotor);

/// Everything the transient needs of a case: the rotor reduced to its modes
/// (once per case, shared with the analytic model), the stator, the contact
/// and the drive.
struct RubModel {
  model::ModalRotor rotor;
  model::Stator stator;
  model::Contact contact;
  Drive drive;
};
RubModel MakeRubModel(const model::Model& model, model::ModalRotor rotor);

/// Contact kinematics and forces at one state.
struct ContactState {
  Complex rotor, stator;       ///< Z_r(b), Z_s [m]
  Complex stator_velocity;     ///< Z_s' [m/s]
  double massless_rate = 0;    ///< y' of Black's massless stator (its one state) [m/s]
  Complex relative;            ///< e [m]
  double distance = 0;         ///< |e| [m]
  double penetration = 0;      ///< delta [m] (negative: clearance left)
  double penetration_rate = 0; ///< delta' [m/s]
  double slip_velocity = 0;    ///< V_t [m/s]
  double normal_force = 0;     ///< N [N], >= 0
  double friction_force = 0;   ///< f [N]
  Complex force_on_rotor;      ///< F_r [N]
  double speed = 0;            ///< omega [rad/s]
};

class RubSystem {
 public:
  /// Throws std::invalid_argument for a model the transient cannot run.
  RubSystem(const RubModel& model, const SpeedSchedule& speed);

  int size() const { return 4 * modes_ + stator_.slots() + 2; }

  /// Initial state: the first mode that moves the contact displaced to
  /// |Z_r(b)| = eccentricity * C_r along x, precessing at precession_hz.
  State InitialState(double eccentricity, double precession_hz, double radial_velocity = 0) const;
  /// The steady state of the linear system under a contact force F0 e^{j w t}
  /// (w = 2 pi precession_hz, signed): each mode at its receptance,
  /// eta_i = Phi_i(b) F0 / (omega_i^2 - w^2 + 2 j zeta_i omega_i w), the stator
  /// at its steady response to -F0 (StatorDynamics::Orbit), velocities j w times; the orbit the
  /// analytic model predicts when F0 is its contact force.
  State OrbitState(const OrbitStart& orbit) const;

  /// dy/dt. Never throws, never allocates.
  void Derivative(double t, const State& y, State& dy) const;

  ContactState Contact(const State& y) const;
  /// delta > 0 (positions only: the integrator asks it several times a step).
  bool InContact(const State& y) const;

  double clearance() const { return contact_.clearance; }
  double radius() const { return radius_; }
  /// Per-component absolute error scale: metres of contact displacement.
  State ErrorScale(double absolute_tolerance) const;

 private:
  /// Black's massless stator and the contact forces it moves under, solved
  /// together from the rotor's contact point and the stator's tangential
  /// deflection y (the state): see rub_system.cc.
  void SolveMasslessStator(ContactState& s, Complex rotor_velocity, double tangential) const;
  /// The same without stator damping, for Black's fixed-direction friction:
  /// the stator's position is then an algebraic function of the rotor's.
  void SolveAlgebraicStator(ContactState& s, Complex rotor_velocity) const;
  /// sum_i Phi_i(b) (y[offset + 2i] + j y[offset + 2i + 1]): the contact point's
  /// position (offset 0) or velocity (offset 2n) from the modal coordinates.
  Complex AtContact(const State& y, int offset) const;
  /// The anisotropic supports' share of eta'' (issue 22): -(F_k eta + F_c eta'
  /// + B_k conj(eta) + B_c conj(eta')) added to dy's accelerations.
  void AddSupportAnisotropy(const State& y, State& dy) const;

  struct ModeTerms {
    double w2, two_zeta_w, phi_b, phi_u;
  };
  int modes_ = 0;
  ModeTerms terms_[kMaxTransientModes];
  // Velocity coupling of a coupled rotor, row-major n x n (empty otherwise):
  // the bearings' damping C_m and the gyroscopic matrix G_m.
  std::vector<double> damping_coupling_, gyroscopic_;
  // Anisotropic or cross-coupled supports, row-major n x n (all empty for
  // isotropic ones), and their 2n x 2n steady-state system for OrbitState.
  std::vector<Complex> forward_stiffness_, forward_damping_, backward_stiffness_, backward_damping_;
  std::shared_ptr<const model::DirectionalSystem> directional_;
  StatorDynamics stator_;
  int phi_ = 0;  // index of the spin angle; omega follows it
  model::Contact contact_;
  ContactLaw law_;
  double radius_ = 0;
  double imbalance_ = 0;      // m a [kg m]
  double polar_inertia_ = 0;
  double drive_torque_ = 0;
  SpeedSchedule speed_;
  double max_phi_b_ = 0;
};

}  // namespace studyrun::transient
