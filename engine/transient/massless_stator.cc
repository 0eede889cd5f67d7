// Black's massless point-mass stator in the transient (Eq. 13): the contact
// and the stator solved together at each right-hand-side evaluation
// (stator_dynamics.h says which stator takes which path).
#include <algorithm>
#include <cmath>

#include "engine/transient/rub_system.h"

namespace studyrun::transient {

namespace {

// The massless stator's normal deflection with the contact's, beyond the
// clearance: P - C_r = (rho - C_r) + x_n. Returns rho.
double ContactDistance(const ContactLaw& law, double total, double clearance, double ks) {
  return clearance + law.ContactShare(total - clearance, ks);
}

}  // namespace

void RubSystem::SolveAlgebraicStator(const Site& site, ContactState& s, Complex vr) const {
  // c_s = 0 with Black's fixed-direction friction f = mu N (the plan refuses
  // c_s = 0 with the slip-dependent law): Eq. (13) makes the stator's
  // position algebraic, Z_s = (N + j mu N) u / k_s, so
  //   |Z_r|^2 = (rho + N / k_s)^2 + (mu N / k_s)^2,  N = N_el(rho - C_r),
  // whose left side grows with rho: bracketed Newton on rho in [C_r, |Z_r|].
  // The contact's damping acts on the normal rate through the series
  // c_L k_s^2 / (k_s + k_c)^2, as for the damped massless stator.
  const double ks = site.stator.stiffness(), mu = site.contact.friction, clearance = site.contact.clearance;
  const double r = std::abs(s.rotor);
  double rho = r;
  if (r > clearance) {
    auto g = [&](double x) {
      const double n = site.law.Elastic(x - clearance) / ks;
      return (x + n) * (x + n) + mu * n * mu * n - r * r;
    };
    double lo = clearance, hi = r;
    rho = 0.5 * (lo + hi);
    for (int i = 0; i < 100 && hi - lo > 1e-15 * r; ++i) {
      const double v = g(rho);
      (v > 0 ? hi : lo) = rho;
      const double n = site.law.Elastic(rho - clearance) / ks, dn = site.law.ElasticSlope(rho - clearance) / ks;
      double next = rho - v / (2 * (rho + n) * (1 + dn) + 2 * mu * mu * n * dn);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      rho = next;
    }
  }
  const double delta = rho - clearance, elastic = site.law.Elastic(delta);
  const double xn = elastic / ks, y = mu * elastic / ks, p_total = rho + xn;
  Complex u = r > 0 ? s.rotor / Complex(p_total, y) : Complex(1, 0);  // Z_r = (P + j y) u
  u /= std::abs(u);
  const Complex local = vr * std::conj(u);
  const double kc = site.law.ElasticSlope(delta), cc = site.law.Viscous(delta);
  const double rho_rate = delta > 0 ? local.real() * ks / (ks + kc) : local.real();
  const double c_eff = delta > 0 ? cc * ks * ks / ((ks + kc) * (ks + kc)) : 0.0;
  const double normal = delta > 0 ? std::max(0.0, elastic + c_eff * local.real()) : 0.0;
  const double gamma_rate = local.imag() / p_total;  // the stator turns with the contact
  s.stator = Complex(xn, y) * u;
  s.relative = rho * u;
  s.distance = rho;
  s.penetration = delta;
  s.penetration_rate = rho_rate;
  s.slip_velocity = s.speed * site.radius + rho * gamma_rate;
  s.normal_force = normal;
  s.friction_force = mu * normal;
  s.force_on_rotor = -Complex(normal, s.friction_force) * u;
  s.stator_velocity = Complex(local.real() - rho_rate, gamma_rate * xn) * u;
  s.massless_rate = 0;
}

void RubSystem::SolveMasslessStator(const Site& site, ContactState& s, Complex vr, double y) const {
  // Black's massless stator, c_s Z_s' + k_s Z_s = -F_r (Eq. 13 with damping).
  // In the contact frame u = e / |e| the stator sits at Z_s = (x_n + j y) u,
  // so Z_r = (P + j y) u with P = rho + x_n, rho = |e|. Along the normal the
  // stator is in series with the stiff contact: its deflection follows
  // quasi-statically, k_s x_n = N_el(rho - C_r) (the fast mode of the pair,
  // time constant (c_s + c_L) / (k_s + k_L), is not integrated), and the
  // pair's damping acts on the whole normal rate P' as the series
  //   C_eff = (c_s k_c^2 + c_L k_s^2) / (k_s + k_c)^2,  k_c = dN_el/d delta.
  // Along the tangent the stator is a state: c_s b + k_s y = f, b its
  // tangential speed, with f = mu N tanh(V_t / v_s), V_t = omega r + rho gamma'.
  // With Z_r' e^{-j gamma} = p + j q: q = y' + gamma' P, p = P' - gamma' y,
  // and b = q - gamma' rho, so V_t = omega r + q - b: one unknown, b, whose
  // equation has a rising left side and a falling right side (bracketed Newton).
  const double ks = site.stator.stiffness(), cs = site.stator.damping(), clearance = site.contact.clearance;
  const double r2 = std::norm(s.rotor);
  const double p_total = std::sqrt(std::max(r2 - y * y, 1e-30 * clearance * clearance));
  const double rho = p_total > clearance ? ContactDistance(site.law, p_total, clearance, ks) : p_total;
  const double delta = rho - clearance;
  const double xn = p_total - rho;
  const Complex u = s.rotor / Complex(p_total, y);  // |P + j y| = |Z_r|
  const Complex local = vr * std::conj(u);
  const double p = local.real(), q = local.imag(), tangential = s.speed * site.radius + q;
  const double kc = site.law.ElasticSlope(delta), cc = site.law.Viscous(delta);
  const double c_eff = delta > 0 ? (cs * kc * kc + cc * ks * ks) / ((ks + kc) * (ks + kc)) : 0.0;
  const double elastic = site.law.Elastic(delta), mu = site.contact.friction, vs = site.contact.slip_velocity;
  double b = -ks * y / cs, gamma_rate = (q - b) / rho, normal = 0;
  // N depends on gamma' through P' = p + gamma' y: two passes settle it.
  for (int pass = 0; pass < 2 && delta > 0; ++pass) {
    normal = std::max(0.0, elastic + c_eff * (p + gamma_rate * y));
    const double mu_n = mu * normal;
    if (site.contact.friction_direction == model::FrictionDirection::kFixed) {
      b = (mu_n - ks * y) / cs;
    } else if (mu_n > 0) {
      double lo = (-mu_n - ks * y) / cs, hi = (mu_n - ks * y) / cs;
      b = std::clamp(b, lo, hi);
      for (int i = 0; i < 100; ++i) {
        const double t = SlipSign((tangential - b) / vs);
        const double g = cs * b + ks * y - mu_n * t;
        (g > 0 ? hi : lo) = b;
        double next = b - g / (cs + mu_n * (1 - t * t) / vs);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        const bool done = std::abs(next - b) <= 1e-13 * (std::abs(b) + std::abs(tangential)) || hi - lo <= 0;
        b = next;
        if (done) break;
      }
    } else {
      b = -ks * y / cs;
    }
    gamma_rate = (q - b) / rho;
  }
  const double p_rate = p + gamma_rate * y;
  const double rho_rate = delta > 0 ? p_rate * ks / (ks + kc) : p_rate;
  s.stator = Complex(xn, y) * u;
  s.relative = rho * u;
  s.distance = rho;
  s.penetration = delta;
  s.penetration_rate = rho_rate;
  s.slip_velocity = tangential - b;
  s.normal_force = normal;
  s.friction_force = delta > 0 ? cs * b + ks * y : 0.0;
  s.force_on_rotor = -Complex(s.normal_force, s.friction_force) * u;
  s.stator_velocity = Complex(p_rate - rho_rate - gamma_rate * y, b) * u;
  s.massless_rate = b - gamma_rate * xn;  // y' = b - gamma' x_n
}

}  // namespace studyrun::transient
