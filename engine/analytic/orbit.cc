#include "engine/analytic/orbit.h"

#include <cmath>

#include "engine/common/units.h"

namespace studyrun::analytic {

const char* WhirlName(Whirl w) {
  switch (w) {
    case Whirl::kForward: return "forward";
    case Whirl::kBackward: return "backward";
    default: return "mixed";
  }
}

PlanePhasors FromComplexPlane(Complex z, bool forward) {
  const Complex j(0, 1);
  if (forward) return {z, -j * z};
  return {std::conj(z), j * std::conj(z)};
}

int Orbit::Direction() const {
  if (std::abs(forward - backward) <= 1e-9 * major) return 0;
  return forward > backward ? 1 : -1;
}

Orbit OrbitOf(const PlanePhasors& p) {
  const Complex j(0, 1);
  Orbit o;
  o.forward = std::abs(p.x + j * p.y) / 2;
  o.backward = std::abs(p.x - j * p.y) / 2;
  o.major = o.forward + o.backward;
  o.minor = std::abs(o.forward - o.backward);
  return o;
}

Complex ProbeReading(const PlanePhasors& p, double angle_deg) {
  const double a = angle_deg * kPi / 180;
  return p.x * std::cos(a) + p.y * std::sin(a);
}

double PhaseDeg(Complex z) {
  const double d = std::arg(z) * 180 / kPi;
  return d <= -180 ? d + 360 : d;
}

}  // namespace studyrun::analytic
