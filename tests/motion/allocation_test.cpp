// Zero heap allocations per sample after construction: a counting global operator new.
#include "motion/model_fixtures.hpp"

#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>

namespace {
std::atomic<long> g_allocations{0};

// Every replaceable form of operator new counts and allocates with malloc (aligned_alloc for
// over-aligned types), and every operator delete frees: one allocator for all forms, so a sanitizer
// sees matching pairs whichever form the standard library or Catch2 picks.
void* counted(std::size_t n, std::size_t align = 0) noexcept {
  ++g_allocations;
  if (n == 0) n = 1;
  if (align > alignof(std::max_align_t)) return std::aligned_alloc(align, (n + align - 1) / align * align);
  return std::malloc(n);
}
void* countedOrThrow(std::size_t n, std::size_t align = 0) {
  if (void* p = counted(n, align)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return countedOrThrow(n); }
void* operator new[](std::size_t n) { return countedOrThrow(n); }
void* operator new(std::size_t n, std::align_val_t a) { return countedOrThrow(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return countedOrThrow(n, static_cast<std::size_t>(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted(n); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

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

  const long before = g_allocations.load();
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
  const long after = g_allocations.load();
  CHECK(std::isfinite(r.norm()));
  CHECK(after - before == 0);
}
