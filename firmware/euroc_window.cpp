// euroc_window.cpp — a whole IMU + position-fix estimator on the microcontroller: EuRoC V1_01's real IMU
// and synthesized 5 Hz fixes (euroc_table.h, compiled into the image) through
// solver::tiny::ImuFixWindow<S, 10> — 10 keyframes, marginalized, one Gauss–Newton solve per fix.
//
// Built for the board (float) and for the host (float: the reference the board's output is compared
// with; double: WOLFPACK_DEMO_SCALAR=double, to see what float costs). Prints every 50th keyframe
// (time, position, heading) and the run's errors against the ground truth: online (the newest
// keyframe after each solve, at the fix's stamp), as each keyframe leaves the window, and the heading.
// The first gyro bias prior comes from the run's rest at the start (motion/models/imu_rest.hpp).
// Under ICOUNT the board adds '#' notes: instructions per IMU sample and per fix (mean, max), the stack
// high-water mark of the loop and the estimator's RAM; from those, the share of a 168 MHz M4F that a
// 200 Hz IMU + 5 Hz fix estimator needs. On the host a '#' note gives the wall time per fix (median,
// p99) and of the whole run.
// Exit code 1 if a sample or a fix is refused or a marginalization lost its prior (the stream is clean).
#include <wolfpack/motion/models/imu_rest.hpp>
#include <wolfpack/solver/tiny/imu_fix_window.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "euroc_table.h"

#ifdef WOLFPACK_FIRMWARE
#include "wolfpack_fw.h"
#else
#include <algorithm>
#include <chrono>
#include <vector>
#endif

#ifndef WOLFPACK_DEMO_SCALAR
#define WOLFPACK_DEMO_SCALAR float
#endif

namespace {

using namespace wolfpack;
using S = WOLFPACK_DEMO_SCALAR;
constexpr std::size_t kWindow = 10;
using Window = solver::tiny::ImuFixWindow<S, kWindow, 64>;
using V3 = Eigen::Matrix<S, 3, 1>;
using wolfpack_fw::kEurocFixes;
using wolfpack_fw::kEurocHeader;
using wolfpack_fw::kEurocImu;

Window::Params params() {
  Window::Params p;
  p.imu.acc_noise = S(kEurocHeader.acc_noise);
  p.imu.gyro_noise = S(kEurocHeader.gyro_noise);
  p.imu.acc_drift = S(kEurocHeader.acc_drift);
  p.imu.gyro_drift = S(kEurocHeader.gyro_drift);
  p.lever = V3(S(kEurocHeader.lever[0]), S(kEurocHeader.lever[1]), S(kEurocHeader.lever[2]));
  return p;
}

Window g_window(params());  // static storage, as firmware holds it

// Heading error [deg] between two orientations (the rotation of the x axis about z).
double yawErrorDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Vector3d x = (a * b.conjugate()) * Eigen::Vector3d::UnitX();
  return std::abs(std::atan2(x.y(), x.x())) * 180.0 / 3.14159265358979323846;
}
Eigen::Quaterniond trueQ(const wolfpack_fw::EurocFixRow& f) {
  return Eigen::Quaterniond(double(f.q_true[3]), double(f.q_true[0]), double(f.q_true[1]), double(f.q_true[2]));
}
// The IMU position of a keyframe at its fix's stamp: p + v δt.
Eigen::Vector3d atFix(const Window::Keyframe& k) { return (k.x.p() + k.fix_dt * k.x.v()).template cast<double>(); }
Eigen::Vector3d truthP(const wolfpack_fw::EurocFixRow& f) { return Eigen::Vector3d(f.p_true[0], f.p_true[1], f.p_true[2]); }

std::uint32_t g_kf_fix[kWindow];  // the fix row of each keyframe in the window (mirrors its order)

}  // namespace

