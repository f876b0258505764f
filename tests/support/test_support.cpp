// tests/support/test_support.cpp — the non-template parts of the test helpers, compiled once
// (library wolfpack_test_support, linked by every test executable).
#include "support/eigen_string.hpp"
#include "support/jacobian_check.hpp"
#include "support/matrix_exp.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace wolfpack::test {

std::string formatMatrix(const Eigen::MatrixXd& m) {
  // One line, as Catch2 puts both sides of a comparison on it: a column vector as (a, b, c)^T,
  // anything else row by row, MATLAB-style [a, b; c, d].
  const bool column = m.cols() == 1 && m.rows() > 1;
  const Eigen::MatrixXd shown = column ? Eigen::MatrixXd(m.transpose()) : m;
  const Eigen::IOFormat fmt(Eigen::FullPrecision, Eigen::DontAlignCols, ", ", "; ", "", "", column ? "(" : "[",
                            column ? ")^T" : "]");
  std::ostringstream os;
  os << shown.format(fmt);
  return os.str();
}

Eigen::MatrixXd matrixExp(const Eigen::MatrixXd& A) {
  // Scaling and squaring: B = A / 2^s with ‖B‖∞ ≤ ½, its Taylor series to 25 terms (remainder below
  // 1e-30), then s squarings. Plain products, so no MatrixFunctions module (14 s of this TU's compile
  // under the sanitizers) for an oracle the laws test compares at 1e-12.
  const double norm = A.cwiseAbs().rowwise().sum().maxCoeff();
  int s = 0;
  while (norm > 0.5 * std::ldexp(1.0, s) && s < 1024) ++s;
  const Eigen::MatrixXd B = A / std::ldexp(1.0, s);
  Eigen::MatrixXd term = Eigen::MatrixXd::Identity(A.rows(), A.cols());
  Eigen::MatrixXd sum = term;
  for (int k = 1; k <= 25; ++k) {
    term = (term * B) / k;
    sum += term;
  }
  for (int i = 0; i < s; ++i) sum = (sum * sum).eval();
  return sum;
}

namespace detail {
JacobianComparison compareJacobiansDense(const Eigen::MatrixXd& a, const Eigen::MatrixXd& r, double tol,
                                         const char* reference_name) {
  JacobianComparison c;
  c.max_error = a.size() ? (a - r).cwiseAbs().maxCoeff() : 0.0;
  c.bound = tol * std::max(1.0, r.size() ? r.cwiseAbs().maxCoeff() : 0.0);
  c.ok = c.max_error <= c.bound;  // false for NaN
  const Eigen::IOFormat fmt(Eigen::StreamPrecision, 0, "  ", "\n", "    [", "]");
  std::ostringstream os;
  os.precision(10);
  os << "max |analytic - " << reference_name << "| = " << c.max_error << " (bound " << c.bound << ")\n"
     << "analytic:\n"
     << a.format(fmt) << "\n"
     << reference_name << ":\n"
     << r.format(fmt) << "\n"
     << "analytic - " << reference_name << ":\n"
     << (a - r).format(fmt);
  c.report = os.str();
  return c;
}
}  // namespace detail

}  // namespace wolfpack::test
