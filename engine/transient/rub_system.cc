#include "engine/transient/rub_system.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "engine/common/units.h"

namespace studyrun::transient {

Drive DriveOf(const model::Rotor& r) { return {r.radius, r.imbalance, r.polar_inertia, r.drive_torque}; }

RubModel MakeRubModel(const model::Model& m, model::ModalRotor rotor) {
  std::vector<model::ContactSite> sites = model::ContactSites(m);
  sites.erase(sites.begin());  // contact 1 is the shorthand's: stator, contact, drive.radius
  return {std::move(rotor), m.stator, m.contact, DriveOf(m.rotor), std::move(sites)};
}

std::string TransientContactProblem(const model::ContactSite& site, bool later) {
  const StatorDynamics stator(site.stator);
  if (later && stator.slots() > kMaxLumpedStatorSlots)
    return fmt::format("a contact after the first has a lumped stator (one degree of freedom), this one has {}",
                       stator.dofs());
  if (stator.massless() && !(stator.damping() > 0) && site.contact.friction_direction == model::FrictionDirection::kSlip)
    return "the transient's massless point-mass stator needs stator.damping > 0 with the slip-dependent friction law "
           "(with c_s = 0 its tangential deflection would follow the regularised sliding force instantly, an unbounded "
           "rate in slip); give a small damping, a small mass, contact.friction_direction: fixed, or stator type "
           "rotor_only for Yu et al.'s model";
  return {};
}

RubSystem::Site::Site(const model::Contact& c, const model::Stator& s, double r, int first_slot)
    : contact(c), law(c, s), stator(s), radius(r), slot(first_slot) {}

RubSystem::RubSystem(const RubModel& m, const SpeedSchedule& speed)
    : imbalance_(m.drive.imbalance), polar_inertia_(m.drive.polar_inertia), drive_torque_(m.drive.drive_torque),
      speed_(speed) {
  const model::ModalRotor& rotor = m.rotor;
  if (rotor.modes.size() > static_cast<size_t>(kMaxTransientModes))
    throw std::invalid_argument(fmt::format("the transient analysis keeps at most {} modes, the rotor has {}",
                                            kMaxTransientModes, rotor.modes.size()));
  if (m.contacts() > static_cast<size_t>(kMaxContacts))
    throw std::invalid_argument(
        fmt::format("the transient analysis keeps at most {} contacts, the model has {}", kMaxContacts, m.contacts()));
  if (rotor.contacts() < m.contacts())
    throw std::invalid_argument(fmt::format("the modal rotor gives its shapes at {} contacts, the model has {}",
                                            rotor.contacts(), m.contacts()));
  modes_ = static_cast<int>(rotor.modes.size());
  for (int i = 0; i < modes_; ++i) {
    const auto& mode = rotor.modes[static_cast<size_t>(i)];
    terms_[i] = {mode.natural_frequency * mode.natural_frequency, 2 * mode.damping_ratio * mode.natural_frequency,
                 mode.shape_at_contact, mode.shape_at_imbalance};
    max_phi_b_ = std::max(max_phi_b_, std::abs(mode.shape_at_contact));
  }
  // Contact 1's stator slots follow eta', each later contact's the one before.
  sites_.reserve(m.contacts());
  int slot = 4 * modes_;
  for (size_t k = 0; k < m.contacts(); ++k) {
    const model::ContactSite site = k == 0 ? model::ContactSite{0, m.drive.radius, m.contact, m.stator} : m.more_contacts[k - 1];
    if (const std::string problem = TransientContactProblem(site, k > 0); !problem.empty())
      throw std::invalid_argument(k == 0 ? problem : fmt::format("contact {} (model.contacts[{}]): {}", k + 1, k, problem));
    sites_.emplace_back(site.contact, site.stator, site.radius, slot);
    for (int i = 0; i < modes_; ++i) {
      sites_.back().phi[i] = rotor.ShapeAt(k, static_cast<size_t>(i));
      max_phi_ = std::max(max_phi_, std::abs(sites_.back().phi[i]));
    }
    slot += sites_.back().stator.slots();
  }
  phi_ = slot;
  damping_coupling_ = rotor.damping_coupling;
  gyroscopic_ = rotor.gyroscopic;
  if (rotor.Anisotropic()) {
    // A zero matrix (no cross terms: F_k, F_c; no damping anisotropy: B_c)
    // is dropped, so that Derivative skips it.
    auto kept = [](const std::vector<Complex>& v) {
      for (const Complex& x : v)
        if (x != Complex(0)) return v;
      return std::vector<Complex>{};
    };
    forward_stiffness_ = kept(rotor.forward_stiffness);
    forward_damping_ = kept(rotor.forward_damping);
    backward_stiffness_ = rotor.backward_stiffness;  // set: the model is anisotropic
    backward_damping_ = kept(rotor.backward_damping);
    directional_ = std::make_shared<const model::DirectionalSystem>(rotor);
  }
  if (speed_.free_spin && !(polar_inertia_ > 0))
    throw std::invalid_argument("a free spin needs model.rotor.polar_inertia > 0");
}

State RubSystem::InitialState(double eccentricity, double precession_hz, double radial_velocity) const {
  State y = State::Zero(size());
  int first = 0;
  while (first < modes_ && std::abs(terms_[first].phi_b) < 1e-9 * max_phi_b_) ++first;
  if (first == modes_) throw std::invalid_argument("no rotor mode moves the contact point");
  const double eta = eccentricity * clearance() / terms_[first].phi_b;
  const double w = HzToRadS(precession_hz);
  y[2 * first] = eta;                       // eta = eta0 (real)
  y[2 * modes_ + 2 * first + 1] = w * eta;  // eta' = j w eta0
  // A radial impact: Z_r(b)' = phi_b eta' gains the real (outward, along
  // Z_r(b) = C_r e) velocity radial_velocity.
  y[2 * modes_ + 2 * first] = radial_velocity / terms_[first].phi_b;
  y[phi_ + 1] = speed_.start_rad_s;
  return y;
}

State RubSystem::OrbitState(const OrbitStart& orbit) const {
  if (sites_.size() > 1)
    throw std::invalid_argument("a start on the analytic orbit (initial.from: analytic) needs one contact: with several "
                                "each contact's force on the orbit is unknown to the one-contact analytic model");
  const StatorDynamics& stator = sites_[0].stator;
  State y = State::Zero(size());
  const double w = HzToRadS(orbit.precession_hz);
  const Complex f0 = -Complex(orbit.normal_force_n, orbit.friction_force_n);  // F_r at t = 0, contact along +x
  const Complex jw(0, w);
  // A coupled rotor's modes move together on the orbit: eta0 solves
  // (Lambda - w^2 + j w (diag(2 zeta omega_n) + C_m) + omega w G_m) eta0 = Phi_b F_r(0),
  // the modal equations (Derivative) for eta = eta0 e^{j w t} at spin omega.
  Eigen::VectorXcd coupled_eta;
  if (directional_) {
    // Anisotropic supports: eta = A e^{jwt} + B e^{-jwt} (directional_system.h),
    // an elliptical orbit; at t = 0, eta = A + B and eta' = j w (A - B).
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(2 * modes_);
    for (int i = 0; i < modes_; ++i) rhs(i) = terms_[i].phi_b * f0;
    const Eigen::VectorXcd x = directional_->At(w, speed_.start_rad_s).partialPivLu().solve(rhs);
    for (int i = 0; i < modes_; ++i) {
      const Complex a = x(i), b = std::conj(x(modes_ + i)), eta = a + b, rate = jw * (a - b);
      y[2 * i] = eta.real();
      y[2 * i + 1] = eta.imag();
      y[2 * modes_ + 2 * i] = rate.real();
      y[2 * modes_ + 2 * i + 1] = rate.imag();
    }
  } else if (!damping_coupling_.empty() || !gyroscopic_.empty()) {
    const double omega = speed_.start_rad_s;
    Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(modes_, modes_);
    Eigen::VectorXcd rhs(modes_);
    for (int i = 0; i < modes_; ++i) {
      const auto& t = terms_[i];
      a(i, i) = Complex(t.w2 - w * w, t.two_zeta_w * w);
      rhs(i) = t.phi_b * f0;
      for (int j = 0; j < modes_; ++j) {
        const size_t k = static_cast<size_t>(i) * static_cast<size_t>(modes_) + static_cast<size_t>(j);
        if (!damping_coupling_.empty()) a(i, j) += jw * damping_coupling_[k];
        if (!gyroscopic_.empty()) a(i, j) += omega * w * gyroscopic_[k];
      }
    }
    coupled_eta = a.partialPivLu().solve(rhs);
  }
  for (int i = 0; i < modes_ && !directional_; ++i) {
    const auto& t = terms_[i];
    const Complex eta = coupled_eta.size() > 0 ? coupled_eta(i) : t.phi_b * f0 / Complex(t.w2 - w * w, t.two_zeta_w * w);
    const Complex rate = jw * eta;
    y[2 * i] = eta.real();
    y[2 * i + 1] = eta.imag();
    y[2 * modes_ + 2 * i] = rate.real();
    y[2 * modes_ + 2 * i + 1] = rate.imag();
  }
  const Complex zs = stator.Orbit(-f0, w, y.data() + 4 * modes_);
  if (stator.massless()) {  // its state: the tangential deflection y in the frame of e
    const Complex e = AtContact(sites_[0], y, 0) - zs;
    y[4 * modes_] = std::abs(e) > 0 ? (zs * std::conj(e / std::abs(e))).imag() : 0.0;
  }
  y[phi_ + 1] = speed_.start_rad_s;
  return y;
}

ContactState RubSystem::ContactAt(const State& y, int k, bool forces_only) const {
  const Site& site = sites_[static_cast<size_t>(k)];
  const StatorDynamics& stator = site.stator;
  const model::Contact& contact = site.contact;
  ContactState s;
  const int n = modes_;
  Complex zr = 0, vr = 0;  // AtContact(site, y, 0) and (.., 2 n) in one pass
  for (int i = 0; i < n; ++i) {
    zr += site.phi[i] * Complex(y[2 * i], y[2 * i + 1]);
    vr += site.phi[i] * Complex(y[2 * n + 2 * i], y[2 * n + 2 * i + 1]);
  }
  s.rotor = zr;
  s.speed = y[phi_ + 1];
  if (stator.massless()) {
    if (stator.damping() > 0)
      SolveMasslessStator(site, s, vr, y[site.slot]);
    else
      SolveAlgebraicStator(site, s, vr);
    return s;
  }
  s.stator = stator.Position(y.data() + site.slot);
  s.stator_velocity = stator.Velocity(y.data() + site.slot);
  s.relative = zr - s.stator;
  s.distance = std::abs(s.relative);
  s.penetration = s.distance - contact.clearance;
  // The right-hand side of several contacts needs no more of a contact that
  // does not touch: no force (N(delta <= 0) = 0), its stator moves freely.
  if (forces_only && !(s.penetration > 0)) return s;
  const Complex rate = vr - s.stator_velocity;
  const Complex u = s.distance > 0 ? s.relative / s.distance : Complex(1, 0);
  const Complex local = rate * std::conj(u);  // e' e^{-j gamma}
  s.penetration_rate = local.real();
  s.slip_velocity = s.speed * site.radius + local.imag();
  s.normal_force = site.law.NormalForce(s.penetration, s.penetration_rate);
  const double direction = contact.friction_direction == model::FrictionDirection::kSlip
                               ? SlipSign(s.slip_velocity / contact.slip_velocity)
                               : 1.0;
  s.friction_force = contact.friction * s.normal_force * direction;
  s.force_on_rotor = -Complex(s.normal_force, s.friction_force) * u;
  return s;
}

Complex RubSystem::AtContact(const Site& site, const State& y, int offset) const {
  Complex sum = 0;
  for (int i = 0; i < modes_; ++i) sum += site.phi[i] * Complex(y[offset + 2 * i], y[offset + 2 * i + 1]);
  return sum;
}

bool RubSystem::InContactAt(const Site& site, const State& y) const {
  const Complex zr = AtContact(site, y, 0);
  const double clearance = site.contact.clearance;
  if (site.stator.massless()) {  // P = sqrt(|Z_r|^2 - y^2) beyond the clearance
    const double t = y[site.slot];
    return std::norm(zr) - t * t > clearance * clearance;
  }
  return std::abs(zr - site.stator.Position(y.data() + site.slot)) > clearance;
}

ContactSet RubSystem::InContact(const State& y) const {
  if (sites_.size() == 1) return InContactAt(sites_[0], y) ? 1u : 0u;
  ContactSet set = 0;
  for (size_t k = 0; k < sites_.size(); ++k)
    if (InContactAt(sites_[k], y)) set |= 1u << k;
  return set;
}

void RubSystem::AddCoupling(const State& y, double omega, State& dy) const {
  const int n = modes_;
  for (int i = 0; i < n; ++i) {
    // -(C_m eta')_i + j omega (G_m eta')_i, eta' = (xd + j vd) per mode.
    double c_re = 0, c_im = 0, g_re = 0, g_im = 0;
    const size_t row = static_cast<size_t>(i) * static_cast<size_t>(n);
    for (int j = 0; j < n; ++j) {
      const double ej_re = y[2 * n + 2 * j], ej_im = y[2 * n + 2 * j + 1];
      if (!damping_coupling_.empty()) {
        c_re += damping_coupling_[row + j] * ej_re;
        c_im += damping_coupling_[row + j] * ej_im;
      }
      if (!gyroscopic_.empty()) {
        g_re += gyroscopic_[row + j] * ej_re;
        g_im += gyroscopic_[row + j] * ej_im;
      }
    }
    dy[2 * n + 2 * i] += -c_re - omega * g_im;
    dy[2 * n + 2 * i + 1] += -c_im + omega * g_re;
  }
}

void RubSystem::Derivative(double /*t*/, const State& y, State& dy) const {
  if (sites_.size() > 1) return DerivativeOfSeveral(y, dy);
  const int n = modes_;
  const Site& site = sites_[0];
  const ContactState c = ContactAt(y, 0);
  const double phi = y[phi_], omega = y[phi_ + 1];
  const double omega_rate =
      speed_.free_spin ? (drive_torque_ - site.radius * c.friction_force) / polar_inertia_ : speed_.ramp_rad_s2;
  // Imbalance: m a (omega^2 - j omega') e^{j phi}.
  const Complex fu = imbalance_ > 0 ? imbalance_ * Complex(omega * omega, -omega_rate) * std::polar(1.0, phi) : Complex(0);
  const Complex fr = c.force_on_rotor;
  for (int i = 0; i < n; ++i) {
    const auto& t = terms_[i];
    const double x = y[2 * i], v = y[2 * i + 1];
    const double xd = y[2 * n + 2 * i], vd = y[2 * n + 2 * i + 1];
    dy[2 * i] = xd;
    dy[2 * i + 1] = vd;
    dy[2 * n + 2 * i] = -t.two_zeta_w * xd - t.w2 * x + t.phi_b * fr.real() + t.phi_u * fu.real();
    dy[2 * n + 2 * i + 1] = -t.two_zeta_w * vd - t.w2 * v + t.phi_b * fr.imag() + t.phi_u * fu.imag();
  }
  if (!damping_coupling_.empty() || !gyroscopic_.empty()) AddCoupling(y, omega, dy);
  if (!backward_stiffness_.empty()) AddSupportAnisotropy(y, dy);
  site.stator.Derivative(y.data() + site.slot, -fr, c.massless_rate, dy.data() + site.slot);
  dy[phi_] = omega;
  dy[phi_ + 1] = omega_rate;
}

void RubSystem::DerivativeOfSeveral(const State& y, State& dy) const {
  const int n = modes_;
  // Each contact's force enters every mode through its shape there,
  // Q_i = sum_k Phi_i(b_k) F_r,k; its stator moves under -F_r,k; the friction
  // torques sum.
  double q_re[kMaxTransientModes], q_im[kMaxTransientModes];
  double friction_torque = 0;
  for (size_t k = 0; k < sites_.size(); ++k) {
    const Site& site = sites_[k];
    const ContactState c = ContactAt(y, static_cast<int>(k), /*forces_only=*/true);
    const Complex fr = c.force_on_rotor;
    for (int i = 0; i < n; ++i) {
      q_re[i] = (k == 0 ? 0.0 : q_re[i]) + site.phi[i] * fr.real();
      q_im[i] = (k == 0 ? 0.0 : q_im[i]) + site.phi[i] * fr.imag();
    }
    friction_torque += site.radius * c.friction_force;
    site.stator.Derivative(y.data() + site.slot, -fr, c.massless_rate, dy.data() + site.slot);
  }
  const double phi = y[phi_], omega = y[phi_ + 1];
  const double omega_rate = speed_.free_spin ? (drive_torque_ - friction_torque) / polar_inertia_ : speed_.ramp_rad_s2;
  const Complex fu = imbalance_ > 0 ? imbalance_ * Complex(omega * omega, -omega_rate) * std::polar(1.0, phi) : Complex(0);
  for (int i = 0; i < n; ++i) {
    const auto& t = terms_[i];
    const double xd = y[2 * n + 2 * i], vd = y[2 * n + 2 * i + 1];
    dy[2 * i] = xd;
    dy[2 * i + 1] = vd;
    dy[2 * n + 2 * i] = -t.two_zeta_w * xd - t.w2 * y[2 * i] + q_re[i] + t.phi_u * fu.real();
    dy[2 * n + 2 * i + 1] = -t.two_zeta_w * vd - t.w2 * y[2 * i + 1] + q_im[i] + t.phi_u * fu.imag();
  }
  if (!damping_coupling_.empty() || !gyroscopic_.empty()) AddCoupling(y, omega, dy);
  if (!backward_stiffness_.empty()) AddSupportAnisotropy(y, dy);
  dy[phi_] = omega;
  dy[phi_ + 1] = omega_rate;
}

void RubSystem::AddSupportAnisotropy(const State& y, State& dy) const {
  const int n = modes_;
  for (int i = 0; i < n; ++i) {
    Complex sum = 0;
    const size_t row = static_cast<size_t>(i) * static_cast<size_t>(n);
    for (int j = 0; j < n; ++j) {
      const Complex eta(y[2 * j], y[2 * j + 1]), rate(y[2 * n + 2 * j], y[2 * n + 2 * j + 1]);
      const size_t k = row + static_cast<size_t>(j);
      sum += backward_stiffness_[k] * std::conj(eta);
      if (!forward_stiffness_.empty()) sum += forward_stiffness_[k] * eta;
      if (!forward_damping_.empty()) sum += forward_damping_[k] * rate;
      if (!backward_damping_.empty()) sum += backward_damping_[k] * std::conj(rate);
    }
    dy[2 * n + 2 * i] -= sum.real();
    dy[2 * n + 2 * i + 1] -= sum.imag();
  }
}

State RubSystem::ErrorScale(double atol) const {
  // Modal coordinates carry m sqrt(kg): a metre at the contact is 1/max|Phi_i(b)|
  // (at any contact, with several).
  State s(size());
  const double modal = atol / (sites_.size() == 1 ? max_phi_b_ : max_phi_);
  for (int i = 0; i < 4 * modes_; ++i) s[i] = modal;
  for (int i = 4 * modes_; i < phi_; ++i) s[i] = atol;  // stator coordinates are metres (and m/s)
  s[phi_] = atol / radius();  // spin angle: a surface arc of atol at contact 1
  s[phi_ + 1] = atol / radius();
  return s;
}

}  // namespace studyrun::transient