int main() {
  const auto& H = kEurocHeader;
  const TimeStamp t0 = TimeStamp::fromNanoseconds(kEurocImu[0].t_ns);
  motion::NavState<S> x0(V3(S(H.p0[0]), S(H.p0[1]), S(H.p0[2])), V3(S(H.v0[0]), S(H.v0[1]), S(H.v0[2])),
                         lie::SO3<S>(Eigen::Quaternion<S>(S(H.q0[3]), S(H.q0[0]), S(H.q0[1]), S(H.q0[2])).normalized()));
  // V1_01 starts at rest: the gyroscope's mean there is the first gyro bias prior, fused with the
  // parameters' (as the host example does by default).
  motion::ImuRest<S> rest;
  for (std::uint32_t k = 0; k < H.imu_count; ++k) {
    Window::Data u;
    for (int i = 0; i < 6; ++i) u(i) = S(kEurocImu[k].u[i]);
    if (rest.add(TimeStamp::fromNanoseconds(kEurocImu[k].t_ns), u) != motion::RestState::kCollecting) break;
  }
  Window::Bias b0 = Window::Bias::Zero();
  Window::BlockVec sigma0 = params().first_sigma;
  if (rest.close() == motion::RestState::kRest) {
    const auto gyro = rest.updateGyroPrior({b0.tail<3>(), sigma0.tail<3>()});
    b0.tail<3>() = gyro.mean;
    sigma0.tail<3>() = gyro.sigma;
  }
  std::printf("start at rest: %s, %.3f s; gyro bias prior %.5f %.5f %.5f sigma %.5f %.5f %.5f\n", motion::toString(rest.state()),
              (rest.end() - rest.begin()).seconds(), double(b0(3)), double(b0(4)), double(b0(5)), double(sigma0(12)),
              double(sigma0(13)), double(sigma0(14)));
  g_window.start(t0, x0, b0, sigma0);
  int refused_imu = 0, refused_fix = 0, used = 0;
  double sq_online = 0, sq_leaving = 0, sq_yaw = 0;
  int n_leaving = 0, iterations = 0;
  std::uint32_t fix = 0;
  while (fix < H.fix_count && kEurocFixes[fix].t_ns < kEurocImu[0].t_ns) ++fix;  // before the IMU: none here
#ifndef WOLFPACK_FIRMWARE
  using Clock = std::chrono::steady_clock;
  std::vector<double> fix_us;
  fix_us.reserve(H.fix_count);
  const Clock::time_point run_start = Clock::now();
#endif
#ifdef WOLFPACK_FW_ICOUNT
  wolfpack_fw_counter_start();
  std::uint64_t instr_imu = 0, instr_fix = 0;
  std::uint32_t instr_fix_max = 0;
  const std::uintptr_t sp = wolfpack_fw_stack_paint();
#endif
  for (std::uint32_t k = 0; k < H.imu_count; ++k) {
#ifdef WOLFPACK_FW_ICOUNT
    std::uint32_t t_start = 0;
#endif
    if (k > 0) {  // sample 0 is the start keyframe's stamp
      const auto& row = kEurocImu[k];
      Window::Data u;
      u << S(row.u[0]), S(row.u[1]), S(row.u[2]), S(row.u[3]), S(row.u[4]), S(row.u[5]);
#ifdef WOLFPACK_FW_ICOUNT
      t_start = wolfpack_fw_ticks();
#endif
      refused_imu += g_window.addImu(TimeStamp::fromNanoseconds(row.t_ns), u) != motion::Status::kOk;
#ifdef WOLFPACK_FW_ICOUNT
      instr_imu += wolfpack_fw_instructions_since(t_start);
#endif
    }
    const std::int64_t next_ns = k + 1 < H.imu_count ? kEurocImu[k + 1].t_ns : INT64_MAX;
    for (; fix < H.fix_count && kEurocFixes[fix].t_ns < next_ns; ++fix) {
      const auto& f = kEurocFixes[fix];
      const std::size_t marginalized = g_window.marginalized();
      const Window::Keyframe leaving = g_window.keyframe(0);
      const std::uint32_t leaving_fix = g_kf_fix[0];
#ifdef WOLFPACK_FW_ICOUNT
      t_start = wolfpack_fw_ticks();
#endif
#ifndef WOLFPACK_FIRMWARE
      const Clock::time_point fix_start = Clock::now();
#endif
      const solver::tiny::FixResult r = g_window.addFix(TimeStamp::fromNanoseconds(f.t_ns), V3(S(f.z[0]), S(f.z[1]), S(f.z[2])),
                                                        S(H.sigma));
#ifndef WOLFPACK_FIRMWARE
      fix_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - fix_start).count());
#endif
#ifdef WOLFPACK_FW_ICOUNT
      const std::uint32_t n = wolfpack_fw_instructions_since(t_start);
      instr_fix += n;
      if (n > instr_fix_max) instr_fix_max = n;
#endif
      if (r != solver::tiny::FixResult::kOk) {
        if (refused_fix++ == 0) std::printf("fix %u refused: %s\n", unsigned(fix), solver::tiny::toString(r));
        continue;
      }
      if (g_window.marginalized() > marginalized) {  // the oldest keyframe left with this estimate
        if (leaving.fix_sigma > S(0)) {
          sq_leaving += (atFix(leaving) - truthP(kEurocFixes[leaving_fix])).squaredNorm();
          ++n_leaving;
        }
        for (std::size_t i = 0; i + 1 < kWindow; ++i) g_kf_fix[i] = g_kf_fix[i + 1];
      }
      g_kf_fix[g_window.size() - 1] = fix;
      iterations += g_window.lastSolve().iterations;
      const Window::Keyframe& kf = g_window.newest();
      const double e = (atFix(kf) - truthP(f)).norm();
      const double yaw = yawErrorDeg(Eigen::Quaterniond(kf.x.R.rotation().template cast<double>()), trueQ(f));
      sq_online += e * e;
      sq_yaw += yaw * yaw;
      if (used++ % 50 == 0) {
        const Eigen::Vector3d p = atFix(kf);
        std::printf("kf %d t %.3f p %.4f %.4f %.4f err %.4f yaw_err %.3f\n", used - 1,
                    double(f.t_ns - kEurocImu[0].t_ns) * 1e-9, p.x(), p.y(), p.z(), e, yaw);
      }
    }
  }
