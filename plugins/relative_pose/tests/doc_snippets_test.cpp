// The plugin's headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/plugins/relative_pose/chordal_relative_pose.hpp>
#include <wolfpack/plugins/relative_pose/relative_pose_factor.hpp>

#include <cmath>

#include <catch2/catch.hpp>

using namespace wolfpack;

TEST_CASE("doc snippet: relative_pose_factor.hpp", "[relative_pose][docs]") {
  const lie::R2d p_i(Eigen::Vector2d(1.0, 0.0)), p_j(Eigen::Vector2d(2.0, 1.0));
  const lie::SO2d R_i(0.5), R_j(0.9);
  const Eigen::Vector2d z_p = R_i.inverse().act(p_j.translation() - p_i.translation());  // the truth
  const double z_th = 0.4;
  // doc-snippet: plugins/relative_pose/include/wolfpack/plugins/relative_pose/relative_pose_factor.hpp
  const auto W = sqrtInformation(Eigen::Matrix3d(Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal()));
  RelativePose<Space2d> f(z_p, lie::SO2d(z_th), *W);           // frame j seen from frame i
  Eigen::Vector3d r = f.residual(p_i, R_i, p_j, R_j);          // zero at the truth; any scalar
  // Ceres: ceres_backend::CostFunctionOf<RelativePose<Space2d>> (solver/ceres/cost_function.hpp)
  // doc-snippet-end
  CHECK(r.norm() < 1e-9);
  CHECK(f.residual(p_i, R_i, p_j, lie::SO2d(1.0)).norm() > 1.0);  // off the truth
}

TEST_CASE("doc snippet: chordal_relative_pose.hpp", "[relative_pose][docs]") {
  const lie::R2d p_i(Eigen::Vector2d(1.0, 0.0)), p_j(Eigen::Vector2d(2.0, 1.0));
  const lie::SO2d R_i(0.5), R_j(0.9);
  const Eigen::Vector2d z_p = R_i.inverse().act(p_j.translation() - p_i.translation());  // the truth
  const double z_th = 0.4, tau = 40.0, kappa = 900.0;
  // doc-snippet: plugins/relative_pose/include/wolfpack/plugins/relative_pose/chordal_relative_pose.hpp
  ChordalRelativePose<Space2d> f(z_p, lie::SO2d(z_th), std::sqrt(tau), std::sqrt(kappa));
  Eigen::Matrix<double, 6, 1> r = f.residual(p_i, R_i, p_j, R_j);   // zero at the truth; any scalar
  // its weights from a g2o edge: pose_graph::isotropicWeights() (pose_graph.hpp)
  // doc-snippet-end
  CHECK(r.norm() < 1e-9);
  // 0.1 rad off: κ‖R_j − R_i R_z‖²_F = κ · 4 (1 − cos 0.1).
  CHECK(f.residual(p_i, R_i, p_j, lie::SO2d(1.0)).squaredNorm() == Approx(kappa * 4.0 * (1.0 - std::cos(0.1))));
}
