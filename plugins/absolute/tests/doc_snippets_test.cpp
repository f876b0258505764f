// The plugin's headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/plugins/absolute/pose_factor.hpp>

#include <catch2/catch.hpp>

using namespace wolfpack;

TEST_CASE("doc snippet: pose_factor.hpp", "[absolute][docs]") {
  const Eigen::Vector3d p_w_b(1.0, 2.0, 3.0);
  const lie::SO3d R_w_b = lie::SO3d::exp(Eigen::Vector3d(0.1, 0.2, 0.3));
  const Eigen::Matrix<double, 6, 6> W = Eigen::Matrix<double, 6, 6>::Identity() * 10.0;
  const lie::R3d p(p_w_b);
  const lie::SO3d R = R_w_b;
  const double x = 1.0, y = -1.0;
  const Eigen::Matrix2d W2 = Eigen::Matrix2d::Identity();
  // doc-snippet: plugins/absolute/include/wolfpack/plugins/absolute/pose_factor.hpp
  AbsolutePose<Space3d> prior(p_w_b, R_w_b, W);               // W: 6×6, rows (p; θ)
  Eigen::Matrix<double, 6, 1> r = prior.residual(p, R);      // zero at (p_w_b, R_w_b)
  AbsolutePosition<Space2d> fix(Eigen::Vector2d(x, y), W2);
  // Ceres: ceres_backend::CostFunctionOf<AbsolutePose<Space3d>> (solver/ceres/cost_function.hpp)
  // doc-snippet-end
  CHECK(r.norm() < 1e-12);
  CHECK(prior.residual(lie::R3d(Eigen::Vector3d(1.0, 2.0, 3.1)), R).head<3>().norm() == Approx(1.0));  // 0.1 m × 10
  CHECK(fix.residual(lie::R2d(Eigen::Vector2d(x, y))).norm() < 1e-12);
}
