// motion_models.cpp — each motion model on the Cortex-M4F, in float: executed instructions per sample,
// code size, RAM and stack. firmware/CMakeLists.txt builds it once per model (WOLFPACK_FW_MODEL = 1..5)
// and once with none (0): the baseline, the same program without the pre-integrator. A model's code
// size is text(model) − text(baseline): everything the model makes the linker keep (its
// Preintegrator<M, float, 64> with integrate(), reset() and result(), and the libm functions it
// calls), nothing of the harness, printf or the stream generator.
//
// The stream is generated on the board (float, closed-form sines at the model's usual rate) before
// each keyframe's measured loop: 6 keyframes of 50 samples, integrate() with covariance and
// calibration Jacobian (Track::kAll). The program fails (exit 1) if a sample is refused or the result
// is not finite. Output: '#' notes only (the IMU's host comparison is imu_preintegration.cpp's).
#include <wolfpack/motion/preintegrator.hpp>
#if WOLFPACK_FW_MODEL == 1
#include <wolfpack/motion/models/imu.hpp>
#elif WOLFPACK_FW_MODEL == 2 || WOLFPACK_FW_MODEL == 3
#include <wolfpack/motion/models/odom2d.hpp>
#elif WOLFPACK_FW_MODEL == 4
#include <wolfpack/motion/models/odom3d.hpp>
#elif WOLFPACK_FW_MODEL == 5
#include <wolfpack/motion/models/diffdrive.hpp>
#endif

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "wolfpack_fw.h"

namespace {

namespace motion = wolfpack::motion;
using wolfpack::Duration;
using wolfpack::TimeStamp;
constexpr int kKeyframes = 6, kPerKeyframe = 50;
constexpr std::size_t kCapacity = 64;

// Six smooth channels (the benchmarks' streams): forward speed, two small lateral terms, three rates.
void channels(float t, float c[6]) {
  c[0] = 0.5f + 0.2f * std::sin(0.1f * t);
  c[1] = 0.02f * std::sin(t);
  c[2] = 0.01f * std::cos(0.3f * t);
  c[3] = 0.05f * std::sin(0.2f * t);
  c[4] = 0.03f * std::cos(0.4f * t);
  c[5] = 0.3f * std::sin(0.05f * t);
}

#if WOLFPACK_FW_MODEL == 1
const char* const kName = "Imu";
constexpr std::int64_t kDtNs = 5'000'000;  // 200 Hz
using Pre = motion::Preintegrator<motion::Imu, float, kCapacity>;
Pre makePre() {
  motion::ImuParams<float> p;
  return Pre(motion::Imu<float>(p));
}
Pre::Calib calib() { return (Pre::Calib() << 0.05f, -0.02f, 0.08f, 0.002f, -0.001f, 0.003f).finished(); }
Pre::Data data(const float c[6], float) {  // specific force (gravity + a little) and body rates
  return (Pre::Data() << c[1], c[2], 9.81f + c[3], c[3], c[4], c[5]).finished();
}
#elif WOLFPACK_FW_MODEL == 2
const char* const kName = "Odom2d";
constexpr std::int64_t kDtNs = 10'000'000;  // 100 Hz
using Pre = motion::Preintegrator<motion::Odom2d, float, kCapacity>;
Pre makePre() { return Pre(motion::Odom2d<float>()); }
Pre::Calib calib() { return Pre::Calib(); }
Pre::Data data(const float c[6], float dt) { return Pre::Data(c[0] * dt, c[1] * dt, c[5] * dt); }
#elif WOLFPACK_FW_MODEL == 3
const char* const kName = "Odom2dTwist";
constexpr std::int64_t kDtNs = 14'285'714;  // 70 Hz
using Pre = motion::Preintegrator<motion::Odom2dTwist, float, kCapacity>;
Pre makePre() { return Pre(motion::Odom2dTwist<float>()); }
Pre::Calib calib() { return Pre::Calib(); }
Pre::Data data(const float c[6], float) { return Pre::Data(c[0], c[5]); }
#elif WOLFPACK_FW_MODEL == 4
const char* const kName = "Odom3d";
constexpr std::int64_t kDtNs = 10'000'000;  // 100 Hz
using Pre = motion::Preintegrator<motion::Odom3d, float, kCapacity>;
Pre makePre() { return Pre(motion::Odom3d<float>()); }
Pre::Calib calib() { return Pre::Calib(); }
Pre::Data data(const float c[6], float dt) {
  return (Pre::Data() << c[0] * dt, c[1] * dt, c[2] * dt, c[3] * dt, c[4] * dt, c[5] * dt).finished();
}
#elif WOLFPACK_FW_MODEL == 5
const char* const kName = "DiffDrive";
constexpr std::int64_t kDtNs = 10'000'000;  // 100 Hz
using Pre = motion::Preintegrator<motion::DiffDrive, float, kCapacity>;
Pre makePre() { return Pre(motion::DiffDrive<float>()); }
Pre::Calib calib() { return Pre::Calib(0.1f, 0.1f, 0.5f); }  // wheel radii, separation
Pre::Data data(const float c[6], float dt) {  // wheel angle increments
  return Pre::Data((c[0] - 0.25f * c[5]) / 0.1f * dt, (c[0] + 0.25f * c[5]) / 0.1f * dt);
}
#else
const char* const kName = "baseline";
constexpr std::int64_t kDtNs = 10'000'000;
#endif

#if WOLFPACK_FW_MODEL != 0
Pre g_pre = makePre();  // static storage, as firmware would hold it
Pre::Data g_samples[kPerKeyframe];
#else
float g_samples[kPerKeyframe][6];
#endif
volatile float g_sink;  // keeps the baseline's stream (and the results) from being optimized away

}  // namespace

