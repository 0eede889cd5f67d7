// The shaft element against an established open code: ROSS (petrobras/ross,
// ross/shaft_element.py, ShaftElement, the Genta conical element that reduces
// to Nelson's for a cylinder). Its M, K and G are transcribed below for a
// cylindrical element (a1 = a2 = b1 = b2 = gamma = delta = 0) in ROSS's own
// layout: real coordinates, both planes, dofs (x, y, alpha, beta) per node,
// M q'' + Omega G q' + K q = 0. The same mesh assembled that way must give
// the frequencies of studyrun's one-plane complex model, at rest and spinning.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "engine/common/units.h"
#include "engine/model/fe_rotor.h"
#include "engine/model/shaft_element.h"
#include "engine/model/whirl_modes.h"

namespace studyrun::model {
namespace {

using Matrix12 = Eigen::Matrix<double, 12, 12>;

struct RossElement {
  Matrix12 m, k, g;
};

// ross ShaftElement.M(), .K(), .G() with a1 = a2 = b1 = b2 = gama = delta = 0.
RossElement Ross(double L, double od, double id, double rho, double E, double G_s, bool timoshenko) {
  const double A = kPi * (od * od - id * id) / 4, Ie = kPi * (std::pow(od, 4) - std::pow(id, 4)) / 64;
  double phi = 0;
  if (timoshenko) {
    const double nu = E / (2 * G_s) - 1, r = id / od, r2 = r * r, r12 = (1 + r2) * (1 + r2);
    const double kappa = 6 * r12 * ((1 + nu) / (r12 * (7 + 6 * nu) + r2 * (20 + 12 * nu)));  // cowper
    phi = 12 * E * Ie / (G_s * kappa * A * L * L);
  }
  const double m1 = 468 + 882 * phi + 420 * phi * phi, m2 = (66 + 115.5 * phi + 52.5 * phi * phi) * L;
  const double m3 = 162 + 378 * phi + 210 * phi * phi, m4 = (39 + 94.5 * phi + 52.5 * phi * phi) * L;
  const double m5 = (12 + 21 * phi + 10.5 * phi * phi) * L * L, m6 = (39 + 94.5 * phi + 52.5 * phi * phi) * L;
  const double m7 = (9 + 21 * phi + 10.5 * phi * phi) * L * L, m8 = m1, m9 = m2, m10 = m5;
  RossElement e;
  e.m << m1, 0, 0, 0, m2, 0, m3, 0, 0, 0, -m4, 0,  //
      0, m1, 0, -m2, 0, 0, 0, m3, 0, m4, 0, 0,      //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,           //
      0, -m2, 0, m5, 0, 0, 0, -m6, 0, -m7, 0, 0,    //
      m2, 0, 0, 0, m5, 0, m6, 0, 0, 0, -m7, 0,      //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,           //
      m3, 0, 0, 0, m6, 0, m8, 0, 0, 0, -m9, 0,      //
      0, m3, 0, -m6, 0, 0, 0, m8, 0, m9, 0, 0,      //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,           //
      0, m4, 0, -m7, 0, 0, 0, m9, 0, m10, 0, 0,     //
      -m4, 0, 0, 0, -m7, 0, -m9, 0, 0, 0, m10, 0,   //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  e.m *= rho * A * L / (1260 * (1 + phi) * (1 + phi));
  const double g1 = 252, g2 = (21 - 105 * phi) * L, g3 = (21 - 105 * phi) * L;
  const double g4 = (28 + 35 * phi + 70 * phi * phi) * L * L, g5 = (7 + 35 * phi - 35 * phi * phi) * L * L, g6 = g4;
  Matrix12 mr;
  mr << g1, 0, 0, 0, g2, 0, -g1, 0, 0, 0, g3, 0,  //
      0, g1, 0, -g2, 0, 0, 0, -g1, 0, -g3, 0, 0,   //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,          //
      0, -g2, 0, g4, 0, 0, 0, g2, 0, -g5, 0, 0,    //
      g2, 0, 0, 0, g4, 0, -g2, 0, 0, 0, -g5, 0,    //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,          //
      -g1, 0, 0, 0, -g2, 0, g1, 0, 0, 0, -g3, 0,   //
      0, -g1, 0, g2, 0, 0, 0, g1, 0, g3, 0, 0,     //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,          //
      0, -g3, 0, -g5, 0, 0, 0, g3, 0, g6, 0, 0,    //
      g3, 0, 0, 0, -g5, 0, -g3, 0, 0, 0, g6, 0,    //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  if (timoshenko) e.m += mr * rho * Ie / (210 * L * (1 + phi) * (1 + phi));
  e.g << 0, g1, 0, -g2, 0, 0, 0, -g1, 0, -g3, 0, 0,  //
      -g1, 0, 0, 0, -g2, 0, g1, 0, 0, 0, -g3, 0,      //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,             //
      g2, 0, 0, 0, g4, 0, -g2, 0, 0, 0, -g5, 0,       //
      0, g2, 0, -g4, 0, 0, 0, -g2, 0, g5, 0, 0,       //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,             //
      0, -g1, 0, g2, 0, 0, 0, g1, 0, g3, 0, 0,        //
      g1, 0, 0, 0, g2, 0, -g1, 0, 0, 0, g3, 0,        //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,             //
      g3, 0, 0, 0, -g5, 0, -g3, 0, 0, 0, g6, 0,       //
      0, g3, 0, g5, 0, 0, 0, -g3, 0, -g6, 0, 0,       //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  e.g *= rho * Ie * 2 / (210 * L * (1 + phi) * (1 + phi));
  const double k1 = 1260, k2 = 630 * L, k3 = 630 * L, k4 = (420 + 210 * phi + 105 * phi * phi) * L * L;
  const double k5 = (210 - 210 * phi - 105 * phi * phi) * L * L, k6 = k4, k7 = 12, k8 = 6 * L, k9 = 3 * L * L;
  Matrix12 K1, K2;
  K1 << k1, 0, 0, 0, k2, 0, -k1, 0, 0, 0, k3, 0,  //
      0, k1, 0, -k2, 0, 0, 0, -k1, 0, -k3, 0, 0,   //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,          //
      0, -k2, 0, k4, 0, 0, 0, k2, 0, k5, 0, 0,     //
      k2, 0, 0, 0, k4, 0, -k2, 0, 0, 0, k5, 0,     //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,          //
      -k1, 0, 0, 0, -k2, 0, k1, 0, 0, 0, -k3, 0,   //
      0, -k1, 0, k2, 0, 0, 0, k1, 0, k3, 0, 0,     //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,          //
      0, -k3, 0, k5, 0, 0, 0, k3, 0, k6, 0, 0,     //
      k3, 0, 0, 0, k5, 0, -k3, 0, 0, 0, k6, 0,     //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  K2 << k7, 0, 0, 0, k8, 0, -k7, 0, 0, 0, k8, 0,  //
      0, k7, 0, -k8, 0, 0, 0, -k7, 0, -k8, 0, 0,   //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,          //
      0, -k8, 0, k9, 0, 0, 0, k8, 0, k9, 0, 0,     //
      k8, 0, 0, 0, k9, 0, -k8, 0, 0, 0, k9, 0,     //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,          //
      -k7, 0, 0, 0, -k8, 0, k7, 0, 0, 0, -k8, 0,   //
      0, -k7, 0, k8, 0, 0, 0, k7, 0, k8, 0, 0,     //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,          //
      0, -k8, 0, k9, 0, 0, 0, k8, 0, k9, 0, 0,     //
      k8, 0, 0, 0, k9, 0, -k8, 0, 0, 0, k9, 0,     //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  e.k = E * std::pow(L, -3) / ((1 + phi) * (1 + phi)) * (K1 * Ie / 105 + K2 * Ie * phi);
  return e;
}

// All |Im s| > 0 of M q'' + Omega G q' + K q = 0 for a uniform shaft of n
// elements on two end bearings, assembled ROSS's way; ascending.
std::vector<double> RossFrequenciesHz(double length, double od, double rho, double E, double G_s, bool timoshenko, int n,
                                      double k_bearing, double spin) {
  const int dofs = 4 * (n + 1);
  const int lateral[8] = {0, 1, 3, 4, 6, 7, 9, 10};  // x, y, alpha, beta of both nodes
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(dofs, dofs), k = m, g = m;
  const RossElement e = Ross(length / n, od, 0, rho, E, G_s, timoshenko);
  for (int el = 0; el < n; ++el)
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        m(4 * el + i, 4 * el + j) += e.m(lateral[i], lateral[j]);
        k(4 * el + i, 4 * el + j) += e.k(lateral[i], lateral[j]);
        g(4 * el + i, 4 * el + j) += e.g(lateral[i], lateral[j]);
      }
  for (int node : {0, n})
    for (int axis : {0, 1}) k(4 * node + axis, 4 * node + axis) += k_bearing;
  // Balanced first-order form (the plain [0 I; -M^-1 K, -M^-1 Omega G] loses
  // ~1e-6 of the lowest frequencies to omega_max^2 / omega_1^2): with
  // M = L L^T, K~ = L^-1 K L^-T = V Lambda V^T, z = V^T L^T q, x = (Lambda^1/2 z, z'),
  // x' = [0 W; -W -Omega V^T L^-1 G L^-T V] x.
  const Eigen::MatrixXd l_inv = Eigen::MatrixXd(m.llt().matrixL()).inverse();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> modes(l_inv * k * l_inv.transpose());
  const Eigen::MatrixXd v = modes.eigenvectors();
  const Eigen::VectorXd w = modes.eigenvalues().cwiseSqrt();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * dofs, 2 * dofs);
  a.topRightCorner(dofs, dofs) = w.asDiagonal();
  a.bottomLeftCorner(dofs, dofs) = -Eigen::MatrixXd(w.asDiagonal());
  a.bottomRightCorner(dofs, dofs) = -spin * v.transpose() * l_inv * g * l_inv.transpose() * v;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(a, false);
  std::vector<double> out;
  for (Eigen::Index i = 0; i < 2 * dofs; ++i)
    if (solver.eigenvalues()(i).imag() > 0) out.push_back(solver.eigenvalues()(i).imag() / kTwoPi);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RossReference, PhiOfTheDocumentedSteelElement) {
  // ross ShaftElement docstring: material=steel (rho 7810, E 2.11e11,
  // G_s 8.12e10), L=0.5, idl=0.05, odl=0.1, Timoshenko: phi = 0.1571268472906404.
  EXPECT_NEAR(ShaftElement({0.5, 0.1, 0.05, 7810, 2.11e11, 8.12e10, true}).phi, 0.1571268472906404, 1e-15);
}

