// The lie/ headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/lie/bundle.hpp>
#include <wolfpack/lie/lie_io.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/se2.hpp>
#include <wolfpack/lie/se23.hpp>
#include <wolfpack/lie/se3.hpp>
#include <wolfpack/lie/so2.hpp>
#include <wolfpack/lie/so3.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <sstream>

namespace {
using namespace wolfpack;
const Eigen::Vector3d kP(1.0, -2.0, 0.5);
const Eigen::Quaterniond kQ(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
}  // namespace

TEST_CASE("doc snippet: lie/rn.hpp", "[lie][docs]") {
  // doc-snippet: include/wolfpack/lie/rn.hpp
  using wolfpack::lie::R3d;
  R3d p(Eigen::Vector3d(1, 2, 3));
  R3d q = p.plus(Eigen::Vector3d(0.1, 0, 0));   // (1.1, 2, 3)
  Eigen::Vector3d d = q.minus(p);                // (0.1, 0, 0)
  Eigen::Vector3d x = p.act(Eigen::Vector3d::Zero());   // translation: x + p
  // doc-snippet-end
  CHECK(q.translation().isApprox(Eigen::Vector3d(1.1, 2, 3)));
  CHECK(d.isApprox(Eigen::Vector3d(0.1, 0, 0)));
  CHECK(x.isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST_CASE("doc snippet: lie/so2.hpp", "[lie][docs]") {
  // doc-snippet: include/wolfpack/lie/so2.hpp
  using wolfpack::lie::SO2d;
  SO2d R(0.3);                                   // from an angle
  Eigen::Vector2d p_w = R.act(Eigen::Vector2d(1, 0));
  double th = R.angle();                         // in (−π, π]
  // doc-snippet-end
  CHECK(p_w.isApprox(Eigen::Vector2d(std::cos(0.3), std::sin(0.3))));
  CHECK(th == Approx(0.3));
}

TEST_CASE("doc snippet: lie/so3.hpp", "[lie][docs]") {
  const Eigen::Vector3d p_b = kP;
  // doc-snippet: include/wolfpack/lie/so3.hpp
  using wolfpack::lie::SO3d;
  Eigen::Matrix3d J_R_w;
  SO3d R = SO3d::exp(Eigen::Vector3d(0, 0, 0.3), &J_R_w);   // J_R_w = Jr(w)
  Eigen::Vector3d p_w = R.act(p_b);                        // R · p
  Eigen::Vector3d w = R.log();                              // back to the tangent
  // doc-snippet-end
  CHECK(p_w.isApprox(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * p_b));
  CHECK(w.isApprox(Eigen::Vector3d(0, 0, 0.3)));
  CHECK(J_R_w.isApprox(SO3d::rjac(Eigen::Vector3d(0, 0, 0.3))));
}

TEST_CASE("doc snippet: lie/se2.hpp", "[lie][docs]") {
  const Eigen::Vector2d p_b(0.5, -1.0);
  const lie::SE2d T_w_a(0.5, 1.0, 0.2);
  // doc-snippet: include/wolfpack/lie/se2.hpp
  using wolfpack::lie::SE2d;
  SE2d T_w_b(1.0, 2.0, 0.5);                        // x, y, θ
  Eigen::Vector2d p_w = T_w_b.act(p_b);             // R p + t
  Eigen::Vector3d d = T_w_b.minus(T_w_a);           // (ρx, ρy, θ)
  // doc-snippet-end
  CHECK(p_w.isApprox(lie::SO2d(0.5).act(p_b) + Eigen::Vector2d(1.0, 2.0)));
  CHECK(T_w_a.plus(d).isApprox(T_w_b));
}

TEST_CASE("doc snippet: lie/se3.hpp", "[lie][docs]") {
  const Eigen::Vector3d p_w_b = kP, p_b(0.1, 0.2, 0.3);
  const Eigen::Quaterniond q_w_b = kQ;
  const lie::SE3d T_w_a(Eigen::Vector3d(0.3, 0.0, -0.2), Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())));
  // doc-snippet: include/wolfpack/lie/se3.hpp
  using wolfpack::lie::SE3d;
  SE3d T_w_b(p_w_b, q_w_b);                         // translation, Eigen::Quaterniond
  Eigen::Vector3d p_w = T_w_b.act(p_b);             // R p + t
  Eigen::Matrix<double, 6, 6> J_d_a, J_d_b;
  Eigen::Matrix<double, 6, 1> d = T_w_b.minus(T_w_a, &J_d_b, &J_d_a);   // (ρ, θ)
  // doc-snippet-end
  CHECK(p_w.isApprox(q_w_b * p_b + p_w_b));
  CHECK(T_w_a.plus(d).isApprox(T_w_b));
  CHECK(J_d_b.allFinite());
  CHECK(J_d_a.allFinite());
}

TEST_CASE("doc snippet: lie/se23.hpp", "[lie][docs]") {
  const Eigen::Vector3d p_w_b = kP, v_w_b(0.5, 0.0, -0.1);
  const Eigen::Quaterniond q_w_b = kQ;
  const Eigen::Matrix<double, 9, 1> delta = Eigen::Matrix<double, 9, 1>::LinSpaced(0.01, 0.09);
  // doc-snippet: include/wolfpack/lie/se23.hpp
  using wolfpack::lie::SE23d;
  SE23d X(p_w_b, v_w_b, q_w_b);                      // position, velocity, Eigen::Quaterniond
  Eigen::Matrix<double, 9, 9> J_Y_X, J_Y_d;
  SE23d Y = X.plus(delta, &J_Y_X, &J_Y_d);           // X · Exp(δ)
  // doc-snippet-end
  CHECK(Y.isApprox(X.compose(SE23d::exp(delta))));
  CHECK(Y.minus(X).isApprox(delta));
  CHECK(J_Y_X.allFinite());
  CHECK(J_Y_d.allFinite());
}

TEST_CASE("doc snippet: lie/bundle.hpp", "[lie][docs]") {
  const Eigen::Vector3d p = kP;
  const Eigen::Quaterniond q = kQ;
  const Eigen::Matrix<double, 6, 1> delta = (Eigen::Matrix<double, 6, 1>() << 0.1, 0.2, 0.3, 0.0, 0.0, 0.05).finished();
  // doc-snippet: include/wolfpack/lie/bundle.hpp
  using State = wolfpack::lie::Bundle<wolfpack::lie::R3d, wolfpack::lie::SO3d>;
  State x{wolfpack::lie::R3d(p), wolfpack::lie::SO3d(q)};         // braces: a variable, not a function
  State y = x.plus(delta);                            // delta: 6-vector (δp, δθ)
  Eigen::Vector3d p_y = y.element<0>().translation(); // element<I>() is a Map view
  // doc-snippet-end
  CHECK(p_y.isApprox(p + delta.head<3>()));
  CHECK(y.minus(x).isApprox(delta));
}

TEST_CASE("doc snippet: lie/map.hpp", "[lie][docs]") {
  const Eigen::Vector3d tau(0.0, 0.1, 0.2);
  // doc-snippet: include/wolfpack/lie/map.hpp
  double block[4] = {0, 0, 0, 1};                  // SO3: quaternion x y z w
  lie::Map<lie::SO3d> R(block);
  R += tau;                                         // block now holds R ⊕ τ
  lie::Map<const lie::SO3d> R0(block);              // read-only view
  Eigen::Vector3d d = R0.minus(lie::SO3d::identity());
  // doc-snippet-end
  CHECK(d.isApprox(tau));
  CHECK(lie::SO3d::exp(tau).coeffs().isApprox(Eigen::Map<const Eigen::Vector4d>(block)));
}

TEST_CASE("doc snippet: lie/lie_io.hpp", "[lie][docs]") {
  const lie::SE3d T_w_b(kP, kQ);
  std::ostringstream captured;
  std::streambuf* const original = std::cout.rdbuf(captured.rdbuf());
  // doc-snippet: include/wolfpack/lie/lie_io.hpp
  #include <wolfpack/lie/lie_io.hpp>
  std::cout << T_w_b << '\n';
  // doc-snippet-end
  std::cout.rdbuf(original);
  CHECK(captured.str().find("SE3") != std::string::npos);
}
