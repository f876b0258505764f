// Zero heap allocations per sample after construction: a counting global operator new.
#include "motion/model_fixtures.hpp"

#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include "support/counting_allocator.hpp"  // this executable's global operator new (one TU only)

using namespace wolfpack;
using namespace wolfpack::test;

TEST_CASE("motion: no heap allocation per sample, per query, per split or per factor evaluation", "[motion][allocation]") {
  using Fx = Fixture<motion::Imu>;
  using Pre = motion::Preintegrator<motion::Imu, double, 2048>;
  auto pre = std::make_unique<Pre>(Fx::model<double>());  // construction may allocate (here: the object itself)
  auto first = std::make_unique<Pre>(Fx::model<double>());
  Rng rng(2);
  std::vector<Pre::Data> us;
  for (int k = 0; k < 2000; ++k) us.push_back(Fx::data(rng));
  const auto x0 = Pre::State::identity();

  const auto before = test::heap::snapshot();
  pre->reset(TimeStamp::fromSeconds(1.0), Fx::calib());
  Pre::State x;
  for (int k = 0; k < 2000; ++k) {
    const TimeStamp t = TimeStamp::fromNanoseconds(1'000'000'000 + (k + 1) * 5'000'000LL);
    REQUIRE(pre->integrate(t, us[k]) == motion::Status::kOk);
    x = pre->state(x0);
  }
  REQUIRE(pre->state(x0, TimeStamp::fromSeconds(5.0), x) == motion::Status::kOk);
  REQUIRE(pre->split(TimeStamp::fromSeconds(6.0), *first) == motion::Status::kOk);
  (void)pre->updateCalibration(Fx::calib() * 1.5, 1e-6);
  const motion::MotionFactor<motion::Imu<double>> f(pre->model(), first->result());
  motion::MotionFactor<motion::Imu<double>>::J_res_state J_xi, J_xj;
  motion::MotionFactor<motion::Imu<double>>::J_res_calib J_ci, J_cj;
  const auto r = f.residual(x0, x, Fx::calib(), Fx::calib(), &J_xi, &J_xj, &J_ci, &J_cj);
  const auto after = test::heap::snapshot();
  CHECK(std::isfinite(r.norm()));
  CHECK((after - before).allocations == 0);
}