TEST(RossReference, FrequenciesOfTheSameMeshAgreeAtRestAndSpinning) {
  // A stubby steel shaft (strong shear, rotary inertia and gyroscopics).
  const double length = 1.5, od = 0.15, rho = 7810, E = 2.11e11, G_s = 8.12e10, k_bearing = 5e7;
  const int n = 12, kept = 10;
  for (bool timoshenko : {true, false}) {
    FiniteElementRotor fe;
    fe.beam = timoshenko ? BeamTheory::kTimoshenko : BeamTheory::kEulerBernoulli;
    fe.density = rho;
    fe.youngs_modulus = E;
    fe.shear_modulus = G_s;
    fe.sections = {{length, od, 0, n}};
    fe.bearings = {{0, k_bearing, 0}, {length, k_bearing, 0}};
    fe.modes = 2;
    fe.damping_ratio = {0};
    fe.gyroscopic = true;
    fe.contact_location = fe.imbalance_location = length;  // at a node: no extra node
    const ModalRotor full = ReduceFiniteElementRotor(fe, /*all_modes=*/true);
    for (double rpm : {0.0, 20000.0}) {
      const double spin = RpmToRadS(rpm);
      const auto ross = RossFrequenciesHz(length, od, rho, E, G_s, timoshenko, n, k_bearing, spin);
      std::vector<double> ours;
      for (const auto& mode : WhirlModes(full, spin, 2 * (n + 1))) ours.push_back(mode.frequency_hz);
      std::sort(ours.begin(), ours.end());
      ASSERT_GE(ours.size(), static_cast<size_t>(2 * kept));
      for (int i = 0; i < 2 * kept; ++i)
        EXPECT_NEAR(ours[static_cast<size_t>(i)] / ross[static_cast<size_t>(i)], 1, 1e-9)
            << (timoshenko ? "timoshenko" : "euler_bernoulli") << " at " << rpm << " rpm, frequency " << i;
    }
  }
}

}  // namespace
}  // namespace studyrun::model