#ifdef WOLFPACK_FW_ICOUNT
  const std::uintptr_t stack_used = sp - wolfpack_fw_stack_deepest();
#endif
#ifndef WOLFPACK_FIRMWARE
  const double run_s = std::chrono::duration<double>(Clock::now() - run_start).count();
  std::sort(fix_us.begin(), fix_us.end());
  std::printf("# host, %s: per fix (keyframe + solve) median %.0f us, p99 %.0f us; the whole %.0f s run %.3f s\n",
              sizeof(S) == 4 ? "float" : "double", fix_us[fix_us.size() / 2], fix_us[fix_us.size() * 99 / 100],
              double(kEurocImu[H.imu_count - 1].t_ns - kEurocImu[0].t_ns) * 1e-9, run_s);
#endif
  const Window::Keyframe& last = g_window.newest();
  std::printf("fixes used %d, refused %d; IMU samples refused %d; keyframes marginalized %u (priors reset %u); "
              "Gauss-Newton steps per solve %.2f\n",
              used, refused_fix, refused_imu, unsigned(g_window.marginalized()), unsigned(g_window.priorResets()),
              double(iterations) / used);
  std::printf("online RMSE %.4f m, as keyframes leave %.4f m, heading RMSE %.3f deg\n", std::sqrt(sq_online / used),
              std::sqrt(sq_leaving / n_leaving), std::sqrt(sq_yaw / used));
  std::printf("final bias acc %.4f %.4f %.4f gyro %.5f %.5f %.5f\n", double(last.b(0)), double(last.b(1)),
              double(last.b(2)), double(last.b(3)), double(last.b(4)), double(last.b(5)));
#ifdef WOLFPACK_FW_ICOUNT
  const double per_imu = double(instr_imu) / double(H.imu_count - 1), per_fix = double(instr_fix) / double(used + refused_fix);
  std::printf("# ImuFixWindow<float, %u>: %.0f instructions per IMU sample, per fix (keyframe + solve) %.0f mean, %lu max\n",
              unsigned(kWindow), per_imu, per_fix, static_cast<unsigned long>(instr_fix_max));
  std::printf("# 200 Hz IMU + 5 Hz fixes: %.2f M instructions/s, %.1f %% of a 168 MHz M4F at one instruction per cycle\n",
              (200 * per_imu + 5 * per_fix) * 1e-6, (200 * per_imu + 5 * per_fix) / 168e6 * 100);
  std::printf("# stack high-water %lu bytes; the estimator object %lu bytes (static)\n",
              static_cast<unsigned long>(stack_used), static_cast<unsigned long>(sizeof(Window)));
#endif
  return refused_imu == 0 && refused_fix == 0 && g_window.priorResets() == 0 ? 0 : 1;
}
