#include "engine/model/shaft_element.h"

#include <cmath>

#include "engine/common/units.h"

namespace studyrun::model {

double CowperShearCoefficient(double nu, double m) {
  const double s = (1 + m * m) * (1 + m * m);
  return 6 * (1 + nu) * s / ((7 + 6 * nu) * s + (20 + 12 * nu) * m * m);
}

ShaftElementMatrices ShaftElement(const ShaftElementInput& in) {
  const double l = in.length;
  const double d2 = in.diameter * in.diameter, di2 = in.inner_diameter * in.inner_diameter;
  const double area = kPi / 4 * (d2 - di2);
  const double inertia = kPi / 64 * (d2 * d2 - di2 * di2);
  ShaftElementMatrices out;
  double phi = 0;
  if (in.timoshenko) {
    const double nu = in.youngs_modulus / (2 * in.shear_modulus) - 1;
    const double kappa = CowperShearCoefficient(nu, in.inner_diameter / in.diameter);
    phi = 12 * in.youngs_modulus * inertia / (kappa * in.shear_modulus * area * l * l);
  }
  out.phi = phi;
  const double p1 = 1 + phi, p2 = p1 * p1;

  // Stiffness (Friswell Eq. 5.55 with phi; phi = 0 gives the Euler-Bernoulli matrix).
  const double k = in.youngs_modulus * inertia / (p1 * l * l * l);
  out.stiffness << 12, 6 * l, -12, 6 * l,                                    //
      6 * l, (4 + phi) * l * l, -6 * l, (2 - phi) * l * l,                  //
      -12, -6 * l, 12, -6 * l,                                               //
      6 * l, (2 - phi) * l * l, -6 * l, (4 + phi) * l * l;
  out.stiffness *= k;

  // Translational mass (consistent, with shear).
  const double m1 = 312 + 588 * phi + 280 * phi * phi, m2 = (44 + 77 * phi + 35 * phi * phi) * l;
  const double m3 = 108 + 252 * phi + 140 * phi * phi, m4 = -(26 + 63 * phi + 35 * phi * phi) * l;
  const double m5 = (8 + 14 * phi + 7 * phi * phi) * l * l, m6 = -(6 + 14 * phi + 7 * phi * phi) * l * l;
  ElementMatrix translational;
  translational << m1, m2, m3, m4,  //
      m2, m5, -m4, m6,              //
      m3, -m4, m1, -m2,             //
      m4, m6, -m2, m5;
  translational *= in.density * area * l / (840 * p2);

  // Rotary inertia pattern; the gyroscopic matrix is the same pattern with the
  // polar inertia rho I_p = 2 rho I.
  const double m7 = 36, m8 = (3 - 15 * phi) * l, m9 = (4 + 5 * phi + 10 * phi * phi) * l * l;
  const double m10 = (-1 - 5 * phi + 5 * phi * phi) * l * l;
  ElementMatrix rotary;
  rotary << m7, m8, -m7, m8,  //
      m8, m9, -m8, m10,       //
      -m7, -m8, m7, -m8,      //
      m8, m10, -m8, m9;
  rotary *= in.density * inertia / (30 * l * p2);

  out.mass = in.timoshenko ? ElementMatrix(translational + rotary) : translational;
  out.gyroscopic = 2 * rotary;
  return out;
}

}  // namespace studyrun::model
