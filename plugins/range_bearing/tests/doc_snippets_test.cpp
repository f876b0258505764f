// The plugin's headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/plugins/range_bearing/point_landmark.hpp>
#include <wolfpack/plugins/range_bearing/range_bearing_biased.hpp>
#include <wolfpack/plugins/range_bearing/range_bearing_factor.hpp>
#include <wolfpack/problem/composition.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <type_traits>

using namespace wolfpack;

TEST_CASE("doc snippet: range_bearing_factor.hpp and point_landmark.hpp", "[range_bearing][docs]") {
  const lie::R2d p(Eigen::Vector2d(1.0, 2.0)), ps(Eigen::Vector2d(0.2, 0.0));
  const lie::SO2d o(0.3), os(-0.1);
  const double range = 3.0, bearing = 0.4;
  // doc-snippet: plugins/range_bearing/include/wolfpack/plugins/range_bearing/range_bearing_factor.hpp
  const auto W = sqrtInformation(Eigen::Matrix2d(Eigen::Vector2d(0.01, 1e-4).asDiagonal()));
  RangeBearing2d f(Eigen::Vector2d(range, bearing), *W);       // W empty: Σ not positive definite
  Eigen::Vector2d l0 = range_bearing::landmarkFromObservation(p, o, ps, os, f.z);
  Eigen::Vector2d r = f.residual(p, o, ps, os, lie::R2d(l0));    // zero; any scalar (double, Jet)
  // Ceres: ceres_backend::CostFunctionOf<RangeBearing2d> (solver/ceres/cost_function.hpp)
  // doc-snippet-end
  CHECK(r.norm() < 1e-12);
  CHECK((l0 - p.translation()).norm() > 2.0);

  // doc-snippet: plugins/range_bearing/include/wolfpack/plugins/range_bearing/point_landmark.hpp
  PointLandmark2d lmk{.id = 7};                                   // a descriptor
  using Factor = RangeBearing2d;  // LandmarkBlock<PointLandmark2d, key::P> (range_bearing_factor.hpp)
  static_assert(PointLandmark2d::kName == "PointLandmark2d");
  // doc-snippet-end
  CHECK(lmk.id == 7);
  static_assert(kFactorFrames<Factor> == 1);
}

TEST_CASE("doc snippet: range_bearing_biased.hpp", "[range_bearing][docs]") {
  const double range = 3.0, bearing = 0.4;
  const Eigen::Matrix2d W = Eigen::Vector2d(10.0, 100.0).asDiagonal();
  // doc-snippet: plugins/range_bearing/include/wolfpack/plugins/range_bearing/range_bearing_biased.hpp
  using Rb = Sensor<"rb", RangeBearingBiasedSensor, RangeBearingBiasedProcessor>;
  // JSON: "rb": {"parameters": {"I": {"value": [0, 0], "sigma": [0.5, 2.0]}}, …}: estimated from 0
  RangeBearingBiased2d f(Eigen::Vector2d(range, bearing), W);   // W from sqrtInformation(Σ)
  // doc-snippet-end
  STATIC_REQUIRE(std::is_same_v<Rb::Policy::StaticKeys, meta::TypeList<key::ExtrinsicP, key::ExtrinsicO, key::Intrinsics<2>>>);
  CHECK(f.bias(lie::R2d(Eigen::Vector2d(0.1, -1.0))) == Approx(0.1 - 0.16));
}
