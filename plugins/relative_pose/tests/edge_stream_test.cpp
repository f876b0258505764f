// pose_graph::toStream and its loop policy: the covariance of an edge turned around (first-order
// equal costs, the error → 0), the stream's split of edges into odometry and loop data, the refusal of
// a graph without its chain, and the policy's similarity and factor.
#include <wolfpack/motion/models/reported_covariance.hpp>
#include <wolfpack/plugins/relative_pose/edge_stream.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace wolfpack;
namespace pg = wolfpack::pose_graph;

namespace {

template <class Space>
typename pg::Graph<Space>::Edge randomEdge(std::mt19937& rng, int i, int j) {
  using G = pg::Graph<Space>;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  typename G::Edge e;
  e.i = i;
  e.j = j;
  for (int k = 0; k < Space::kDim; ++k) e.z_p[k] = 2.0 * u(rng);
  typename KeyGroup<key::O, Space>::Tangent th;
  for (int k = 0; k < th.size(); ++k) th[k] = u(rng);
  e.R_z = KeyGroup<key::O, Space>::exp(th);
  Eigen::Matrix<double, G::kInfo, G::kInfo> A;
  for (int c = 0; c < G::kInfo; ++c)
    for (int r = 0; r < G::kInfo; ++r) A(r, c) = u(rng);
  e.information = A * A.transpose() + Eigen::Matrix<double, G::kInfo, G::kInfo>::Identity() * 0.5;
  return e;
}

// The cost of a measurement m (frame b in frame a) at poses a, b.
template <class Space>
double cost(const pg::EdgeMeasurement<Space>& m, const pg::Pose<Space>& a, const pg::Pose<Space>& b) {
  const auto f = pg::LoopEdgePolicy<Space>::factor(m);
  REQUIRE(f);
  return f->residual(a.p, a.R, b.p, b.R).squaredNorm();
}

template <class Space>
void checkInverted() {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 20; ++trial) {
    const auto e = randomEdge<Space>(rng, 0, 1);
    const auto m = pg::measurementOf<Space>(e);
    const auto back = pg::inverted(m);
    // Poses with the measurement exact, then the second moved by ε along a random tangent.
    const pg::Pose<Space> a{KeyGroup<key::P, Space>::identity(), KeyGroup<key::O, Space>::identity()};
    pg::Pose<Space> b{KeyGroup<key::P, Space>(e.z_p), e.R_z};
    CHECK(cost(m, a, b) < 1e-20);
    CHECK(cost(back, b, a) < 1e-20);
    typename KeyGroup<key::P, Space>::Tangent dp;
    typename KeyGroup<key::O, Space>::Tangent dr;
    for (int k = 0; k < dp.size(); ++k) dp[k] = n01(rng);
    for (int k = 0; k < dr.size(); ++k) dr[k] = n01(rng);
    double previous_gap = 1.0;
    for (double eps : {1e-2, 1e-3, 1e-4}) {
      const pg::Pose<Space> moved{b.p.plus(eps * dp), b.R.plus(eps * dr)};
      const double c = cost(m, a, moved), c_back = cost(back, moved, a);
      const double gap = std::abs(c_back - c) / c;
      CAPTURE(trial, eps, c, c_back);
      CHECK(gap < 50 * eps);  // first-order equal: the relative gap shrinks like ε
      CHECK(gap < previous_gap);
      previous_gap = gap;
    }
  }
}

// An edge's covariances are the inverses of what they invert: Λ⁻¹ Λ = I and (WᵀW)⁻¹ WᵀW = I.
template <class Space>
void checkCovariances() {
  using Mat = Eigen::Matrix<double, pg::Graph<Space>::kInfo, pg::Graph<Space>::kInfo>;
  std::mt19937 rng(7);
  for (int k = 0; k < 50; ++k) {
    const auto e = randomEdge<Space>(rng, 0, 1);
    const Mat W = pg::residualSqrtInformation(e);
    CHECK((pg::informationInverse(e) * e.information - Mat::Identity()).norm() < 1e-9);
    CHECK((pg::residualCovariance(e) * (W.transpose() * W) - Mat::Identity()).norm() < 1e-9);
    CHECK(pg::measurementOf<Space>(e).covariance == pg::residualCovariance(e));
  }
}

}  // namespace

TEST_CASE("pose graph stream: an edge's covariances invert its information", "[pose_graph][stream]") {
  SECTION("2D") { checkCovariances<Space2d>(); }
  SECTION("3D") { checkCovariances<Space3d>(); }
}

