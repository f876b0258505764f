// tests/solver/eigen_backend_test.cpp — EigenBackend (solver/eigen/) against CeresBackend: the same
// Problem type with either back-end, fed the same data, must stop at the same optimum with the same
// covariances — with all its data, with a marginalizing window (the run-time-sized prior), with
// robust pose fixes and an outlier; and a solve that cannot start must leave the tree as it was.
#include "../problem/hello_world.hpp"

#include <wolfpack/solver/eigen/eigen_backend.hpp>
#include <wolfpack/solver/eigen/eigen_backend_json.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

using namespace wolfpack;
namespace hello = wolfpack::test::hello;

namespace {

using Ceres = hello::EstimatorWith<SlidingWindow, CeresBackend>;
using OnEigen = hello::EstimatorWith<SlidingWindow, EigenBackend>;

TimeStamp at(double s) { return TimeStamp::fromSeconds(s); }

struct Setup {
  std::size_t window = 1000;
  bool fixes = false;        // a pose fix every 2 s, Huber 2σ; the one at 6 s is 3 m off
  double odom_scale = 1.02;  // the odometry reads long
};

// The hello world with noise for `seconds`: odometry at 10 Hz, range-bearing at 1 Hz, a solve
// every second; the estimators' parameters differ in their back-end's only.
template <class E>
typename E::Params paramsFor(const Setup& s) {
  auto p = hello::params<E>(/*estimate_extrinsics=*/true);
  p.manager.window = s.window;
  p.manager.oldest = OldestPolicy::kMarginalize;
  std::get<2>(p.processors).loss = {tree::Loss::Kind::kHuber, 2.0};
  p.backend.max_iterations = 100;
  p.backend.function_tolerance = 1e-12;
  p.backend.gradient_tolerance = 1e-14;
  p.backend.parameter_tolerance = 1e-12;
  return p;
}

template <class E>
void drive(E& est, const Setup& s, double seconds) {
  hello::World w;
  std::mt19937 rng(11);
  REQUIRE(est.template process<"odom">(at(0.0), Eigen::Vector3d::Zero()) == motion::Status::kOk);
  for (int k = 1; k <= static_cast<int>(seconds * 10); ++k) {
    const double t0 = 0.1 * (k - 1), t1 = 0.1 * k;
    REQUIRE(est.template process<"odom">(at(t1), Eigen::Vector3d(hello::World::increment(t0, t1) * s.odom_scale)) ==
            motion::Status::kOk);
    if (k % 10 != 0) continue;
    const auto obs = w.observe(t1, &rng, 0.01, 0.002);
    REQUIRE(est.template process<"rb">(at(t1), std::span<const RangeBearingObservation>(obs)) == motion::Status::kOk);
    if (s.fixes && k % 20 == 0) {
      PoseMeasurement<Space2d> fix{.p = hello::World::pose(t1).p, .R = hello::World::pose(t1).R, .covariance = {}};
      fix.covariance = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.02 * 0.02).asDiagonal();
      if (k == 60) fix.p.x() += 3.0;
      REQUIRE(est.template process<"fix">(at(t1), fix) == motion::Status::kOk);
    }
    REQUIRE(est.solve().solved);
  }
}

// Every keyframe and landmark of both trees, the same to `tol`.
void requireSameEstimate(Ceres& c, OnEigen& d, double tol) {
  REQUIRE(c.tree().trajectory().size() == d.tree().trajectory().size());
  auto ic = c.tree().trajectory().begin();
  for (const auto& [ns, h] : d.tree().trajectory()) {
    REQUIRE(ic->first == ns);
    const auto& fd = d.tree().frame(h)->blocks.state;
    const auto& fc = c.tree().frame(ic->second)->blocks.state;
    INFO("keyframe at " << TimeStamp::fromNanoseconds(ns).seconds() << " s");
    CHECK((fd.get<key::P>().coeffs() - fc.get<key::P>().coeffs()).norm() < tol);
    CHECK(std::abs(fd.get<key::O>().value().minus(fc.get<key::O>().value())[0]) < tol);
    ++ic;
  }
  std::vector<Eigen::Vector2d> lc, ld;
  c.tree().landmarks<PointLandmark2d>().forEach([&](auto, const auto& n) { lc.push_back(n.blocks.state.template get<key::P>().coeffs()); });
  d.tree().landmarks<PointLandmark2d>().forEach([&](auto, const auto& n) { ld.push_back(n.blocks.state.template get<key::P>().coeffs()); });
  REQUIRE(lc.size() == ld.size());
  for (std::size_t i = 0; i < lc.size(); ++i) CHECK((lc[i] - ld[i]).norm() < tol);
  const Eigen::Vector2d ec = c.tree().sensor<1>().blocks.state.get<key::ExtrinsicP>().coeffs();
  const Eigen::Vector2d ed = d.tree().sensor<1>().blocks.state.get<key::ExtrinsicP>().coeffs();
  CHECK((ec - ed).norm() < tol);
}

