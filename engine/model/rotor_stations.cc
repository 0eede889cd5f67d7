#include "engine/model/rotor_stations.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/common/units.h"
#include "engine/model/fe_rotor.h"
#include "engine/model/model.h"

namespace studyrun::model {

namespace {

constexpr int kBeamStations = 21;  // a uniform beam's output stations: every L/20

}  // namespace

Eigen::RowVector4d HermiteShape(double xi, double l) {
  const double x2 = xi * xi, x3 = x2 * xi;
  return {1 - 3 * x2 + 2 * x3, l * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, l * (x3 - x2)};
}

Eigen::RowVectorXd FullModalModel::ShapeAt(std::optional<double> z) const {
  const auto n = static_cast<Eigen::Index>(modal.modes.size());
  if (!located) return station_shapes.row(0);
  if (!z) throw std::invalid_argument("a location is required on this rotor");
  const double tolerance = 1e-9 * length;
  if (!(*z >= -tolerance && *z <= length + tolerance))
    throw std::invalid_argument(fmt::format("location {:g} m is off the rotor (0 to {:g} m)", *z, length));
  const double at = std::clamp(*z, 0.0, length);
  if (!beam_wave_numbers.empty()) {
    Eigen::RowVectorXd row(n);
    for (Eigen::Index i = 0; i < n; ++i) row(i) = beam_amplitude * std::sin(beam_wave_numbers[static_cast<size_t>(i)] * at);
    return row;
  }
  // The element holding z (the last one for z = length).
  const auto upper = std::upper_bound(nodes.begin(), nodes.end(), at);
  const auto e = static_cast<size_t>(std::clamp<ptrdiff_t>(upper - nodes.begin() - 1, 0, static_cast<ptrdiff_t>(nodes.size()) - 2));
  const double l = nodes[e + 1] - nodes[e];
  const double xi = (at - nodes[e]) / l;
  if (std::abs(xi) <= 1e-12) return phi.row(static_cast<Eigen::Index>(2 * e));  // on a node: exactly its row
  if (std::abs(xi - 1) <= 1e-12) return phi.row(static_cast<Eigen::Index>(2 * e + 2));
  return HermiteShape(xi, l) * phi.middleRows(static_cast<Eigen::Index>(2 * e), 4);
}

FullModalModel MakeFullModalModel(const Rotor& rotor, int modes) {
  FullModalModel out;
  if (const FiniteElementRotor* fe = rotor.As<FiniteElementRotor>()) {
    FeModeShapes shapes;
    out.modal = ReduceFiniteElementRotor(*fe, /*all_modes=*/true, &shapes);
    out.nodes = shapes.fe.mesh.nodes;
    out.phi = std::move(shapes.phi);
    out.length = shapes.fe.mesh.length;
    out.station_z = out.nodes;
    out.station_shapes.resize(static_cast<Eigen::Index>(out.nodes.size()), out.phi.cols());
    for (size_t i = 0; i < out.nodes.size(); ++i) out.station_shapes.row(static_cast<Eigen::Index>(i)) = out.phi.row(static_cast<Eigen::Index>(2 * i));
    for (const auto& b : fe->bearings)
      out.supports.push_back({b.location, b.stiffness, b.damping, out.ShapeAt(b.location)});
    return out;
  }
  out.modal = MakeFullModalRotor(rotor, modes);
  if (const UniformBeamRotor* beam = rotor.As<UniformBeamRotor>()) {
    const auto& b = *beam;
    out.length = b.length;
    out.beam_amplitude = std::sqrt(2.0 / (b.density * SectionArea(b) * b.length));  // Eq. (20)
    for (size_t i = 1; i <= out.modal.modes.size(); ++i) out.beam_wave_numbers.push_back(static_cast<double>(i) * kPi / b.length);
    out.station_shapes.resize(kBeamStations, static_cast<Eigen::Index>(out.modal.modes.size()));
    for (int s = 0; s < kBeamStations; ++s) {
      out.station_z.push_back(b.length * s / (kBeamStations - 1));
      out.station_shapes.row(s) = out.ShapeAt(out.station_z.back());
    }
    return out;
  }
  // Jeffcott: one station, the disk; its support is the shaft's own spring and damper.
  out.located = false;
  out.station_z = {0.0};
  out.station_shapes = Eigen::MatrixXd::Constant(1, 1, out.modal.modes[0].shape_at_contact);
  const JeffcottRotor& j = *rotor.As<JeffcottRotor>();
  out.supports.push_back({0.0, j.stiffness, j.damping, out.station_shapes.row(0)});
  return out;
}

}  // namespace studyrun::model
