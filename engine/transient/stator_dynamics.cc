#include "engine/transient/stator_dynamics.h"

#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "engine/common/units.h"

namespace studyrun::transient {

using Form = model::StatorDescription::Form;

namespace {

// The stator's degrees of freedom, within the fixed-size state's room.
int CheckedDofs(size_t count, const char* what) {
  if (count > static_cast<size_t>(kMaxStatorDofs))
    throw std::invalid_argument(
        fmt::format("the transient keeps at most {} stator {}, the stator has {}", kMaxStatorDofs, what, count));
  return static_cast<int>(count);
}

}  // namespace

StatorDynamics::StatorDynamics(const model::Stator& s) : StatorDynamics(model::DescribeStator(s)) {}

StatorDynamics::StatorDynamics(const model::StatorDescription& d) {
  switch (d.form) {
    case Form::kSeriesSpring: return;  // no motion: k_s in series with the contact (ContactLaw)
    case Form::kMassless:  // Black's massless stator: RubSystem solves it with the contact
      dofs_ = 1;
      massless_ = true;
      stiffness_ = d.stiffness;
      damping_ = d.damping;
      return;
    case Form::kDynamic:
      dofs_ = CheckedDofs(d.masses.size(), d.dof_noun);
      for (int i = 0; i < dofs_; ++i) {
        mass_[i] = d.masses[static_cast<size_t>(i)];
        p_[i] = d.contact[static_cast<size_t>(i)];
      }
      // K and C tridiagonal: each spring on its dof's diagonal, and a spring
      // to the next dof on both diagonals and the off-diagonal between.
      for (const auto& spring : d.springs) {
        const int i = spring.from;
        k_diag_[i] += spring.stiffness;
        c_diag_[i] += spring.damping;
        if (spring.to == model::StatorSpring::kGround) continue;
        if (spring.to != i + 1) throw std::logic_error("StatorDynamics: a spring that skips a degree of freedom");
        k_diag_[i + 1] += spring.stiffness;
        c_diag_[i + 1] += spring.damping;
        k_off_[i] = -spring.stiffness;
        c_off_[i] = -spring.damping;
      }
      return;
  }
}

void StatorDynamics::Derivative(const double* y, Complex f, double massless_rate, double* dy) const {
  if (massless_) {
    dy[0] = massless_rate;
    dy[1] = dy[2] = dy[3] = 0;
    return;
  }
  const int n = dofs_;
  if (n == 1) {  // the point mass: m_s Z_s'' = f_s - c_s Z_s' - k_s Z_s
    const Complex z(y[0], y[1]), v(y[2], y[3]);
    const Complex a = (f - c_diag_[0] * v - k_diag_[0] * z) / mass_[0];
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = a.real();
    dy[3] = a.imag();
    return;
  }
  auto q = [&](int i) { return Complex(y[2 * i], y[2 * i + 1]); };
  auto v = [&](int i) { return Complex(y[2 * n + 2 * i], y[2 * n + 2 * i + 1]); };
  for (int i = 0; i < n; ++i) {
    Complex spring = k_diag_[i] * q(i) + c_diag_[i] * v(i);
    if (i > 0) spring += k_off_[i - 1] * q(i - 1) + c_off_[i - 1] * v(i - 1);
    if (i + 1 < n) spring += k_off_[i] * q(i + 1) + c_off_[i] * v(i + 1);
    const Complex a = (p_[i] * f - spring) / mass_[i];
    dy[2 * i] = y[2 * n + 2 * i];
    dy[2 * i + 1] = y[2 * n + 2 * i + 1];
    dy[2 * n + 2 * i] = a.real();
    dy[2 * n + 2 * i + 1] = a.imag();
  }
}

StatorDynamics::Complex StatorDynamics::Orbit(Complex f, double w, double* y) const {
  if (massless_) return f / Complex(stiffness_, w * damping_);  // (k_s + j w c_s) Z_s = f_s
  const int n = dofs_;
  if (n == 0) return 0;
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(n, n);
  Eigen::VectorXcd rhs(n);
  for (int i = 0; i < n; ++i) {
    a(i, i) = Complex(k_diag_[i] - w * w * mass_[i], w * c_diag_[i]);
    if (i + 1 < n) a(i, i + 1) = a(i + 1, i) = Complex(k_off_[i], w * c_off_[i]);
    rhs(i) = p_[i] * f;
  }
  const Eigen::VectorXcd q = a.partialPivLu().solve(rhs);
  for (int i = 0; i < n; ++i) {
    const Complex rate = Complex(0, w) * q(i);
    y[2 * i] = q(i).real();
    y[2 * i + 1] = q(i).imag();
    y[2 * n + 2 * i] = rate.real();
    y[2 * n + 2 * i + 1] = rate.imag();
  }
  return Position(y);
}

}  // namespace studyrun::transient
