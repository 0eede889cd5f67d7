#pragma once
// The elliptical orbit of a station whirling at one frequency, from the
// phasors of its two directions: x(t) = Re(X e^{j w t}), y(t) = Re(Y e^{j w t}),
// w > 0. Split into circles: x + j y = Zf e^{j w t} + conj(Zb) e^{-j w t},
// Zf = (X + j Y) / 2, |Zb| = |X - j Y| / 2; the ellipse's semi-axes are
// |Zf| + |Zb| and ||Zf| - |Zb||, and it turns with the spin (forward, from x
// towards y) when |Zf| > |Zb|. Shared by the mode shapes and the unbalance
// response, for the one-plane model and the two-plane model alike.
#include <complex>

namespace studyrun::analytic {

using Complex = std::complex<double>;

enum class Whirl { kForward, kBackward, kMixed };

/// `forward`, `backward` or `mixed` (the SQL words).
const char* WhirlName(Whirl w);

struct PlanePhasors {
  Complex x, y;
};

/// One-plane (Z = x + j y) motion Z e^{s t}: the phasors against e^{j |Im s| t}.
/// Forward (Im s > 0): X = Z, Y = -j Z; backward: X = conj Z, Y = j conj Z.
PlanePhasors FromComplexPlane(Complex z, bool forward);

struct Orbit {
  double major = 0, minor = 0;  ///< semi-axes, >= 0
  double forward = 0, backward = 0;  ///< |Zf|, |Zb|
  /// +1 forward, -1 backward, 0 a straight line (to 1e-9 of the major axis).
  int Direction() const;
};

Orbit OrbitOf(const PlanePhasors& p);

/// A probe along the direction at angle_deg from x (towards y): its phasor
/// X cos(angle) + Y sin(angle).
Complex ProbeReading(const PlanePhasors& p, double angle_deg);

/// arg(z) in degrees, in (-180, 180].
double PhaseDeg(Complex z);

}  // namespace studyrun::analytic