int main() {
  const TimeStamp t0 = TimeStamp::fromSeconds(10.0);
  const Duration dt = Duration::fromNanoseconds(kDtNs);
  const float dt_s = float(kDtNs) * 1e-9f;
  int failures = 0;
  std::uint64_t instructions = 0;
  std::uintptr_t stack_used = 0;
  wolfpack_fw_counter_start();
  for (int kf = 0; kf < kKeyframes; ++kf) {
    const int k0 = kf * kPerKeyframe;
    const TimeStamp t_kf = t0 + dt * k0;
    for (int i = 0; i < kPerKeyframe; ++i) {
      float c[6];
      channels(float(k0 + i + 1) * dt_s, c);
#if WOLFPACK_FW_MODEL != 0
      g_samples[i] = data(c, dt_s);
#else
      for (int j = 0; j < 6; ++j) g_samples[i][j] = c[j];
#endif
    }
#if WOLFPACK_FW_MODEL != 0
    g_pre.reset(t_kf, calib());
#endif
    const std::uintptr_t sp = wolfpack_fw_stack_paint();
    const std::uint32_t t_start = wolfpack_fw_ticks();
    for (int i = 0; i < kPerKeyframe; ++i) {
#if WOLFPACK_FW_MODEL != 0
      failures += g_pre.integrate(t_kf + dt * (i + 1), g_samples[i]) != motion::Status::kOk;
#else
      g_sink = g_samples[i][0] + float((t_kf + dt * (i + 1)).ns() & 1);
#endif
    }
    instructions += wolfpack_fw_instructions_since(t_start);
    const std::uintptr_t deepest = wolfpack_fw_stack_deepest();
    if (sp - deepest > stack_used) stack_used = sp - deepest;
#if WOLFPACK_FW_MODEL != 0
    const auto m = g_pre.result();
    const float check = m.delta.minus(Pre::Delta::identity()).sum() + m.covariance.sum() + m.J_delta_calib.sum();
    failures += !std::isfinite(check);
    g_sink = check;
#endif
  }
#if WOLFPACK_FW_MODEL != 0
  const unsigned long ram = static_cast<unsigned long>(sizeof(Pre));
#else
  const unsigned long ram = 0;
#endif
  std::printf("# model %s: %lu instructions/sample (Track::kAll, float), stack high-water %lu bytes, "
              "Preintegrator<%s, float, %u> %lu bytes\n",
              kName, static_cast<unsigned long>(instructions / (kKeyframes * kPerKeyframe)),
              static_cast<unsigned long>(stack_used), kName, unsigned(kCapacity), ram);
  return failures == 0 ? 0 : 1;
}
