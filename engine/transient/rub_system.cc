#include "engine/transient/rub_system.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/common/units.h"

namespace studyrun::transient {

Drive DriveOf(const model::Rotor& r) { return {r.radius, r.imbalance, r.polar_inertia, r.drive_torque}; }

RubModel MakeRubModel(const model::Model& m, model::ModalRotor rotor) {
  return {std::move(rotor), m.stator, m.contact, DriveOf(m.rotor)};
}

RubSystem::RubSystem(const RubModel& m, const SpeedSchedule& speed)
    : stator_(m.stator), contact_(m.contact), law_(m.contact, m.stator), radius_(m.drive.radius),
      imbalance_(m.drive.imbalance), polar_inertia_(m.drive.polar_inertia), drive_torque_(m.drive.drive_torque),
      speed_(speed) {
  const model::ModalRotor& rotor = m.rotor;
  if (rotor.modes.size() > static_cast<size_t>(kMaxTransientModes))
    throw std::invalid_argument(fmt::format("the transient analysis keeps at most {} modes, the rotor has {}",
                                            kMaxTransientModes, rotor.modes.size()));
  modes_ = static_cast<int>(rotor.modes.size());
  for (int i = 0; i < modes_; ++i) {
    const auto& mode = rotor.modes[static_cast<size_t>(i)];
    terms_[i] = {mode.natural_frequency * mode.natural_frequency, 2 * mode.damping_ratio * mode.natural_frequency,
                 mode.shape_at_contact, mode.shape_at_imbalance};
    max_phi_b_ = std::max(max_phi_b_, std::abs(mode.shape_at_contact));
  }
  damping_coupling_ = rotor.damping_coupling;
  gyroscopic_ = rotor.gyroscopic;
  if (speed_.free_spin && !(polar_inertia_ > 0))
    throw std::invalid_argument("a free spin needs model.rotor.polar_inertia > 0");
}

State RubSystem::InitialState(double eccentricity, double precession_hz) const {
  State y = State::Zero(size());
  int first = 0;
  while (first < modes_ && std::abs(terms_[first].phi_b) < 1e-9 * max_phi_b_) ++first;
  if (first == modes_) throw std::invalid_argument("no rotor mode moves the contact point");
  const double eta = eccentricity * contact_.clearance / terms_[first].phi_b;
  const double w = HzToRadS(precession_hz);
  y[2 * first] = eta;                       // eta = eta0 (real)
  y[2 * modes_ + 2 * first + 1] = w * eta;  // eta' = j w eta0
  y[4 * modes_ + 5] = speed_.start_rad_s;
  return y;
}

State RubSystem::OrbitState(const OrbitStart& orbit) const {
  State y = State::Zero(size());
  const double w = HzToRadS(orbit.precession_hz);
  const Complex f0 = -Complex(orbit.normal_force_n, orbit.friction_force_n);  // F_r at t = 0, contact along +x
  const Complex jw(0, w);
  for (int i = 0; i < modes_; ++i) {
    const auto& t = terms_[i];
    const Complex eta = t.phi_b * f0 / Complex(t.w2 - w * w, t.two_zeta_w * w);
    const Complex rate = jw * eta;
    y[2 * i] = eta.real();
    y[2 * i + 1] = eta.imag();
    y[2 * modes_ + 2 * i] = rate.real();
    y[2 * modes_ + 2 * i + 1] = rate.imag();
  }
  if (stator_.mass > 0) {
    const Complex zs = -f0 / Complex(stator_.stiffness - stator_.mass * w * w, stator_.damping * w);
    const Complex vs = jw * zs;
    y[4 * modes_] = zs.real();
    y[4 * modes_ + 1] = zs.imag();
    y[4 * modes_ + 2] = vs.real();
    y[4 * modes_ + 3] = vs.imag();
  }
  y[4 * modes_ + 5] = speed_.start_rad_s;
  return y;
}

ContactState RubSystem::Contact(const State& y) const {
  ContactState s;
  const int n = modes_;
  const Complex zr = AtContact(y, 0), vr = AtContact(y, 2 * n);
  const Complex zs(y[4 * n], y[4 * n + 1]), vs(y[4 * n + 2], y[4 * n + 3]);
  s.rotor = zr;
  s.stator = zs;
  s.speed = y[4 * n + 5];
  s.relative = zr - zs;
  const Complex rate = vr - vs;
  s.distance = std::abs(s.relative);
  const Complex u = s.distance > 0 ? s.relative / s.distance : Complex(1, 0);
  const Complex local = rate * std::conj(u);  // e' e^{-j gamma}
  s.penetration = s.distance - contact_.clearance;
  s.penetration_rate = local.real();
  s.slip_velocity = s.speed * radius_ + local.imag();
  s.normal_force = law_.NormalForce(s.penetration, s.penetration_rate);
  const double direction = contact_.friction_direction == model::FrictionDirection::kSlip
                               ? std::tanh(s.slip_velocity / contact_.slip_velocity)
                               : 1.0;
  s.friction_force = contact_.friction * s.normal_force * direction;
  s.force_on_rotor = -Complex(s.normal_force, s.friction_force) * u;
  return s;
}

Complex RubSystem::AtContact(const State& y, int offset) const {
  Complex sum = 0;
  for (int i = 0; i < modes_; ++i) sum += terms_[i].phi_b * Complex(y[offset + 2 * i], y[offset + 2 * i + 1]);
  return sum;
}

bool RubSystem::InContact(const State& y) const {
  return std::abs(AtContact(y, 0) - Complex(y[4 * modes_], y[4 * modes_ + 1])) > contact_.clearance;
}

void RubSystem::Derivative(double /*t*/, const State& y, State& dy) const {
  const int n = modes_;
  const ContactState c = Contact(y);
  const double phi = y[4 * n + 4], omega = y[4 * n + 5];
  const double omega_rate =
      speed_.free_spin ? (drive_torque_ - radius_ * c.friction_force) / polar_inertia_ : speed_.ramp_rad_s2;
  // Imbalance: m a (omega^2 - j omega') e^{j phi}.
  const Complex fu = imbalance_ > 0 ? imbalance_ * Complex(omega * omega, -omega_rate) * std::polar(1.0, phi) : Complex(0);
  const Complex fr = c.force_on_rotor;
  const bool coupled = !damping_coupling_.empty() || !gyroscopic_.empty();
  for (int i = 0; i < n; ++i) {
    const auto& t = terms_[i];
    const double x = y[2 * i], v = y[2 * i + 1];
    const double xd = y[2 * n + 2 * i], vd = y[2 * n + 2 * i + 1];
    dy[2 * i] = xd;
    dy[2 * i + 1] = vd;
    dy[2 * n + 2 * i] = -t.two_zeta_w * xd - t.w2 * x + t.phi_b * fr.real() + t.phi_u * fu.real();
    dy[2 * n + 2 * i + 1] = -t.two_zeta_w * vd - t.w2 * v + t.phi_b * fr.imag() + t.phi_u * fu.imag();
    if (coupled) {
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
  if (stator_.mass > 0) {
    const Complex zs(y[4 * n], y[4 * n + 1]), vs(y[4 * n + 2], y[4 * n + 3]);
    const Complex as = (-fr - stator_.damping * vs - stator_.stiffness * zs) / stator_.mass;
    dy[4 * n] = vs.real();
    dy[4 * n + 1] = vs.imag();
    dy[4 * n + 2] = as.real();
    dy[4 * n + 3] = as.imag();
  } else {
    dy[4 * n] = dy[4 * n + 1] = dy[4 * n + 2] = dy[4 * n + 3] = 0;
  }
  dy[4 * n + 4] = omega;
  dy[4 * n + 5] = omega_rate;
}

State RubSystem::ErrorScale(double atol) const {
  // Modal coordinates carry m sqrt(kg): a metre at the contact is 1/max|Phi_i(b)|.
  State s(size());
  const double modal = atol / max_phi_b_;
  for (int i = 0; i < 4 * modes_; ++i) s[i] = modal;
  s[4 * modes_] = s[4 * modes_ + 1] = atol;
  s[4 * modes_ + 2] = s[4 * modes_ + 3] = atol;
  s[4 * modes_ + 4] = atol / radius_;  // spin angle: a surface arc of atol
  s[4 * modes_ + 5] = atol / radius_;
  return s;
}

}  // namespace studyrun::transient
