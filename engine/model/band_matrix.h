#pragma once
// A symmetric banded matrix of half-bandwidth 3, the shape of every assembled
// finite-element rotor matrix (a shaft element couples the two degrees of
// freedom of two neighbouring nodes). Each entry is stored once, in O(n).
#include <Eigen/Core>

namespace studyrun::model {

class BandMatrix {
 public:
  static constexpr int kHalfBandwidth = 3;

  explicit BandMatrix(int n = 0) : band_(Eigen::MatrixXd::Zero(n, kHalfBandwidth + 1)) {}

  int size() const { return static_cast<int>(band_.rows()); }
  /// Entry (i, j) for |i - j| <= 3 (the same storage as (j, i)).
  double& At(int i, int j) { return i >= j ? band_(i, i - j) : band_(j, j - i); }
  double operator()(int i, int j) const {
    const int d = i >= j ? i - j : j - i;
    if (d > kHalfBandwidth) return 0;
    return i >= j ? band_(i, d) : band_(j, d);
  }
  bool IsZero() const { return band_.isZero(0); }

  /// y = A x.
  Eigen::VectorXd Times(const Eigen::VectorXd& x) const;
  /// A X, column by column.
  Eigen::MatrixXd TimesColumns(const Eigen::MatrixXd& x) const;
  Eigen::MatrixXd Dense() const;

 private:
  Eigen::MatrixXd band_;  // band_(i, d) = A(i, i - d)
};

}  // namespace studyrun::model
