#pragma once
// Rigid disks given by their geometry (model.h, Disk): a solid of
// revolution of width w between diameters d_i and d_o, as ROSS's
// DiskElement.from_geometry: m = rho pi w (d_o^2 - d_i^2) / 4,
// I_p = m (d_o^2 + d_i^2) / 8, I_d = I_p / 2 + m w^2 / 12.
#include <string>

#include "engine/model/model.h"

namespace studyrun::model {

/// A disk that gives its geometry (outer_diameter > 0).
bool HasGeometry(const Disk& d);

/// Its mass and inertias from its geometry, of density `density` (the
/// disk's own when > 0, else the shaft's `shaft_density`).
Disk WithInertiasFromGeometry(Disk d, double shaft_density);

/// "" when the record gives its mass and inertias or its geometry (width >
/// 0, inner_diameter < outer_diameter), not both, else the rule it breaks.
std::string CheckDiskForms(const Disk& d);

}  // namespace studyrun::model