// The joint covariance of the newest keyframe's P and O, the extrinsics (O fixed) and one landmark.
template <class E>
Eigen::MatrixXd jointCovariance(E& est) {
  const tree::NodeRef kf = E::TreeT::ref(est.tree().lastFrame());
  const tree::NodeRef rb = E::TreeT::sensorRef(1);
  tree::NodeRef lmk;
  est.tree().template landmarks<PointLandmark2d>().forEach([&](auto h, const auto& n) {
    if (n.data.id == 1) lmk = E::TreeT::ref(h);
  });
  const std::vector<tree::BlockRef> blocks{{kf, 0}, {kf, 1}, {rb, 0}, {rb, 1}, {lmk, 0}};
  Eigen::MatrixXd P;
  REQUIRE(est.backend().covariance(est.tree(), blocks, P));
  return P;
}

}  // namespace

TEST_CASE("Eigen back-end: the hello world's optimum and joint covariance are the Ceres back-end's", "[solver][eigen]") {
  const Setup s{};
  Ceres c(paramsFor<Ceres>(s));
  OnEigen d(paramsFor<OnEigen>(s));
  drive(c, s, 20.0);
  drive(d, s, 20.0);
  const SolveReport rc = c.solve(), rd = d.solve();
  REQUIRE(rd.solved);
  INFO(rd.brief << "\n" << rc.brief);
  INFO("final cost " << std::setprecision(17) << rd.final_cost << " (Ceres " << rc.final_cost << ")");
  CHECK(rd.residuals == rc.residuals);
  CHECK(rd.blocks == rc.blocks);
  // The same optimum: the costs agree to rounding; the estimates to 1e-5 (a thousandth of the
  // landmarks' σ): at a cost change of 1e-12 relative both stop, and the weakest direction (the
  // extrinsics) is flat enough there to leave ~1e-6 between the two stopping points.
  CHECK(std::abs(rd.final_cost - rc.final_cost) <= 1e-12 * rc.final_cost);
  requireSameEstimate(c, d, 1e-5);
  const Eigen::MatrixXd Pc = jointCovariance(c), Pd = jointCovariance(d);
  REQUIRE(Pd.rows() == 8);
  CHECK((Pd - Pc).norm() <= 1e-6 * Pc.norm());
  CHECK(Pd.row(5).norm() == 0.0);  // the fixed extrinsic orientation
  // One block alone: the diagonal block of the joint; a fixed block or a stranger: refused.
  Eigen::MatrixXd P1;
  const tree::NodeRef kf = OnEigen::TreeT::ref(d.tree().lastFrame());
  REQUIRE(d.backend().covariance(d.tree(), kf, 0, P1));
  CHECK((P1 - Pd.topLeftCorner<2, 2>()).norm() <= 1e-12 * P1.norm());
  CHECK_FALSE(d.backend().covariance(d.tree(), OnEigen::TreeT::sensorRef(1), 1, P1));
  const std::vector<tree::BlockRef> twice{{kf, 0}, {kf, 0}};
  CHECK_FALSE(d.backend().covariance(d.tree(), twice, P1));
  CHECK(P1.rows() == 2);  // untouched
}

TEST_CASE("Eigen back-end: a marginalizing window with robust fixes and an outlier ends where Ceres' does",
          "[solver][eigen]") {
  const Setup s{.window = 4, .fixes = true};
  Ceres c(paramsFor<Ceres>(s));
  OnEigen d(paramsFor<OnEigen>(s));
  drive(c, s, 20.0);
  drive(d, s, 20.0);
  REQUIRE(d.manager().marginalized_total > 0);  // the prior with run-time places is in both
  CHECK(d.manager().marginalized_total == c.manager().marginalized_total);
  CHECK(d.tree().factors<MarginalPrior>().size() == c.tree().factors<MarginalPrior>().size());
  // Both back-ends solved the same sequence of windows; the marginal priors were formed at their
  // (equal) estimates, so the windows stay equal up to the solvers' tolerances. The Huber fix
  // loss is IRLS here and Ceres' corrected form there: the same optimum, reached along other paths.
  requireSameEstimate(c, d, 1e-5);
  const Eigen::MatrixXd Pc = jointCovariance(c), Pd = jointCovariance(d);
  CHECK((Pd - Pc).norm() <= 1e-5 * Pc.norm());
}

TEST_CASE("Eigen back-end: a solve that cannot start leaves every block as it was, and says why", "[solver][eigen]") {
  const Setup s{};
  OnEigen d(paramsFor<OnEigen>(s));
  drive(d, s, 5.0);
  // A landmark's value becomes NaN (a user's bad initial guess): its factors cannot be evaluated.
  std::vector<Eigen::Vector2d> before;
  for (const auto& [ns, h] : d.tree().trajectory()) before.push_back(d.tree().frame(h)->blocks.state.get<key::P>().coeffs());
  tree::NodeRef lmk;
  d.tree().landmarks<PointLandmark2d>().forEach([&](auto h, const auto& n) {
    if (n.data.id == 0) lmk = OnEigen::TreeT::ref(h);
  });
  REQUIRE(d.tree().exists(lmk));
  d.tree().setBlock(lmk, 0, [](auto& b) { b.data()[0] = std::numeric_limits<double>::quiet_NaN(); }, tree::Event::Type::kBlockValue);
  const SolveReport r = d.solve();
  CHECK_FALSE(r.solved);
  CHECK(r.brief.find("could not be evaluated") != std::string::npos);
  std::size_t i = 0;
  for (const auto& [ns, h] : d.tree().trajectory()) CHECK(d.tree().frame(h)->blocks.state.get<key::P>().coeffs() == before[i++]);
}

