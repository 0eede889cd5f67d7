#pragma once
// The nonlinear rub model of the contract's "Transient model" section, reduced
// to modes (the paper's numerical model):
//   rotor:  eta_i'' + 2 zeta_i w_i eta_i' + w_i^2 eta_i = sum_k Phi_i(b_k) F_r,k + Phi_i(z_u) F_u,
//           plus, for a coupled rotor (modal_rotor.h), (C_m - j omega G_m) eta' on the left,
//           plus, on anisotropic or cross-coupled supports (ModalRotor::Anisotropic),
//           F_k eta + F_c eta' + B_k conj(eta) + B_c conj(eta') on the left (elliptical orbits),
//           Z_r(b_k) = sum_i Phi_i(b_k) eta_i at each contact k (one, or several:
//           model.contacts, each with its own clearance, radius, law and stator)
//   stator: its type's equations (stator_dynamics.h), e.g. m_s Z_s'' + c_s Z_s' + k_s Z_s = -F_r
//   contact: e = Z_r - Z_s = |e| e^{j gamma}, delta = |e| - C_r,
//            delta' = Re(e' e^{-j gamma}), V_t = omega r + Im(e' e^{-j gamma}),
//            N = k_L delta + c_L delta'  or  k_NL delta^m + c_NL delta^m delta'  (>= 0),
//            f = mu N sgn(V_t)  (slip; sgn regularised as tanh(V_t / v_s))  or  mu N (fixed),
//            F_r = -(N + j f) e^{j gamma}
//   imbalance: F_u = m a (omega^2 - j omega') e^{j phi}, phi' = omega
//   spin: omega imposed (constant or a linear ramp), or free with polar
//         inertia I_p: I_p omega' = T_drive - sum_k r_k f_k.
// A rotor-only stator (Yu et al., Eq. 17) stays at the origin and its spring
// k_s acts in series with the contact spring, so the normal force follows
// from the force balance at each instant (no stator ODE).
//
// Each contact k has its own kinematics, law and stator: the contact lines
// above hold for each, with Z_r(b_k), its stator's Z_s,k, C_r,k and r_k.
//
// State layout (no heap: a fixed-capacity Eigen vector): eta (re, im per mode),
// eta', the stators' slots (StatorDynamics; contact 1's, then contact 2's, ...),
// phi, omega.
#include <complex>
#include <string>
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
/// Contacts a run keeps (the first with any stator; the later ones lumped:
/// at most one stator degree of freedom each).
inline constexpr int kMaxContacts = 8;
inline constexpr int kMaxLumpedStatorSlots = 4;
inline constexpr int kMaxStateSize =
    4 * kMaxTransientModes + 4 * kMaxStatorDofs + kMaxLumpedStatorSlots * (kMaxContacts - 1) + 2;
/// Which contacts touch: bit k set while contact k + 1 does (a one-contact
/// run: 0 or 1). The integrator's events are the changes of this set.
using ContactSet = unsigned;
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
/// and the drive (radius: contact 1's), and the contacts after the first.
struct RubModel {
  model::ModalRotor rotor;
  model::Stator stator;
  model::Contact contact;
  Drive drive;
  /// Contacts 2, 3, ... (model::ContactSites after the first; their shapes
  /// are rotor.more_contact_shapes); empty: one contact.
  std::vector<model::ContactSite> more_contacts;
  size_t contacts() const { return 1 + more_contacts.size(); }
};
RubModel MakeRubModel(const model::Model& model, model::ModalRotor rotor);

