#include "engine/analytic/contact_families.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <fmt/format.h>

#include "engine/analytic/receptance_matrix.h"
#include "engine/common/units.h"

namespace studyrun::analytic {

namespace {

// Contact k's effective receptance in a family, S_k^eff = e_k / F_k with
// F = S^{-1} e, in a pole-free form P_k, a positive multiple of it (the same
// signs and mu*), finite at every frequency. By Cramer's rule F_k = H_k / det M,
// H_k = det(M with column k replaced by e), so
//   P_k = e_k det(M) conj(H_k) = |det M|^2 e_k conj(F_k) = |det M|^2 |F_k|^2 S_k^eff,
// no division: P_k crosses 0 where a contact's force vanishes (S_k^eff
// through infinity).
// Every contact's P_k at one Omega. Without undamped poles M = S; with them
// M is the bordered matrix B (ReceptanceMatrix::Bordered), e extended by
// zeros: F is the first n entries of B^{-1} [e; 0], and
//   P_k = e_k det(B) conj(H_k) = |det B|^2 e_k conj(F_k) = |det B|^2 |F_k|^2 S_k^eff,
// H_k = det(B with column k replaced by [e; 0]) (Cramer's rule). P_k is a
// positive multiple of S_k^eff, finite at every frequency, and crosses 0
// where a contact's force vanishes (S_k^eff through infinity). B is finite
// at S's poles, where the forces that leave an undamped mode unexcited keep
// S_k^eff finite: no precision is lost there as it would be in W S.
void PoleFreeAll(const ReceptanceMatrix& s, const std::vector<double>& e, double omega, std::vector<Complex>& p) {
  thread_local Eigen::MatrixXcd m, replaced;
  if (s.HasPoles())
    s.Bordered(omega, m);
  else
    s.Backward(omega, m);
  const auto n = static_cast<Eigen::Index>(e.size());
  const auto size = m.rows();
  p.resize(e.size());
  if (size == 2) {  // two contacts, no undamped pole: in closed form
    const Complex det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    p[0] = e[0] * det * std::conj(m(1, 1) * e[0] - m(0, 1) * e[1]);
    p[1] = e[1] * det * std::conj(m(0, 0) * e[1] - m(1, 0) * e[0]);
    return;
  }
  const Complex det = m.fullPivLu().determinant();  // full pivoting: a singular M gives 0, not NaN
  for (Eigen::Index k = 0; k < n; ++k) {
    replaced = m;
    for (Eigen::Index r = 0; r < size; ++r) replaced(r, k) = r < n ? e[static_cast<size_t>(r)] : 0.0;
    p[static_cast<size_t>(k)] = e[static_cast<size_t>(k)] * det * std::conj(replaced.fullPivLu().determinant());
  }
}

// The samples' P of every contact, computed once for the family: each
// contact's analysis samples the same frequencies (the same resonances).
struct SampleCache {
  std::vector<double> omega;
  std::vector<std::vector<Complex>> p;  // p[i][k]
};

class FamilyResponse final : public BackwardResponse {
 public:
  FamilyResponse(const ReceptanceMatrix& s, const std::vector<double>& e, size_t k, SampleCache& cache)
      : s_(s), e_(e), k_(k), cache_(cache) {}

  Complex PoleFree(double omega) const override {
    thread_local std::vector<Complex> p;
    PoleFreeAll(s_, e_, omega, p);
    return p[k_];
  }
  void PoleFree(const double* omega, size_t n, double* re, double* im) const override {
    if (!(cache_.omega.size() == n && std::equal(omega, omega + n, cache_.omega.begin()))) {
      cache_.omega.assign(omega, omega + n);
      cache_.p.resize(n);
      for (size_t i = 0; i < n; ++i) PoleFreeAll(s_, e_, omega[i], cache_.p[i]);
    }
    for (size_t i = 0; i < n; ++i) {
      re[i] = cache_.p[i][k_].real();
      im[i] = cache_.p[i][k_].imag();
    }
  }
  std::vector<Receptance::Resonance> Resonances() const override { return s_.Resonances(); }
  bool IsDamped() const override { return s_.IsDamped(); }

