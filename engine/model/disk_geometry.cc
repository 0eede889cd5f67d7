#include "engine/model/disk_geometry.h"

#include <fmt/format.h>

#include "engine/common/units.h"

namespace studyrun::model {

bool HasGeometry(const Disk& d) { return d.outer_diameter > 0 || d.width > 0; }

Disk WithInertiasFromGeometry(Disk d, double shaft_density) {
  if (!HasGeometry(d)) return d;
  const double rho = d.density > 0 ? d.density : shaft_density;
  const double o2 = d.outer_diameter * d.outer_diameter, i2 = d.inner_diameter * d.inner_diameter;
  d.mass = rho * kPi * d.width * (o2 - i2) / 4;
  d.polar_inertia = d.mass * (o2 + i2) / 8;
  d.diametral_inertia = d.polar_inertia / 2 + d.mass * d.width * d.width / 12;
  return d;
}

std::string CheckDiskForms(const Disk& d) {
  if (!HasGeometry(d)) return d.density > 0 ? "density applies to a disk given by its geometry (width, outer_diameter)" : "";
  if (d.mass != 0 || d.polar_inertia != 0 || d.diametral_inertia != 0)
    return "gives both its mass or inertias and its geometry (width, outer_diameter, inner_diameter): give one form";
  if (!(d.width > 0) || !(d.outer_diameter > d.inner_diameter))
    return fmt::format("geometry needs width > 0 and inner_diameter < outer_diameter, got width {:g}, diameters {:g} and {:g}",
                       d.width, d.inner_diameter, d.outer_diameter);
  return {};
}

}  // namespace studyrun::model
