// The plugin's headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/plugins/point_features/point_feature_factor.hpp>

#include <catch2/catch.hpp>

using namespace wolfpack;

TEST_CASE("doc snippet: point_feature_factor.hpp", "[point_features][docs]") {
  const lie::R2d p_i(Eigen::Vector2d(0.0, 0.0)), p_j(Eigen::Vector2d(1.0, 0.5));
  const lie::SO2d R_i(0.0), R_j(0.2);
  const Eigen::Vector2d point_w(3.0, 1.0);  // a point both frames see
  const Eigen::Vector2d z_i = R_i.inverse().act(point_w - p_i.translation());
  const Eigen::Vector2d z_j = R_j.inverse().act(point_w - p_j.translation());
  const Eigen::Matrix2d Sigma_i = Eigen::Matrix2d::Identity() * 1e-4, Sigma_j = Sigma_i;
  // doc-snippet: plugins/point_features/include/wolfpack/plugins/point_features/point_feature_factor.hpp
  const auto W = sqrtInformation(Eigen::Matrix2d(Sigma_i + Sigma_j));      // factor/factor.hpp
  PointFeature2d f(z_i, z_j, *W);
  Eigen::Vector2d r = f.residual(p_i, R_i, p_j, R_j);        // zero at the truth; any scalar
  // Ceres: ceres_backend::CostFunctionOf<PointFeature2d> (solver/ceres/cost_function.hpp)
  // doc-snippet-end
  CHECK(r.norm() < 1e-9);
  CHECK(f.residual(p_i, R_i, lie::R2d(Eigen::Vector2d(1.1, 0.5)), R_j).norm() > 1.0);  // 10 cm off: many σ
}
