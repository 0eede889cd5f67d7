#include "engine/model/band_matrix.h"

#include <algorithm>

namespace studyrun::model {

Eigen::VectorXd BandMatrix::Times(const Eigen::VectorXd& x) const {
  const int n = size();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    y(i) += band_(i, 0) * x(i);
    for (int d = 1; d <= std::min(i, kHalfBandwidth); ++d) {
      y(i) += band_(i, d) * x(i - d);
      y(i - d) += band_(i, d) * x(i);
    }
  }
  return y;
}

Eigen::MatrixXd BandMatrix::TimesColumns(const Eigen::MatrixXd& x) const {
  Eigen::MatrixXd y(x.rows(), x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c) y.col(c) = Times(Eigen::VectorXd(x.col(c)));
  return y;
}

Eigen::MatrixXd BandMatrix::Dense() const {
  const int n = size();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d <= std::min(i, kHalfBandwidth); ++d) a(i, i - d) = a(i - d, i) = band_(i, d);
  return a;
}

}  // namespace studyrun::model