TEST_CASE("Eigen back-end: its parameters from JSON, Ceres-only keys refused by name", "[solver][eigen][json]") {
  params::Reader ok = params::Reader::fromText(R"({"max_iterations": 7, "initial_trust_region_radius": 1e8})");
  const auto p = ok.as<eigen_backend::Params>();
  ok.finish();
  CHECK(p.max_iterations == 7);
  CHECK(p.initial_trust_region_radius == 1e8);
  CHECK(p.function_tolerance == eigen_backend::Params{}.function_tolerance);
  std::string error;
  try {
    params::Reader r = params::Reader::fromText(R"({"linear_solver": "dense_qr"})");
    static_cast<void>(r.as<eigen_backend::Params>());
    r.finish();
  } catch (const params::Error& e) {
    error = e.what();
  }
  CHECK(error.find("[wolfpack.param.unknown_key] /linear_solver") == 0);
  // A Problem's file written for Ceres, read for the Eigen back-end: the Ceres-only key is named.
  error.clear();
  try {
    static_cast<void>(loadProblemParams<OnEigen>(WOLFPACK_EXAMPLES_DIR "/hello_wolfpack.json"));
  } catch (const params::Error& e) {
    error = e.what();
  }
  CHECK(error.find("/solver/linear_solver: unknown key") != std::string::npos);
}

TEST_CASE("Eigen back-end: a Ceres Problem's parameters moved to it, the shared options and nothing else",
          "[solver][eigen][docs]") {
  // doc-snippet: include/wolfpack/solver/solver_options.hpp
  ceres_backend::BackendParams c;
  eigen_backend::Params e;
  static_cast<solver::TrustRegionOptions&>(e) = c;   // the shared five, nothing of Ceres' own
  // doc-snippet-end
  CHECK(e.max_iterations == c.max_iterations);
  c.max_iterations = 7;
  c.function_tolerance = 1e-3;
  c.gradient_tolerance = 1e-4;
  c.parameter_tolerance = 1e-5;
  c.initial_trust_region_radius = 1e9;
  c.linear_solver = ceres_backend::LinearSolver::kDenseQr;
  static_cast<solver::TrustRegionOptions&>(e) = c;
  CHECK(e.max_iterations == 7);
  CHECK(e.function_tolerance == 1e-3);
  CHECK(e.gradient_tolerance == 1e-4);
  CHECK(e.parameter_tolerance == 1e-5);
  CHECK(e.initial_trust_region_radius == 1e9);

  // withBackend (problem_params.hpp): every field of the Problem's parameters but the back-end's.
  Ceres::Params p = hello::params<Ceres>(/*estimate_extrinsics=*/true);
  p.manager.window = 7;
  p.prune_empty_parents = true;
  const OnEigen::Params q = withBackend<EigenBackend>(p, e);
  CHECK(q.manager.window == 7);
  CHECK(q.prune_empty_parents);
  CHECK(q.map.size() == p.map.size());
  CHECK(q.first_frame.mode == p.first_frame.mode);
  CHECK(q.first_frame.blocks.size() == p.first_frame.blocks.size());
  CHECK(std::get<0>(q.sensors).static_params.size() == std::get<0>(p.sensors).static_params.size());
  CHECK(q.backend.max_iterations == 7);
  OnEigen est(q);  // a valid Problem
  CHECK(est.tree().numFrames() == 0);
}

TEST_CASE("Eigen back-end: the header's minimal use", "[solver][eigen][docs]") {
  const Setup s{};
  const OnEigen::Params params = paramsFor<OnEigen>(s);
  auto feed = [&](OnEigen& e) { drive(e, s, 3.0); };
  const std::vector<tree::BlockRef> blocks{{OnEigen::TreeT::sensorRef(1), 0}};  // the extrinsic position
  // doc-snippet: include/wolfpack/solver/eigen/eigen_backend.hpp
  OnEigen est(params);
  feed(est);  // the data, through est.process<"name">(t, data)
  const SolveReport r = est.solve();
  Eigen::MatrixXd P;  // the joint covariance of `blocks` (tree::BlockRef), cross terms included
  const bool have_P = est.backend().covariance(est.tree(), blocks, P);
  // doc-snippet-end
  CHECK(r.solved);
  REQUIRE(have_P);
  CHECK(P.rows() == 2);
  CHECK(P.determinant() > 0.0);
}
