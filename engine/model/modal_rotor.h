#pragma once
// The modal description of a rotor at the contact: what the analytic and the
// transient analyses see. Any rotor model (Jeffcott, uniform Euler beam, later
// a finite-element rotor) reduces to this: mass-normalised modes with natural
// frequency omega_ni, mode-shape value Phi_i(b) at the contact (and at the
// imbalance plane), and modal damping ratio zeta_i.
#include <complex>
#include <vector>

#include "engine/model/model.h"

namespace studyrun::model {

struct Mode {
  double natural_frequency = 0;  ///< omega_ni [rad/s]
  double shape_at_contact = 0;   ///< Phi_i(b) [1/sqrt(kg)], mass-normalised
  double shape_at_imbalance = 0; ///< Phi_i(z_u) [1/sqrt(kg)]
  double damping_ratio = 0;      ///< zeta_i [-]
};

struct ModalRotor {
  std::vector<Mode> modes;
  /// Velocity coupling of the modes, n x n row-major, empty when zero:
  /// damping_coupling = Phi^T C Phi (non-proportional bearing damping, on top
  /// of each mode's own 2 zeta_i omega_ni), gyroscopic = Phi^T G Phi (enters
  /// as -j omega G eta' at spin omega). The modal equations are
  ///   eta'' + (diag(2 zeta omega_n) + C_m - j omega G_m) eta' + diag(omega_n^2) eta = Phi(b) F.
  std::vector<double> damping_coupling;
  std::vector<double> gyroscopic;
  /// Anisotropic or cross-coupled supports (issue 22; bearing_coefficients.h),
  /// n x n row-major complex, all four empty when every support is isotropic.
  /// With Z = x + j y a support's force -K (x, y) - C (x', y') is
  ///   -(k_f Z + k_b conj(Z)) - (c_f Z' + c_b conj(Z')),
  ///   k_f = (kxx + kyy)/2 + j (kyx - kxy)/2,  k_b = (kxx - kyy)/2 + j (kyx + kxy)/2
  /// (the same for c). The basis (and damping_coupling) holds Re k_f, Re c_f;
  /// on it the rest enters the modal equations as
  ///   ... + F_c eta' + F_k eta + B_c conj(eta') + B_k conj(eta) = Phi(b) F,
  /// F_k = Phi^T j Im(k_f) Phi, B_k = Phi^T k_b Phi (Phi the support node's
  /// rows of the basis), and B_k = B_c = 0 is today's one-plane model.
  std::vector<std::complex<double>> forward_stiffness, forward_damping;    ///< F_k, F_c
  std::vector<std::complex<double>> backward_stiffness, backward_damping;  ///< B_k, B_c
  /// The shapes at the contacts after the first (Model::more_contacts):
  /// more_contact_shapes[c][i] = Phi_i at contact c + 2 [1/sqrt(kg)]; empty
  /// with one contact.
  std::vector<std::vector<double>> more_contact_shapes;
  /// The number of contacts the shapes are given at (1 + more_contact_shapes).
  size_t contacts() const { return 1 + more_contact_shapes.size(); }
  /// Phi_i at contact c (0 = the first, Mode::shape_at_contact).
  double ShapeAt(size_t c, size_t i) const {
    return c == 0 ? modes[i].shape_at_contact : more_contact_shapes[c - 1][i];
  }
  /// The modes are independent (no coupling matrix): the sum of Eq. (27) holds.
  bool Uncoupled() const { return damping_coupling.empty() && gyroscopic.empty() && !Anisotropic(); }
  /// The supports couple forward and backward whirl (or carry skew cross
  /// terms): the four matrices above are set.
  bool Anisotropic() const { return !backward_stiffness.empty(); }
  /// Entry (i, j) of the full modal damping matrix diag(2 zeta omega_n) + C_m.
  double Damping(size_t i, size_t j) const;
  /// Entry (i, j) of G_m (0 when there is none).
  double Gyroscopic(size_t i, size_t j) const {
    return gyroscopic.empty() ? 0.0 : gyroscopic[i * modes.size() + j];
  }
};

/// The same rotor seen from contact c alone: shape_at_contact is Phi_i at
/// contact c, and no other contact (a single-contact analysis of contact c).
ModalRotor AtContact(const ModalRotor& rotor, size_t c);

/// Jeffcott: one mode, omega_n = sqrt(k/m), Phi = 1/sqrt(m), zeta = c / (2 sqrt(k m)).
/// Uniform pinned-pinned beam, Eq. (20): Phi_i(z) = sqrt(2/(rho A L)) sin(i pi z/L),
/// omega_ni = sqrt(EI/(rho A)) (i pi/L)^2.
/// A finite-element rotor: ReduceFiniteElementRotor (fe_rotor.h).
ModalRotor MakeModalRotor(const Rotor& rotor);
/// The rotor's full modal model for the modal analysis: every mode of a
/// finite-element mesh, at least `modes` modes of a uniform beam (the
/// closed form has as many as asked), the one mode of a Jeffcott rotor.
ModalRotor MakeFullModalRotor(const Rotor& rotor, int modes);

/// Cross-section area and second moment of area of a hollow circular shaft.
double SectionArea(const UniformBeamRotor& beam);
double SectionInertia(const UniformBeamRotor& beam);

}  // namespace studyrun::model
