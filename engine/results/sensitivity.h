#pragma once
// Sobol sensitivity indices from a Saltelli design (sweep.sample with
// method: saltelli): with f_A, f_B the output at the rows of matrices A and B
// and f_ABi at A with column i taken from B,
//   first order  S_i  = mean((f_B - f0) (f_ABi - f_A)) / V    (Saltelli et al. 2010, centred by the mean f0)
//   total        ST_i = mean((f_A - f_ABi)^2) / (2 V)         (Jansen 1999)
// V the variance of f_A and f_B together. 95 % confidence intervals by
// bootstrap over the N base rows (a fixed seed: the same data give the same
// intervals). A row where any of its d + 2 outputs is missing (NaN) is left out.
#include <cstddef>
#include <vector>

namespace studyrun::results {

struct SensitivityIndex {
  double first = 0, first_low = 0, first_high = 0;
  double total = 0, total_low = 0, total_high = 0;
};

struct SensitivityResult {
  std::vector<SensitivityIndex> indices;  ///< one per input, in design order
  size_t rows = 0;                        ///< base rows used (N minus those with a missing output)
  double variance = 0;                    ///< V of the output
};

/// `outputs`: the N (d + 2) design points' output in design order (A, B,
/// AB_1 ... AB_d, N each). Throws std::invalid_argument when fewer than 2 rows
/// are complete or the output does not vary.
SensitivityResult SobolIndices(const std::vector<double>& outputs, size_t inputs, size_t bootstrap = 1000);

}  // namespace studyrun::results