/// Why the transient cannot run contact `site` (empty: it can): a massless
/// point-mass stator without damping under slip-dependent friction, or (for
/// a contact after the first, `later`) a stator with more than one degree of
/// freedom.
std::string TransientContactProblem(const model::ContactSite& site, bool later);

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

  int size() const { return phi_ + 2; }
  int contacts() const { return static_cast<int>(sites_.size()); }

  /// Initial state: the first mode that moves contact 1 displaced to
  /// |Z_r(b_1)| = eccentricity * C_r,1 along x, precessing at precession_hz
  /// (the other contacts wherever that mode puts them).
  State InitialState(double eccentricity, double precession_hz, double radial_velocity = 0) const;
  /// The steady state of the linear system under a contact force F0 e^{j w t}
  /// (w = 2 pi precession_hz, signed): each mode at its receptance,
  /// eta_i = Phi_i(b) F0 / (omega_i^2 - w^2 + 2 j zeta_i omega_i w), the stator
  /// at its steady response to -F0 (StatorDynamics::Orbit), velocities j w times; the orbit the
  /// analytic model predicts when F0 is its contact force. One contact only
  /// (throws std::invalid_argument for several: the start needs each one's force).
  State OrbitState(const OrbitStart& orbit) const;

  /// dy/dt. Never throws, never allocates.
  void Derivative(double t, const State& y, State& dy) const;

  /// Contact 1's kinematics and forces (ContactAt(y, 0)).
  ContactState Contact(const State& y) const { return ContactAt(y, 0); }
  /// Contact k's (0 = contact 1). `forces_only`: a contact that does not
  /// touch stops at its distance (force 0; slip and rates left unset).
  ContactState ContactAt(const State& y, int k, bool forces_only = false) const;
  /// delta_k > 0 of every contact, as a set (positions only: the integrator
  /// asks it several times a step); one contact: 0 or 1.
  ContactSet InContact(const State& y) const;

  double clearance(int k = 0) const { return sites_[static_cast<size_t>(k)].contact.clearance; }
  double radius(int k = 0) const { return sites_[static_cast<size_t>(k)].radius; }
  /// Per-component absolute error scale: metres of contact displacement.
  State ErrorScale(double absolute_tolerance) const;

 private:
  /// One contact: its law, its stator and where the stator's slots sit in
  /// the state, the rotor's radius and mode shapes there.
  struct Site {
    Site(const model::Contact& contact, const model::Stator& stator, double radius, int slot);
    model::Contact contact;
    ContactLaw law;
    StatorDynamics stator;
    double radius = 0;
    int slot = 0;                        // its stator's first slot in the state
    double phi[kMaxTransientModes] = {};  // Phi_i(b_k)
  };
  /// Black's massless stator and the contact forces it moves under, solved
  /// together from the rotor's contact point and the stator's tangential
  /// deflection y (the state): see rub_system.cc.
  void SolveMasslessStator(const Site& site, ContactState& s, Complex rotor_velocity, double tangential) const;
  /// The same without stator damping, for Black's fixed-direction friction:
  /// the stator's position is then an algebraic function of the rotor's.
  void SolveAlgebraicStator(const Site& site, ContactState& s, Complex rotor_velocity) const;
  /// sum_i Phi_i(b_k) (y[offset + 2i] + j y[offset + 2i + 1]): contact k's
  /// position (offset 0) or velocity (offset 2n) from the modal coordinates.
  Complex AtContact(const Site& site, const State& y, int offset) const;
  bool InContactAt(const Site& site, const State& y) const;
  /// dy/dt of a run with several contacts (Derivative's one-contact path
  /// stays free of loops over the contacts).
  void DerivativeOfSeveral(const State& y, State& dy) const;
  /// -(C_m eta')_i + j omega (G_m eta')_i added to each mode's acceleration.
  void AddCoupling(const State& y, double omega, State& dy) const;
  /// The anisotropic supports' share of eta'' (issue 22): -(F_k eta + F_c eta'
  /// + B_k conj(eta) + B_c conj(eta')) added to dy's accelerations.
  void AddSupportAnisotropy(const State& y, State& dy) const;

  struct ModeTerms {
    double w2, two_zeta_w, phi_b, phi_u;  // phi_b: Phi_i(b_1), contact 1's
  };
  int modes_ = 0;
  ModeTerms terms_[kMaxTransientModes];
  // Velocity coupling of a coupled rotor, row-major n x n (empty otherwise):
  // the bearings' damping C_m and the gyroscopic matrix G_m.
  std::vector<double> damping_coupling_, gyroscopic_;
  std::vector<Site> sites_;  // contact 1 first
  // Anisotropic or cross-coupled supports, row-major n x n (all empty for
  // isotropic ones), and their 2n x 2n steady-state system for OrbitState.
  std::vector<Complex> forward_stiffness_, forward_damping_, backward_stiffness_, backward_damping_;
  std::shared_ptr<const model::DirectionalSystem> directional_;
  int phi_ = 0;  // index of the spin angle; omega follows it
  double imbalance_ = 0;      // m a [kg m]
  double polar_inertia_ = 0;
  double drive_torque_ = 0;
  SpeedSchedule speed_;
  double max_phi_b_ = 0;  // max |Phi_i(b_1)|
  double max_phi_ = 0;    // max |Phi_i(b_k)| over every contact (the error scale)
};

}  // namespace studyrun::transient
