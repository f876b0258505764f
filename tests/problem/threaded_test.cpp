// The Ceres back-end on its own thread: processors keep processing and state(t) keeps answering
// while a solve runs; the estimate arrives by poll() and matches the synchronous solve. Built as
// its own executable so CI can also run it under ThreadSanitizer.
#include "support/time.hpp"

#include "problem/hello_world.hpp"

#include <chrono>
#include <thread>

namespace wolfpack::test {
namespace {
using hello::Estimator;
using hello::World;

struct Run {
  std::size_t solves = 0;
  std::size_t samples_during_solves = 0;  // processed while the back-end was busy
  std::size_t states_during_solves = 0;   // state(t) answered while it was busy
};

// The hello world for `seconds`; with `threaded`, a solve is started at every keyframe and polled
// at every sample; without, solve() runs synchronously at every keyframe.
Run drive(Estimator& est, const World& w, double seconds, bool threaded) {
  Run run;
  std::size_t frames = est.tree().numFrames();
  for (int k = 1; k <= static_cast<int>(seconds * 10); ++k) {
    const double t0 = 0.1 * (k - 1), t1 = 0.1 * k;
    REQUIRE(est.process<"odom">(at(t1), World::increment(t0, t1)) == motion::Status::kOk);
    if (k % 10 == 0) {
      const auto obs = w.observe(t1);
      REQUIRE(est.process<"rb">(at(t1), std::span<const RangeBearingObservation>(obs)) == motion::Status::kOk);
    }
    if (threaded) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));  // data arrives at a pace a solve can keep
      if (est.backend().busy()) {
        ++run.samples_during_solves;
        motion::Pose2<double> x;
        if (est.state(at(t1), x)) ++run.states_during_solves;
      }
      if (est.poll()) ++run.solves;
    }
    if (est.tree().numFrames() != frames) {
      frames = est.tree().numFrames();
      if (threaded) {
        est.startSolve();
      } else {
        est.solve();
        ++run.solves;
      }
    }
  }
  return run;
}

}  // namespace

TEST_CASE("problem: a threaded back-end solves while processing continues, and ends where the synchronous one does",
          "[thread]") {
  World w;
  auto sync_params = hello::params(true);
  auto thread_params = sync_params;
  thread_params.backend.threaded = true;
  Estimator sync(sync_params), threaded(thread_params);
  for (Estimator* e : {&sync, &threaded}) {
    e->tree().sensor<1>().blocks.state.get<key::ExtrinsicP>().setValue(lie::R2d(Eigen::Vector2d(0.3, -0.05)));
    e->process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  }
  const Run rs = drive(sync, w, 20.0, false);
  const Run rt = drive(threaded, w, 20.0, true);
  // Let the last threaded solve land, then one final solve on both.
  while (threaded.backend().busy()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  threaded.poll();
  const SolveReport a = sync.solve();
  const SolveReport b = threaded.solve();  // threaded mode: waits for its own solve
  REQUIRE(a.solved);
  REQUIRE(b.solved);
  CHECK(rs.solves == 20);
  CHECK(rt.solves >= 1);  // at 2 ms per sample, solves of a few ms land during the run
  CHECK(threaded.tree().check().ok());
  // The same data, the same optimum (noise-free: the truth).
  const auto& es = sync.tree().sensor<1>().blocks.state.get<key::ExtrinsicP>().coeffs();
  const auto& et = threaded.tree().sensor<1>().blocks.state.get<key::ExtrinsicP>().coeffs();
  CHECK((es - Eigen::Vector2d(0.2, 0.0)).norm() < 1e-6);
  CHECK((et - Eigen::Vector2d(0.2, 0.0)).norm() < 1e-6);
  for (const auto& [ns, h] : threaded.tree().trajectory()) {
    const auto& f = *threaded.tree().frame(h);
    CHECK((f.blocks.state.get<key::P>().coeffs() - World::pose(f.t.seconds()).p).norm() < 1e-6);
  }
  // Whether samples landed during a solve depends on timing; that they were processed does not:
  // every sample was accepted (REQUIREd above), and any state(t) asked during a solve answered.
  CHECK(rt.states_during_solves == rt.samples_during_solves);
}

TEST_CASE("problem: covariance() waits for a running solve instead of racing it", "[thread]") {
  World w;
  auto p = hello::params(false);
  p.backend.threaded = true;
  Estimator est(p);
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  drive(est, w, 5.0, true);
  est.startSolve();
  Eigen::MatrixXd P;
  const auto first = est.tree().firstFrame();
  REQUIRE(est.backend().covariance(est.tree(), Estimator::TreeT::ref(first), 0, P));  // may overlap the solve
  CHECK(P.rows() == 2);
  CHECK(P(0, 0) > 0);
  CHECK(P(0, 0) < 0.01 * 0.01 * 1.0001);  // the first frame's prior bounds it
  while (!est.poll()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

}  // namespace wolfpack::test