 private:
  const ReceptanceMatrix& s_;
  const std::vector<double>& e_;
  size_t k_;
  SampleCache& cache_;
};

double RadiusToClearance(const model::ContactSite& c) { return c.radius / c.contact.clearance; }

// A simultaneous family: each contact's bands and jump (AnalyzeBackwardResponse),
// the bands where all roll, the first jump of any contact.
ContactFamily Simultaneous(const std::string& name, const ReceptanceMatrix& s, const std::vector<model::ContactSite>& sites,
                           double max_frequency_hz, int curve_points) {
  ContactFamily out;
  out.name = name;
  out.max_frequency_hz = max_frequency_hz;
  const std::vector<double> signs = FamilySigns(name, sites.size());
  std::vector<double> e(sites.size());
  for (size_t k = 0; k < sites.size(); ++k) e[k] = signs[k] * sites[k].contact.clearance;
  SampleCache cache;
  for (size_t k = 0; k < sites.size(); ++k) {
    const WhirlAnalysis w =
        AnalyzeBackwardResponse(FamilyResponse(s, e, k, cache), sites[k].contact.friction, max_frequency_hz);
    out.bands = k == 0 ? w.bands : IntersectBands(out.bands, w.bands);
    if (w.sign_change_hz && (!out.sign_change_hz || *w.sign_change_hz < *out.sign_change_hz))
      out.sign_change_hz = w.sign_change_hz;
  }
  if (out.sign_change_hz)
    for (const auto& band : out.bands)
      if (!band.clipped && band.high_hz <= *out.sign_change_hz) out.whip_hz = band.high_hz;
  // Rolling without slip, omega r_k = Omega C_k: the same omega at every
  // contact (equal r / C_r), contact 1's ratio.
  const double c = sites.front().contact.clearance, r = sites.front().radius;
  for (const auto& band : out.bands)
    out.band_rpm.emplace_back(RollingSpeedRpm(band.low_hz, c, r), RollingSpeedRpm(band.high_hz, c, r));
  if (out.whip_hz) out.onset_rpm = RollingSpeedRpm(*out.whip_hz, c, r);
  // mu_k* of each contact at evenly spaced frequencies (as EvaluateAnalytic's curve).
  for (size_t k = 0; k < sites.size(); ++k)
    for (int i = 1; i <= curve_points; ++i) {
      const double f = max_frequency_hz * i / curve_points;
      const Complex v = EffectiveReceptances(s, e, HzToRadS(f))[k];
      out.curve.push_back({k + 1, {f, v.real() != 0 ? -v.imag() / v.real() : NAN, v.real(), v.imag()}});
    }
  return out;
}

}  // namespace

std::vector<double> FamilySigns(const std::string& family, size_t contacts) {
  std::vector<double> s(contacts, 1.0);
  if (family == "anti_phase")
    for (size_t k = 1; k < contacts; k += 2) s[k] = -1.0;
  else if (family != "in_phase")
    throw std::invalid_argument("FamilySigns: in_phase or anti_phase, not " + family);
  return s;
}

std::vector<Complex> EffectiveReceptances(const ReceptanceMatrix& s, const std::vector<double>& e, double omega) {
  const Eigen::MatrixXcd m = s.Backward(omega);
  Eigen::VectorXcd ev(static_cast<Eigen::Index>(e.size()));
  for (size_t k = 0; k < e.size(); ++k) ev(static_cast<Eigen::Index>(k)) = e[k];
  const Eigen::VectorXcd f = m.fullPivLu().solve(ev);
  std::vector<Complex> out;
  for (size_t k = 0; k < e.size(); ++k) out.push_back(e[k] / f(static_cast<Eigen::Index>(k)));
  return out;
}

model::Model ModelAtContact(const model::Model& m, size_t c) {
  const std::vector<model::ContactSite> sites = model::ContactSites(m);
  const model::ContactSite& site = sites.at(c);
  model::Model out = m;
  out.more_contacts.clear();
  out.stator = site.stator;
  out.contact = site.contact;
  out.rotor.radius = site.radius;
  if (auto* beam = out.rotor.As<model::UniformBeamRotor>()) {
    beam->contact_location = site.location;
    beam->more_contact_locations.clear();
  }
  if (auto* fe = out.rotor.As<model::FiniteElementRotor>()) {
    fe->contact_location = site.location;
    fe->more_contact_locations.clear();
  }
  return out;
}

AnalyticCaseResult EvaluateSingleContact(const AnalyticConfig& config, const model::Model& m, const model::ModalRotor& rotor,
                                         size_t c) {
  return EvaluateAnalytic(config, ModelAtContact(m, c), model::AtContact(rotor, c));
}

ContactFamilies EvaluateContactFamilies(const AnalyticConfig& config, const model::Model& m, const model::ModalRotor& rotor) {
  const std::vector<model::ContactSite> sites = model::ContactSites(m);
  if (sites.size() != rotor.contacts())
    throw std::invalid_argument(fmt::format("EvaluateContactFamilies: {} contacts, the rotor's shapes at {}", sites.size(),
                                            rotor.contacts()));
  ContactFamilies out;
  out.contacts = sites.size();
  const double ratio = RadiusToClearance(sites.front());
  for (const auto& site : sites) out.ratio_spread = std::max(out.ratio_spread, std::abs(RadiusToClearance(site) / ratio - 1));
  out.simultaneous = out.ratio_spread <= kRatioTolerance;
  if (!out.simultaneous) out.reason = kUnequalRatio;
  // The sweep's end: the study's, else the highest of the contacts' own
  // (each 1.25 x its highest mode, stator and pinned frequency).
  double derived = 0;
  std::vector<model::Stator> stators;
  for (size_t c = 0; c < sites.size(); ++c) {
    stators.push_back(sites[c].stator);
    derived = std::max(derived, DerivedMaxFrequencyHz(model::AtContact(rotor, c), sites[c].stator));
  }
  const double max_hz = config.max_frequency_hz > 0 ? config.max_frequency_hz : derived;
  // Contact 1's spin per unit precession, kappa = C_1 / r_1: every contact's
  // when they roll at once (equal r / C_r).
  const ReceptanceMatrix s(rotor, stators, 1 / ratio);
  if (out.simultaneous)
    for (const char* name : {"in_phase", "anti_phase"})
      out.families.push_back(Simultaneous(name, s, sites, max_hz, config.curve_points));
  for (int i = 1; i <= config.curve_points; ++i) {
    const double f = max_hz * i / config.curve_points;
    const Eigen::MatrixXcd at = s.Backward(HzToRadS(f));
    for (Eigen::Index k = 0; k < at.rows(); ++k)
      for (Eigen::Index l = k; l < at.cols(); ++l)
        out.receptance.push_back({i, f, static_cast<size_t>(k) + 1, static_cast<size_t>(l) + 1, at(k, l)});
  }
  for (size_t c = 1; c < sites.size(); ++c) {
    const AnalyticCaseResult a = EvaluateSingleContact(config, m, rotor, c);
    ContactFamily f;
    f.name = fmt::format("single_{}", c + 1);
    f.max_frequency_hz = a.max_frequency_hz;
    f.bands = a.whirl.bands;
    f.band_rpm = a.band_rpm;
    f.whip_hz = a.whirl.whip_hz;
    f.onset_rpm = a.onset_rpm;
    f.sign_change_hz = a.whirl.sign_change_hz;
    for (const auto& p : a.curve) f.curve.push_back({c + 1, p});
    out.families.push_back(std::move(f));
  }
  return out;
}

}  // namespace studyrun::analytic
