#pragma once
// Shape-preserving piecewise cubic Hermite interpolation (PCHIP; Fritsch &
// Carlson 1980, with the slopes of Fritsch & Butland 1984 as SciPy's
// PchipInterpolator and so ROSS 3.0's bearing coefficients use them): no
// overshoot, monotone where the data are, exact for linear data.
#include <vector>

namespace studyrun::model {

/// The node slopes d_k of data y_k at strictly increasing x_k (two or more):
/// interior d_k the weighted harmonic mean of the neighbouring secants
/// (w1 = 2 h_k + h_{k-1}, w2 = h_k + 2 h_{k-1}), 0 where they differ in sign
/// or one vanishes; the ends by the three-point formula, set to 0 against the
/// first secant's sign and limited to 3 times it where the secants turn.
std::vector<double> PchipSlopes(const std::vector<double>& x, const std::vector<double>& y);

/// The interpolant at t in [x_0, x_{n-1}] (clamped to the range outside).
double PchipAt(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& slopes, double t);

}  // namespace studyrun::model