TEST_CASE("pose graph stream: an edge turned around costs the same to first order", "[pose_graph][stream]") {
  SECTION("2D") { checkInverted<Space2d>(); }
  SECTION("3D") { checkInverted<Space3d>(); }
}

TEST_CASE("pose graph stream: odometry chain, loop data at their newer vertex, every edge once", "[pose_graph][stream]") {
  std::mt19937 rng(3);
  pg::Graph<Space2d> g;
  g.ids = {10, 11, 12, 13};
  g.edges = {randomEdge<Space2d>(rng, 0, 1), randomEdge<Space2d>(rng, 1, 2), randomEdge<Space2d>(rng, 2, 3),
             randomEdge<Space2d>(rng, 3, 0),   // a loop measured from the newer vertex: turned around
             randomEdge<Space2d>(rng, 1, 2)};  // a second edge between neighbours: a loop datum
  const auto stream = pg::toStream(g);
  REQUIRE(stream.size() == 4);
  CHECK(stream[0].loops.size() == 1);  // vertex 0's own datum only
  CHECK(stream[2].loops.size() == 2);
  CHECK(stream[2].loops[1].target == 1);
  CHECK(stream[2].odometry.z_p == g.edges[1].z_p);
  REQUIRE(stream[3].loops.size() == 2);
  CHECK(stream[3].loops[1].vertex == 3);
  CHECK(stream[3].loops[1].target == 0);
  CHECK(stream[3].loops[1].m.z_p.isApprox(pg::inverted(pg::measurementOf<Space2d>(g.edges[3])).z_p));
  for (const auto& step : stream) CHECK(step.loops.front().target == -1);

  using P = pg::LoopEdgePolicy<Space2d>;
  CHECK(P::similarity(stream[3].loops[1], stream[0].loops[0]) == 1.0);
  CHECK(P::similarity(stream[3].loops[1], stream[1].loops[0]) == 0.0);
  CHECK(P::similarity(stream[3].loops[0], stream[0].loops[0]) == 0.0);  // no target: never similar
  CHECK_FALSE(P::confirm(stream[3].loops[0], stream[0].loops[0]));
  auto bad = stream[3].loops[1];
  bad.m.covariance(0, 0) = -1.0;
  CHECK_FALSE(P::factor(bad.m));  // not positive definite: no factor (the closer counts it)
  bad.m.z_p.x() = std::nan("");
  CHECK_FALSE(P::valid(bad));

  g.edges.erase(g.edges.begin() + 1);  // 11 → 12 gone: only the second (1, 2) edge is left, it is the chain
  CHECK(pg::toStream(g)[2].loops.size() == 1);
  g.edges.pop_back();
  CHECK_THROWS_WITH(pg::toStream(g), "pose_graph::toStream: no odometry edge from vertex 11 to vertex 12: the stream needs the chain");
}

TEST_CASE("doc snippet: edge_stream.hpp", "[pose_graph][docs]") {
  std::mt19937 rng(11);
  pg::Graph<Space2d> graph;
  graph.ids = {0, 1, 2};
  graph.edges = {randomEdge<Space2d>(rng, 0, 1), randomEdge<Space2d>(rng, 1, 2), randomEdge<Space2d>(rng, 0, 2)};
  std::size_t loop_data = 0;
  std::vector<motion::Odom2dWithCovariance<double>::Data> samples;
  // doc-snippet: plugins/relative_pose/include/wolfpack/plugins/relative_pose/edge_stream.hpp
  // in a Problem: Sensor<"odom", Odom2dSensor, Odom2dCovProcessor>,
  //               Sensor<"loops", pose_graph::EdgeSensor, pose_graph::LoopEdgeCloser<Space2d>>
  const auto stream = pose_graph::toStream(graph);   // graph: pose_graph::fromG2o<Space2d>(…)
  for (const pose_graph::StreamStep<Space2d>& step : stream) {  // vertex k, at t = k s:
    using Odometry = motion::Odom2dWithCovariance<double>;   // est.process<"odom">(t, sample), then
    samples.push_back(Odometry::sample(step.odometry.vector(), step.odometry.covariance));
    loop_data += step.loops.size() - 1;                       // est.process<"loops">(t, d) for each d
  }
  // doc-snippet-end
  CHECK(loop_data == 1);
  REQUIRE(samples.size() == 3);
  CHECK(motion::Odom2dWithCovariance<double>::covariance(samples[2]) == stream[2].odometry.covariance);
}
