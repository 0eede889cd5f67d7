#include "engine/analytic/unbalance_response.h"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include <Eigen/LU>
#include <fmt/format.h>

#include "engine/analytic/orbit.h"
#include "engine/common/units.h"
#include "engine/model/bearing_coefficients.h"
#include "engine/model/rotor_stations.h"
#include "engine/model/two_plane.h"

namespace studyrun::analytic {

namespace {

Eigen::RowVectorXd ShapeOrRefuse(const model::FullModalModel& full, std::optional<double> z, const std::string& what) {
  if (!full.located && z) throw std::invalid_argument(what + ": a Jeffcott rotor is one point: give no location");
  try {
    return full.ShapeAt(z);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
}

// Where a beam's or finite-element rotor's unbalance and probe sit when the
// study does not say: the rotor's own imbalance location (rotor.imbalance_location,
// itself the contact's by default) and its contact location. A Jeffcott rotor
// is one point: none.
std::optional<double> RotorsOwnLocation(const model::Rotor& r, bool probe) {
  return std::visit(
      [&](const auto& kind) -> std::optional<double> {
        using Kind = std::decay_t<decltype(kind)>;
        if constexpr (std::is_same_v<Kind, model::JeffcottRotor>)
          return std::nullopt;
        else
          return probe ? kind.contact_location : kind.imbalance_location;
      },
      r.kind);
}

}  // namespace

namespace {
// Reciprocal condition of the dynamic stiffness below which a speed is taken
// as an undamped resonance (a light damping ratio zeta gives about 2 zeta).
constexpr double kSingular = 1e-12;

// A finite-element rotor on anisotropic, cross-coupled or tabulated supports,
// or on pedestals: the two-plane model (two_plane.h) on the same modal basis,
// each plane its own coordinates. The unbalance's force rotates with the
// shaft, F = U w^2 (cos(w t + phi), sin(w t + phi)): phasors X = U w^2 e^{j phi},
// Y = -j X. The response's orbits are ellipses.
UnbalanceResult TwoPlaneUnbalance(const UnbalanceConfig& config, const model::Model& m,
                                  const std::vector<Eigen::RowVectorXd>& probes, const Eigen::VectorXcd& force) {
  const auto& fe = *m.rotor.As<model::FiniteElementRotor>();
  const model::TwoPlaneRotor rotor(fe);
  const Eigen::Index n = force.size();
  const Complex j(0, 1);
  UnbalanceResult out;
  Eigen::VectorXcd planes(2 * n);
  for (double rpm : config.speeds_rpm) {
    const double w = RpmToRadS(rpm);
    planes << force * (w * w), -j * force * (w * w);
    const Eigen::VectorXcd q = rotor.SynchronousResponse(w, planes);
    for (size_t p = 0; p < probes.size(); ++p) {
      const Eigen::RowVectorXcd row = probes[p].cast<Complex>();
      const PlanePhasors phasors{(row * q.head(n)).value(), (row * q.segment(n, n)).value()};
      const Complex reading = ProbeReading(phasors, config.probes[p].angle_deg);
      const Orbit orbit = OrbitOf(phasors);
      out.response.push_back({rpm, static_cast<int>(p + 1), std::abs(reading), PhaseDeg(reading), orbit.major, orbit.minor});
    }
    for (size_t b = 0; b < fe.bearings.size(); ++b) {
      const auto [fx, fy] = rotor.BearingLoad(q, b, w);
      const PlanePhasors phasors{fx, fy};
      const Orbit orbit = OrbitOf(phasors);
      out.bearing_loads.push_back({rpm, static_cast<int>(b + 1), fe.bearings[b].location, orbit.major, orbit.minor,
                                   std::abs(fx), PhaseDeg(fx), std::abs(fy), PhaseDeg(fy)});
    }
  }
  return out;
}

}  // namespace

UnbalanceResult EvaluateUnbalance(const UnbalanceConfig& config, const model::Model& m) {
  const model::FullModalModel full = model::MakeFullModalModel(m.rotor, 1);
  const auto n = static_cast<Eigen::Index>(full.modal.modes.size());
  const Complex j(0, 1);
  // The modal force per Omega^2: sum_u S(z_u)^T U_u e^{j phi_u}.
  Eigen::VectorXcd force = Eigen::VectorXcd::Zero(n);
  for (size_t u = 0; u < config.unbalances.size(); ++u) {
    const auto& mass = config.unbalances[u];
    const Eigen::RowVectorXd s = ShapeOrRefuse(full, mass.location ? mass.location : RotorsOwnLocation(m.rotor, false), fmt::format("analyses.unbalance.unbalances[{}].location", u));
    force += s.transpose().cast<Complex>() * (mass.magnitude * std::polar(1.0, mass.phase_deg * kPi / 180));
  }
  std::vector<Eigen::RowVectorXd> probes;
  for (size_t p = 0; p < config.probes.size(); ++p)
    probes.push_back(ShapeOrRefuse(full, config.probes[p].location ? config.probes[p].location : RotorsOwnLocation(m.rotor, true), fmt::format("analyses.unbalance.probes[{}].location", p)));
  if (const auto* fe = m.rotor.As<model::FiniteElementRotor>(); fe && (config.two_plane || !model::HasIsotropicSupports(*fe)))
    return TwoPlaneUnbalance(config, m, probes, force);
  UnbalanceResult out;
  Eigen::MatrixXcd a(n, n);
  for (double rpm : config.speeds_rpm) {
    const double w = RpmToRadS(rpm);
    for (Eigen::Index r = 0; r < n; ++r)
      for (Eigen::Index c = 0; c < n; ++c) {
        const auto ur = static_cast<size_t>(r), uc = static_cast<size_t>(c);
        a(r, c) = j * w * full.modal.Damping(ur, uc) + w * w * full.modal.Gyroscopic(ur, uc);
      }
    for (Eigen::Index r = 0; r < n; ++r) {
      const double wn = full.modal.modes[static_cast<size_t>(r)].natural_frequency;
      a(r, r) += wn * wn - w * w;
    }
    // (Lambda - W^2 I + jW (D - jW G)) H = F W^2: singular at an undamped
    // resonance, where the steady response is unbounded; said, not stored as a number.
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu = a.partialPivLu();
    const Eigen::VectorXcd h = lu.solve(force * (w * w));
    if (!(lu.rcond() > kSingular) || !h.allFinite())
      throw std::runtime_error(fmt::format(
          "analyses.unbalance: at {:g} rpm the steady response is unbounded or not a number (an undamped resonance, "
          "or a speed or unbalance out of range): add damping to the rotor or its bearings, or leave that speed out",
          rpm));
    for (size_t p = 0; p < probes.size(); ++p) {
      const Complex z = probes[p].cast<Complex>() * h;
      const PlanePhasors phasors = FromComplexPlane(z, true);
      const Complex reading = ProbeReading(phasors, config.probes[p].angle_deg);
      const Orbit orbit = OrbitOf(phasors);
      out.response.push_back({rpm, static_cast<int>(p + 1), std::abs(reading), PhaseDeg(reading), orbit.major, orbit.minor});
    }
    for (size_t b = 0; b < full.supports.size(); ++b) {
      const auto& s = full.supports[b];
      const Complex load = Complex(s.stiffness, w * s.damping) * Complex(s.shape.cast<Complex>() * h);
      const PlanePhasors phasors = FromComplexPlane(load, true);
      const Orbit orbit = OrbitOf(phasors);
      out.bearing_loads.push_back({rpm, static_cast<int>(b + 1), s.z, orbit.major, orbit.minor, std::abs(phasors.x),
                                   PhaseDeg(phasors.x), std::abs(phasors.y), PhaseDeg(phasors.y)});
    }
  }
  return out;
}

}  // namespace studyrun::analytic
