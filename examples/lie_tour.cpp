// lie_tour — a short walk through wolfpack's Lie groups: SO3, SE3 and SE2, their operations, their
// Jacobians (right convention: X ⊕ τ = X·Exp(τ)), and a numeric check of one Jacobian.
//
//   ./lie_tour          (no arguments)
#include <wolfpack/lie/lie.hpp>
#include <wolfpack/lie/lie_io.hpp>

#include <Eigen/Core>

#include <cmath>
#include <iostream>

namespace lie = wolfpack::lie;

namespace {

const Eigen::IOFormat kRow(4, 0, ", ", ", ", "", "", "[", "]");
const Eigen::IOFormat kMatrix(4, 0, "  ", "\n", "      [", "]");

void title(const char* t) { std::cout << "\n== " << t << " ==\n"; }

template <class M>
void show(const char* name, const M& m) {
  if (m.cols() == 1) {
    std::cout << "  " << name << " = " << m.transpose().format(kRow) << "\n";
  } else {
    std::cout << "  " << name << " =\n" << m.format(kMatrix) << "\n";
  }
}

}  // namespace

int main() {
  std::cout.setf(std::ios::fixed);
  std::cout.precision(4);

  // ---------------------------------------------------------------------------------------------
  title("SO3: rotations");
  const Eigen::Vector3d w(0.1, -0.2, 0.6);  // a rotation vector (rad)
  Eigen::Matrix3d J_R_w;
  const lie::SO3d R = lie::SO3d::exp(w, &J_R_w);  // J_R_w = Jr(w)
  std::cout << "  R = Exp(w) = " << R << "\n";
  show("Log(R)", R.log());
  show("J_R_w = Jr(w)", J_R_w);

  const Eigen::Vector3d p_b(1.0, 0.0, 0.0);
  Eigen::Matrix3d J_p_R, J_p_pb;
  const Eigen::Vector3d p_w = R.act(p_b, &J_p_R, &J_p_pb);  // p_w = R · p_b
  show("p_w = R·p_b", p_w);
  show("J_p_R = -R [p_b]x", J_p_R);

  // ---------------------------------------------------------------------------------------------
  title("SE3: poses (translation, quaternion); tangent (rho, theta)");
  const lie::SE3d T_w_a(Eigen::Vector3d(1, 2, 0), lie::SO3d::exp(Eigen::Vector3d(0, 0, 0.5)));
  const lie::SE3d T_w_b(Eigen::Vector3d(1.5, 2.2, 0.1), lie::SO3d::exp(Eigen::Vector3d(0.05, 0, 0.7)));
  std::cout << "  T_w_a = " << T_w_a << "\n  T_w_b = " << T_w_b << "\n";

  Eigen::Matrix<double, 6, 6> J_ab_a, J_ab_b;
  const lie::SE3d T_a_b = T_w_a.between(T_w_b, &J_ab_a, &J_ab_b);  // T_w_a⁻¹ · T_w_b
  std::cout << "  T_a_b = T_w_a^-1 T_w_b = " << T_a_b << "\n";
  show("J_ab_a", J_ab_a);

  Eigen::Matrix<double, 6, 6> J_d_b, J_d_a;
  const Eigen::Matrix<double, 6, 1> d = T_w_b.minus(T_w_a, &J_d_b, &J_d_a);  // T_w_b ⊖ T_w_a
  show("d = T_w_b (-) T_w_a", d);
  show("J_d_b = Jr^-1(d)", J_d_b);
  std::cout << "  T_w_a (+) d == T_w_b ? " << (T_w_a.plus(d).isApprox(T_w_b, 1e-12) ? "yes" : "no") << "\n";

  // ---------------------------------------------------------------------------------------------
  title("SE2: planar poses (x, y, theta); tangent (rho_x, rho_y, theta)");
  const lie::SE2d P(1.0, 0.5, M_PI / 4);
  const Eigen::Vector3d u(0.2, 0.0, 0.1);  // a small motion in the body frame
  Eigen::Matrix3d J_Q_P, J_Q_u;
  const lie::SE2d Q = P.plus(u, &J_Q_P, &J_Q_u);
  std::cout << "  P = " << P << "\n  Q = P (+) u = " << Q << "\n";
  show("J_Q_P = Ad(Exp(u))^-1", J_Q_P);
  show("J_Q_u = Jr(u)", J_Q_u);

  // ---------------------------------------------------------------------------------------------
  title("Checking J_Q_P numerically: (P (+) h e_j) (+) u, compared by (-)");
  const double h = 1e-6;
  Eigen::Matrix3d J_numeric;
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(j);
    J_numeric.col(j) = (P.plus(e).plus(u).minus(Q) - P.plus(-e).plus(u).minus(Q)) / (2 * h);
  }
  show("numeric", J_numeric);
  const double err = (J_numeric - J_Q_P).cwiseAbs().maxCoeff();
  std::cout.setf(std::ios::scientific, std::ios::floatfield);
  std::cout << "  max |analytic - numeric| = " << err << (err < 1e-8 ? "  (agree)" : "  (DISAGREE)") << "\n";
  std::cout << "\n(the tests check every Jacobian this way, and against ceres::Jet autodiff: tests/lie/)\n";
  return err < 1e-8 ? 0 : 1;
}
