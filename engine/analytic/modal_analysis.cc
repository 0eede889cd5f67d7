#include "engine/analytic/modal_analysis.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "engine/common/units.h"
#include "engine/model/bearing_coefficients.h"
#include "engine/model/fe_rotor.h"
#include "engine/model/rotor_stations.h"
#include "engine/model/two_plane.h"

namespace studyrun::analytic {

namespace {

using model::WhirlEigenpair;

// The phasors of every station of one mode.
std::vector<PlanePhasors> StationPhasors(const model::FullModalModel& full, const WhirlEigenpair& p) {
  const Eigen::VectorXcd z = full.station_shapes.cast<Complex>() * p.eta;
  std::vector<PlanePhasors> out;
  for (Eigen::Index i = 0; i < z.size(); ++i) out.push_back(FromComplexPlane(z(i), p.s.imag() > 0));
  return out;
}

// The whirl direction from the orbits: every station that moves (more than
// 1e-6 of the largest orbit) and does not move along a line votes.
Whirl WhirlOf(const std::vector<PlanePhasors>& stations, bool eigen_forward) {
  double largest = 0;
  std::vector<Orbit> orbits;
  for (const auto& s : stations) {
    orbits.push_back(OrbitOf(s));
    largest = std::max(largest, orbits.back().major);
  }
  bool any_forward = false, any_backward = false;
  for (const auto& o : orbits) {
    if (o.major <= 1e-6 * largest) continue;
    const int d = o.Direction();
    any_forward |= d > 0;
    any_backward |= d < 0;
  }
  if (any_forward && any_backward) return Whirl::kMixed;
  if (any_forward) return Whirl::kForward;
  if (any_backward) return Whirl::kBackward;
  return eigen_forward ? Whirl::kForward : Whirl::kBackward;
}

void AppendShape(const std::vector<double>& station_z, const std::vector<PlanePhasors>& stations, double rpm, Whirl whirl,
                 int k, std::vector<ModeShapePoint>& out) {
  // Normalise: the largest amplitude 1, its phase 0.
  double largest = 0;
  Complex reference = 1;
  for (const auto& s : stations)
    for (Complex c : {s.x, s.y})
      if (std::abs(c) > largest) {
        largest = std::abs(c);
        reference = c;
      }
  const Complex scale = largest > 0 ? std::conj(reference) / (largest * largest) : Complex(1);
  for (size_t i = 0; i < stations.size(); ++i) {
    const Complex x = stations[i].x * scale, y = stations[i].y * scale;
    out.push_back({rpm, whirl, k, static_cast<int>(i), station_z[i], std::abs(x), PhaseDeg(x), std::abs(y), PhaseDeg(y)});
  }
}

// The k-th forward mode's frequency minus the running speed [Hz] (nullopt: no such mode there).
std::optional<double> CrossingGap(const model::FullModalModel& full, int k, int count, double rpm, const ModalConfig& c,
                                  double* zeta = nullptr) {
  const auto solved = model::SolveWhirlModes(full.modal, RpmToRadS(rpm), count, false, c.solver);
  if (solved.forward.size() < static_cast<size_t>(k)) return std::nullopt;
  const WhirlEigenpair& p = solved.forward[static_cast<size_t>(k - 1)];
  if (zeta) *zeta = p.DampingRatio();
  return p.FrequencyHz() - rpm / 60;
}

// A mode's frequency minus the running speed [Hz] at a speed [rpm], and its
// damping ratio there (nullopt: no such mode there).
using GapAt = std::function<std::optional<double>(double rpm, double* zeta)>;

// Refines a bracketed crossing of the 1x line (Illinois false position on the
// gap, to 1e-10 of the speed).
std::optional<CriticalSpeed> Refine(const GapAt& gap, int k, Whirl whirl, double a, double ga, double b, double gb) {
  int side = 0;
  double x = b;
  for (int iteration = 0; iteration < 100 && std::abs(b - a) > 1e-10 * std::max(1.0, std::abs(b)); ++iteration) {
    x = (a * gb - b * ga) / (gb - ga);
    const auto gx = gap(x, nullptr);
    if (!gx) return std::nullopt;
    if (*gx == 0) break;
    if ((*gx > 0) == (ga > 0)) {
      a = x, ga = *gx;
      if (side == -1) gb /= 2;
      side = -1;
    } else {
      b = x, gb = *gx;
      if (side == 1) ga /= 2;
      side = 1;
    }
  }
  double zeta = 0;
  if (!gap(x, &zeta)) return std::nullopt;
  return CriticalSpeed{k, whirl, x, zeta};
}

// The crossings of the 1x line by the k-th mode of each whirl word, from its
// gap at the grid's speeds (`gaps`: speed ascending, the gap of k = 1, 2, ...
// at each) refined between the speeds that bracket a sign change; a crossing
// exactly on a grid speed is that speed. `gap_of(k)` evaluates the gap
// anywhere. A gap that changes sign because the k-th mode of a word changed
// (a mode turning mixed) is no crossing: a refined point must close the gap.
void Crossings(const std::vector<std::pair<double, std::vector<double>>>& gaps, int count, Whirl whirl,
               const std::function<GapAt(int)>& gap_of, bool check_closed, std::vector<CriticalSpeed>& out) {
  for (int k = 1; k <= count; ++k) {
    const GapAt gap = gap_of(k);
    const auto kk = static_cast<size_t>(k - 1);
    for (size_t i = 1; i < gaps.size(); ++i) {
      const auto& [a, ga] = gaps[i - 1];
      const auto& [b, gb] = gaps[i];
      if (ga.size() <= kk || gb.size() <= kk) continue;
      if (ga[kk] == 0) {  // on a grid speed exactly
        double zeta = 0;
        if (gap(a, &zeta)) out.push_back({k, whirl, a, zeta});
        continue;
      }
      if ((ga[kk] > 0) == (gb[kk] > 0) || gb[kk] == 0) continue;
      if (auto c = Refine(gap, k, whirl, a, ga[kk], b, gb[kk])) {
        const auto closed = gap(c->speed_rpm, nullptr);
        if (!check_closed || (closed && std::abs(*closed) <= 1e-6 * std::max(1.0, c->speed_rpm / 60))) out.push_back(*c);
      }
    }
    if (!gaps.empty()) {  // a crossing exactly at the highest speed
      const auto& [b, gb] = gaps.back();
      double zeta = 0;
      if (gb.size() > kk && gb[kk] == 0 && gap(b, &zeta)) out.push_back({k, whirl, b, zeta});
    }
  }
}

// A rotor on anisotropic or cross-coupled supports (or pedestals): the
// two-plane model's modes at each speed, their whirl read from the nodes'
// orbits (two_plane.h), their shapes at the mesh's nodes, and the speeds where
// the k-th mode of each whirl word crosses 1x: on anisotropic supports a
// backward mode's crossing is a critical speed too, since the unbalance's
// force, circular, drives the elliptical backward component of the motion.
// k counts within each whirl word, as for the one-plane model.
ModalResult TwoPlaneModal(const ModalConfig& config, const model::FiniteElementRotor& fe, const std::atomic<bool>* stop) {
  const model::TwoPlaneRotor rotor(fe);
  const std::vector<double> nodes = model::BuildMesh(fe).nodes;
  auto word = [](model::Whirl w) {
    return w == model::Whirl::kForward ? Whirl::kForward : w == model::Whirl::kBackward ? Whirl::kBackward : Whirl::kMixed;
  };
  ModalResult out;
  std::vector<std::pair<double, std::vector<double>>> gaps[3];  // per whirl word
  for (double rpm : config.speeds_rpm) {
    if (stop && stop->load(std::memory_order_relaxed)) {
      out.interrupted = true;
      return out;
    }
    int k[3] = {0, 0, 0};
    std::vector<double> gap[3];
    for (const auto& mode : rotor.WhirlModes(RpmToRadS(rpm), config.modes, config.shapes)) {
      WhirlModePoint p;
      p.speed_rpm = rpm;
      p.whirl = word(mode.whirl);
      p.forward = p.whirl != Whirl::kBackward;
      p.k = ++k[static_cast<int>(p.whirl)];
      p.frequency_hz = mode.frequency_hz;
      p.damping_ratio = mode.damping_ratio;
      p.log_decrement = mode.log_decrement;
      out.modes.push_back(p);
      gap[static_cast<int>(p.whirl)].push_back(mode.frequency_hz - rpm / 60);
      if (!config.shapes) continue;
      std::vector<PlanePhasors> stations;
      for (Eigen::Index i = 0; i < mode.x.size(); ++i) stations.push_back({mode.x(i), mode.y(i)});
      AppendShape(nodes, stations, rpm, p.whirl, p.k, out.shapes);
    }
    for (int w = 0; w < 3; ++w) gaps[w].emplace_back(rpm, std::move(gap[w]));
  }
  for (int w = 0; w < 3; ++w) {
    std::sort(gaps[w].begin(), gaps[w].end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    const Whirl whirl = static_cast<Whirl>(w);
    Crossings(gaps[w], config.modes, whirl,
              [&](int k) -> GapAt {
                return [&, k, whirl](double rpm, double* zeta) -> std::optional<double> {
                  int seen = 0;
                  for (const auto& mode : rotor.WhirlModes(RpmToRadS(rpm), config.modes))
                    if (word(mode.whirl) == whirl && ++seen == k) {
                      if (zeta) *zeta = mode.damping_ratio;
                      return mode.frequency_hz - rpm / 60;
                    }
                  return std::nullopt;
                };
              },
              /*check_closed=*/true, out.critical_speeds);
  }
  std::sort(out.critical_speeds.begin(), out.critical_speeds.end(), [](const CriticalSpeed& x, const CriticalSpeed& y) {
    return x.k != y.k ? x.k < y.k : x.whirl != y.whirl ? x.whirl < y.whirl : x.speed_rpm < y.speed_rpm;
  });
  return out;
}

}  // namespace

double LogDecrement(double zeta) { return kTwoPi * zeta / std::sqrt(1 - zeta * zeta); }

ModalResult EvaluateModal(const ModalConfig& given, const model::Model& m, const std::atomic<bool>* stop) {
  if (const auto* fe = m.rotor.As<model::FiniteElementRotor>(); fe && !model::HasIsotropicSupports(*fe))
    return TwoPlaneModal(given, *fe, stop);
  const model::FullModalModel full = model::MakeFullModalModel(m.rotor, given.modes);
  // Once the iteration has had to hand a speed to the dense solve (too many
  // modes asked for it to pay), the dense solve takes the case's other speeds
  // at once: the speeds are visited in the order given, so this does not
  // depend on threads, and the two agree to ~1e-13 anyway.
  ModalConfig config = given;
  ModalResult out;
  // The k-th forward mode's gap to 1x at each speed, for the crossings.
  std::vector<std::pair<double, std::vector<double>>> gaps;
  // The one-plane model's mode Z e^{s t} draws a circle at every station,
  // turning with the sign of Im s: its orbit's direction is that sign, so the
  // vectors (and the orbits read from them) are needed only for the shapes.
  // A two-plane model reads every mode's direction from its orbits (mixed
  // where stations disagree), as WhirlOf does.
  const bool vectors = config.shapes;
  for (double rpm : config.speeds_rpm) {
    if (stop && stop->load(std::memory_order_relaxed)) {
      out.interrupted = true;
      return out;
    }
    const auto solved = model::SolveWhirlModes(full.modal, RpmToRadS(rpm), config.modes, vectors, config.solver);
    if (!solved.iterative) config.solver = model::WhirlSolver::kDense;
    std::vector<double> gap;
    int rank[3] = {0, 0, 0};  // k counts within each whirl word
    for (const auto* side : {&solved.forward, &solved.backward}) {
      for (const auto& p : *side) {
        const auto stations = vectors ? StationPhasors(full, p) : std::vector<PlanePhasors>{};
        const Whirl whirl = WhirlOf(stations, p.s.imag() > 0);
        const int k = ++rank[static_cast<int>(whirl)];
        const double zeta = p.DampingRatio();
        // delta = -Re s T_d with T_d = 2 pi / |Im s|: the closed form without 1 - zeta^2's cancellation.
        out.modes.push_back({rpm, p.s.imag() > 0, whirl, k, p.FrequencyHz(), zeta, -kTwoPi * p.s.real() / std::abs(p.s.imag())});
        if (config.shapes) AppendShape(full.station_z, stations, rpm, whirl, k, out.shapes);
        if (side == &solved.forward) gap.push_back(p.FrequencyHz() - rpm / 60);
      }
    }
    gaps.emplace_back(rpm, std::move(gap));
  }
  std::sort(gaps.begin(), gaps.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  Crossings(gaps, config.modes, Whirl::kForward,
            [&](int k) -> GapAt {
              return [&, k](double rpm, double* zeta) { return CrossingGap(full, k, config.modes, rpm, config, zeta); };
            },
            /*check_closed=*/false, out.critical_speeds);
  std::sort(out.critical_speeds.begin(), out.critical_speeds.end(),
            [](const CriticalSpeed& x, const CriticalSpeed& y) { return x.k != y.k ? x.k < y.k : x.speed_rpm < y.speed_rpm; });
  return out;
}

}  // namespace studyrun::analytic
