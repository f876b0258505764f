// The plugin's headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/plugins/gnss/fix_factor.hpp>
#include <wolfpack/plugins/gnss/geodetic.hpp>
#include <wolfpack/plugins/gnss/planar_fix.hpp>
#include <wolfpack/problem/composition.hpp>
#include <wolfpack/solver/ceres/cost_function.hpp>

#include <ceres/ceres.h>

#include <catch2/catch.hpp>

using namespace wolfpack;

TEST_CASE("doc snippet: geodetic.hpp", "[gnss][docs]") {
  const double lat = 0.7944400, lon = -1.2809500, h = 30.0;  // ~30 m north-east of the origin, 5.5 m up
  // doc-snippet: plugins/gnss/include/wolfpack/plugins/gnss/geodetic.hpp
  const gnss::LocalEnu enu(gnss::Geodetic{0.7944355, -1.2809558, 24.5});   // origin
  Eigen::Vector3d p_enu = enu.toEnu(gnss::Geodetic{lat, lon, h});          // [m] east, north, up
  gnss::Geodetic g = enu.toGeodetic(p_enu);                                // and back
  // doc-snippet-end
  CHECK(p_enu.x() > 0);
  CHECK(p_enu.y() > 0);
  CHECK(p_enu.z() == Approx(5.5).margin(0.01));
  CHECK(g.lat == Approx(lat).epsilon(1e-12));
  CHECK(g.lon == Approx(lon).epsilon(1e-12));
  CHECK(g.h == Approx(h).margin(1e-6));
}

TEST_CASE("doc snippet: fix_factor.hpp", "[gnss][docs]") {
  const gnss::Geodetic origin{0.7944355, -1.2809558, 24.5}, fix{0.7944400, -1.2809500, 30.0};
  const Eigen::Matrix3d cov_enu = Eigen::Vector3d(0.04, 0.04, 0.09).asDiagonal();
  ceres::Problem problem;
  ceres::LossFunction* const loss = nullptr;
  double p[3], q[4] = {0, 0, 0, 1}, lever[3] = {0, 0, 0};
  Eigen::Map<Eigen::Vector3d>{p} = gnss::LocalEnu(origin).toEnu(fix);  // the antenna sits on the fix
  // doc-snippet: plugins/gnss/include/wolfpack/plugins/gnss/fix_factor.hpp
  const gnss::LocalEnu enu(origin);                                   // geodetic.hpp
  auto f = gnss::FixFactor::fromCovariance(enu.toEnu(fix), cov_enu);  // std::nullopt: cov not SPD
  gnss::FixFactor::Residual r; gnss::FixFactor::Jacobian<lie::SO3d> J_q;
  (*f)(lie::Map<const lie::R3d>(p), lie::Map<const lie::SO3d>(q), lie::Map<const lie::R3d>(lever), r, nullptr,
       &J_q, nullptr);                                                // p, q, lever: the blocks' storage
  problem.AddResidualBlock(new ceres_backend::CostFunctionOf<gnss::FixFactor>(*f), loss, p, q, lever);
  // doc-snippet-end
  CHECK(r.norm() < 1e-9);
  CHECK(J_q.isZero());  // no lever arm: the orientation does not move the antenna
  CHECK(problem.NumResidualBlocks() == 1);
}

TEST_CASE("doc snippet: planar_fix.hpp", "[gnss][docs]") {
  const Eigen::Vector2d z(3.0, 4.0);
  // doc-snippet: plugins/gnss/include/wolfpack/plugins/gnss/planar_fix.hpp
  using Gnss = Sensor<"gnss", GnssSensor, GnssPlanarFixProcessor>;        // in a Problem<Space2d, …>
  GnssPlanarFix fix{.p = z, .covariance = Eigen::Matrix2d::Identity() * 0.02 * 0.02};   // est.process<"gnss">(t, fix)
  // examples/diff_drive: the lever arm estimated with the wheels' calibration
  // doc-snippet-end
  STATIC_REQUIRE(Gnss::kName == meta::FixedString{"gnss"});
  const auto f = gnss::PlanarPolicy::factor(fix);
  REQUIRE(f);
  CHECK(f->sqrt_info(0, 0) == Approx(50.0));
}
