// hello_wolfpack — WOLF's hello world in 2D: odometry, range-and-bearing observations of three
// point landmarks, and an absolute pose fix, composed at compile time; parameters from JSON.
//
// The robot drives 1 m forward per second for 2 s (keyframes at 0, 1, 2 s); the three landmarks
// stand 2 m to its left at x = 1, 2, 3. The odometry is biased (it reads 1.1 m and 3° per metre),
// the observations are exact, the fix at 2 s is the true pose with σ = 0.1 m / 0.05 rad. The tree is
// printed before and after the solve, with each keyframe's and landmark's error against the truth.
//
// Usage: hello_wolfpack [parameters.json]     (default: the hello_wolfpack.json next to this file)
#include <wolfpack/plugins/absolute/pose_processor.hpp>
#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/plugins/range_bearing/range_bearing_processor.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/solver/ceres/backend_params_json.hpp>
#include <wolfpack/solver/ceres/backend.hpp>
#include <wolfpack/tree/tree_io.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <span>
#include <vector>

using namespace wolfpack;

// The estimator: three sensors, each with its processor, a Ceres back-end. Everything else
// (frame keys, factor kinds, landmark kinds, the checks) is derived from this list.
using Estimator = Problem<Space2d,
                          Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
                          Sensor<"rb", RangeBearingSensor, RangeBearingProcessor>,
                          Sensor<"fix", AbsoluteSensor, AbsolutePoseProcessor<Space2d>>,
                          CeresBackend>;

namespace {

const std::vector<Eigen::Vector2d> kLandmarks{{1.0, 2.0}, {2.0, 2.0}, {3.0, 2.0}};

std::vector<RangeBearingObservation> observe(const Eigen::Vector2d& robot) {  // heading 0, sensor at the body origin
  std::vector<RangeBearingObservation> obs;
  for (std::size_t i = 0; i < kLandmarks.size(); ++i) {
    const Eigen::Vector2d d = kLandmarks[i] - robot;
    obs.push_back({.id = static_cast<int>(i), .range = d.norm(), .bearing = std::atan2(d.y(), d.x()),
                   .covariance = Eigen::Vector2d(0.01 * 0.01, 0.01 * 0.01).asDiagonal()});
  }
  return obs;
}

void report(Estimator& est) {
  for (const auto& [ns, h] : est.tree().trajectory()) {
    const auto& f = *est.tree().frame(h);
    const Eigen::Vector2d truth(f.t.seconds(), 0.0);
    std::printf("  keyframe t = %.0f s: position error %.4f m, heading error %.4f rad\n", f.t.seconds(),
                (f.blocks.state.get<key::P>().coeffs() - truth).norm(), std::abs(f.blocks.state.get<key::O>().value().angle()));
  }
  using Landmark = Estimator::TreeT::LandmarkT<PointLandmark2d>;
  est.tree().landmarks<PointLandmark2d>().forEach([&](auto, const Landmark& n) {
    const Eigen::Vector2d p = n.blocks.state.get<key::P>().coeffs();
    if (n.data.id < 0 || static_cast<std::size_t>(n.data.id) >= kLandmarks.size()) {  // a map entry of the JSON's own
      std::printf("  landmark %d: at (%.4f, %.4f) m, not one of the simulated ones (no truth)\n", n.data.id, p.x(), p.y());
      return;
    }
    std::printf("  landmark %d: position error %.4f m\n", n.data.id,
                (p - kLandmarks[static_cast<std::size_t>(n.data.id)]).norm());
  });
}

}  // namespace

int main(int argc, char** argv) try {
  const std::string params_file = argc > 1 ? argv[1] : WOLFPACK_EXAMPLES_DIR "/hello_wolfpack.json";
  Estimator est(loadProblemParams<Estimator>(params_file));

  const Eigen::Vector3d biased_step(1.1, 0.0, 0.0524);  // the odometry's reading of a true (1, 0, 0)
  for (int k = 0; k <= 2; ++k) {
    const TimeStamp t = TimeStamp::fromSeconds(k);
    if (est.process<"odom">(t, k == 0 ? Eigen::Vector3d::Zero() : biased_step) != motion::Status::kOk) return 1;
    const auto obs = observe(Eigen::Vector2d(k, 0.0));
    if (est.process<"rb">(t, std::span<const RangeBearingObservation>(obs)) != motion::Status::kOk) return 1;
  }
  PoseMeasurement<Space2d> fix{.p = Eigen::Vector2d(2.0, 0.0), .R = lie::SO2d::identity(), .covariance = {}};
  fix.covariance.diagonal() << 0.1 * 0.1, 0.1 * 0.1, 0.05 * 0.05;
  if (est.process<"fix">(TimeStamp::fromSeconds(2), fix) != motion::Status::kOk) return 1;

  const auto check = est.tree().check();
  if (!check.ok()) {
    for (const auto& p : check.problems) std::cerr << p << '\n';
    return 1;
  }
  std::cout << "=== before solving ===\n";
  tree::print(std::cout, est.tree(), {.depth = 4, .states = true, .constrained_by = true});
  report(est);

  const SolveReport r = est.solve();
  std::cout << "\n" << r.brief << "\n\n=== after solving ===\n";
  tree::print(std::cout, est.tree(), {.depth = 4, .states = true});
  report(est);
  std::cout << "\ndata, by processor:\n" << describe(est.health());
  return r.solved ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "hello_wolfpack: " << e.what() << '\n';
  return 2;
}
