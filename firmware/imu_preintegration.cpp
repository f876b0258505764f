// imu_preintegration.cpp — IMU pre-integration on the microcontroller, board (float) against host (double).
//
// A fixed, deterministic IMU stream — 400 samples at 200 Hz of a closed-form motion (position and
// yaw/roll angles are sums of sines, so the accelerometer reads gravity plus a varying acceleration and
// the gyro a varying body rate), plus constant biases — is pre-integrated by
// motion::Preintegrator<motion::Imu, S, 64> with covariance and bias Jacobian, the biases being its
// calibration. A keyframe every 50 samples (0.25 s): the buffer is reset, so 64 entries suffice and the
// pre-integrator is ~5.5 KB of RAM in float. After each keyframe the program prints Δp, Δv, Δq, the
// standard deviations of a few delta components (from the covariance diagonal) and entries of J_Δ_c.
// The host build (double, firmware/CMakeLists.txt) is the reference the board's output is compared with.
//
// Self-checks (exit code 1 on failure, both builds): the delta against the closed-form relative motion
// (discretisation error only, since the calibration equals the true biases; bounds at the end), a Track::kDelta
// pre-integrator gives the same delta, and no integrate() call is refused.
// Under ICOUNT the board reports, as '#' notes (not compared): instructions per sample with covariance
// and Jacobian (Track::kAll) and delta only (Track::kDelta), and the stack high-water mark of the
// integrate() loop (the stack below the caller is painted, then scanned).
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstdio>

#ifdef WOLFPACK_FIRMWARE
#include "wolfpack_fw.h"
#endif

#ifndef WOLFPACK_DEMO_SCALAR
#define WOLFPACK_DEMO_SCALAR double
#endif

namespace {

namespace motion = wolfpack::motion;
using wolfpack::Duration;
using wolfpack::TimeStamp;
using S = WOLFPACK_DEMO_SCALAR;
constexpr int kSamples = 400;
constexpr int kPerKeyframe = 50;
constexpr std::size_t kCapacity = 64;
constexpr std::int64_t kDtNs = 5'000'000;  // 200 Hz
using Pre = motion::Preintegrator<motion::Imu, S, kCapacity>;
using PreDelta = motion::Preintegrator<motion::Imu, S, kCapacity, motion::Track::kDelta>;
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

// --- the closed-form motion, always in double (the same input on the board and on the host) --------
const V3 kGravity(0, 0, -9.81);
const V3 kBiasAcc(0.12, -0.08, 0.05);
const V3 kBiasGyro(0.01, -0.015, 0.02);

M3 rotX(double a) {
  M3 R;
  R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return R;
}
M3 rotZ(double a) {
  M3 R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}
// R(t) = Rz(ψ) Rx(φ), ψ = 0.6 sin 1.3t + 0.4t, φ = 0.3 sin 2.1t;  p(t) = (1.5 sin 0.9t, 0.8(1 − cos 1.1t), 0.3 sin 1.7t).
M3 rotation(double t) { return rotZ(0.6 * std::sin(1.3 * t) + 0.4 * t) * rotX(0.3 * std::sin(2.1 * t)); }
V3 position(double t) { return V3(1.5 * std::sin(0.9 * t), 0.8 * (1 - std::cos(1.1 * t)), 0.3 * std::sin(1.7 * t)); }
V3 velocity(double t) {
  return V3(1.35 * std::cos(0.9 * t), 0.88 * std::sin(1.1 * t), 0.51 * std::cos(1.7 * t));
}
V3 acceleration(double t) {
  return V3(-1.215 * std::sin(0.9 * t), 0.968 * std::cos(1.1 * t), -0.867 * std::sin(1.7 * t));
}
// ω_b = Rx(φ)ᵀ (0, 0, ψ̇) + (φ̇, 0, 0).
V3 bodyRate(double t) {
  const double psi_dot = 0.78 * std::cos(1.3 * t) + 0.4, phi_dot = 0.63 * std::cos(2.1 * t);
  return rotX(0.3 * std::sin(2.1 * t)).transpose() * V3(0, 0, psi_dot) + V3(phi_dot, 0, 0);
}
// Sample k (stamped t_k, applied over (t_{k-1}, t_k]) is the sensor at the interval's midpoint.
Pre::Data sample(int k) {
  const double t = (double(k) - 0.5) * double(kDtNs) * 1e-9;
  const V3 f = rotation(t).transpose() * (acceleration(t) - kGravity) + kBiasAcc;  // specific force + bias
  const V3 w = bodyRate(t) + kBiasGyro;
  Pre::Data u;
  u << f.cast<S>(), w.cast<S>();
  return u;
}

// The Δ of a keyframe interval from the closed form: (R_iᵀ(p_j − p_i − v_i T − ½gT²), R_iᵀ(v_j − v_i − gT), R_iᵀR_j).
motion::NavState<double> trueDelta(double ti, double tj) {
  const double T = tj - ti;
  const M3 Rt = rotation(ti).transpose();
  return motion::NavState<double>(
      Rt * (position(tj) - position(ti) - velocity(ti) * T - 0.5 * T * T * kGravity),
      Rt * (velocity(tj) - velocity(ti) - kGravity * T), wolfpack::lie::SO3d(M3(Rt * rotation(tj))));
}

Pre g_pre;             // static storage, as firmware would hold it (~5.5 KB in float)
PreDelta g_pre_delta;  // the same stream, delta only
Pre::Data g_samples[kPerKeyframe];

}  // namespace

int main() {
  Pre::Calib calib;
  calib << kBiasAcc.cast<S>(), kBiasGyro.cast<S>();
  const TimeStamp t0 = TimeStamp::fromSeconds(10.0);
  const Duration dt = Duration::fromNanoseconds(kDtNs);
  int failures = 0;
  double worst_p = 0, worst_v = 0, worst_th = 0, worst_kdelta = 0;
#ifdef WOLFPACK_FW_ICOUNT
  wolfpack_fw_counter_start();
  std::uint64_t instr_all = 0, instr_delta = 0;
  std::uintptr_t stack_used = 0;
#endif

  for (int kf = 0; kf * kPerKeyframe < kSamples; ++kf) {
    const int k0 = kf * kPerKeyframe;
    const TimeStamp t_kf = t0 + dt * k0;
    for (int i = 0; i < kPerKeyframe; ++i) g_samples[i] = sample(k0 + i + 1);
    g_pre.reset(t_kf, calib);
    g_pre_delta.reset(t_kf, calib);

    int refused = 0;
#ifdef WOLFPACK_FW_ICOUNT
    const std::uintptr_t sp = wolfpack_fw_stack_paint();
    std::uint32_t t_start = wolfpack_fw_ticks();
#endif
    for (int i = 0; i < kPerKeyframe; ++i)
      refused += g_pre.integrate(t_kf + dt * (i + 1), g_samples[i]) != motion::Status::kOk;
#ifdef WOLFPACK_FW_ICOUNT
    instr_all += wolfpack_fw_instructions_since(t_start);
    const std::uintptr_t deepest = wolfpack_fw_stack_deepest();
    if (sp - deepest > stack_used) stack_used = sp - deepest;
    t_start = wolfpack_fw_ticks();
#endif
    for (int i = 0; i < kPerKeyframe; ++i)
      refused += g_pre_delta.integrate(t_kf + dt * (i + 1), g_samples[i]) != motion::Status::kOk;
#ifdef WOLFPACK_FW_ICOUNT
    instr_delta += wolfpack_fw_instructions_since(t_start);
#endif
    failures += refused != 0;

    const motion::PreintegratedMotion<Pre::Model> m = g_pre.result();
    const auto& D = m.delta;
    const auto& q = D.R.coeffs();  // x y z w
    std::printf("kf %d dp %.7f %.7f %.7f dv %.7f %.7f %.7f dq %.7f %.7f %.7f %.7f\n", kf, double(D.p()(0)),
                double(D.p()(1)), double(D.p()(2)), double(D.v()(0)), double(D.v()(1)), double(D.v()(2)),
                double(q(0)), double(q(1)), double(q(2)), double(q(3)));
    // Standard deviations in mm, mm/s and mrad (the variances are 1e-8 .. 1e-6 in SI units).
    const auto& Q = m.covariance;
    std::printf("kf %d sigma_p_mm %.6f %.6f sigma_v_mm_s %.6f %.6f sigma_th_mrad %.6f %.6f\n", kf,
                1e3 * std::sqrt(double(Q(0, 0))), 1e3 * std::sqrt(double(Q(2, 2))), 1e3 * std::sqrt(double(Q(3, 3))),
                1e3 * std::sqrt(double(Q(5, 5))), 1e3 * std::sqrt(double(Q(6, 6))), 1e3 * std::sqrt(double(Q(8, 8))));
    // J_Δ_c, rows (p, v, θ) × cols (b_a, b_g): diagonal terms (≈ −½T², −T, −T) and rotation couplings.
    const auto& J = m.J_delta_calib;
    std::printf("kf %d J_p_ba %.6f J_p_bg %.6f J_v_ba %.6f J_v_bg %.6f %.6f J_th_bg %.6f %.6f\n", kf,
                double(J(0, 0)), double(J(1, 5)), double(J(3, 0)), double(J(3, 4)), double(J(4, 3)),
                double(J(6, 3)), double(J(8, 5)));

    // Against the closed form (T = 0.25 s, a midpoint-sampled 200 Hz stream: errors are O(dt²)).
    const double ti = (t_kf - t0).seconds(), tj = (g_pre.last() - t0).seconds();
    const Eigen::Matrix<double, 9, 1> e = D.template cast<double>().minus(trueDelta(ti, tj));
    worst_p = std::fmax(worst_p, e.head<3>().norm());
    worst_v = std::fmax(worst_v, e.segment<3>(3).norm());
    worst_th = std::fmax(worst_th, e.tail<3>().norm());
    worst_kdelta = std::fmax(worst_kdelta, double(g_pre_delta.delta().minus(D).norm()));
  }

  std::printf("# vs closed-form motion, worst over keyframes: |dp err| %.3g m, |dv err| %.3g m/s, |dth err| %.3g rad;"
              " Track::kDelta vs kAll delta %.3g\n", worst_p, worst_v, worst_th, worst_kdelta);
#ifdef WOLFPACK_FW_ICOUNT
  std::printf("# Imu<float> integrate(), Capacity %u: %lu instructions/sample with covariance + J_delta_calib "
              "(Track::kAll), %lu delta only (Track::kDelta), over %d samples\n",
              unsigned(kCapacity), static_cast<unsigned long>(instr_all / kSamples),
              static_cast<unsigned long>(instr_delta / kSamples), kSamples);
  std::printf("# stack high-water of the integrate() loop: %lu bytes; Preintegrator<Imu, float, %u> object: %lu bytes\n",
              static_cast<unsigned long>(stack_used), unsigned(kCapacity), static_cast<unsigned long>(sizeof(Pre)));
#endif
  // Bounds, from the discretisation: Imu's δ = (½a dt², a dt, Exp(ω dt)) rotates the whole sample by the
  // rotation at the start of its interval (Forster et al. eq. 33), dropping ½ [ω]× a dt² per sample. With
  // the accelerometer dominated by gravity, |ω| ≈ 0.5 rad/s, that is ½ dt |ω × a| T ≈ 3e-3 m/s in Δv
  // over T = 0.25 s (measured 3.7e-3) and ≈ 5e-4 m in Δp; the gyro path is midpoint-exact (1e-6 rad).
  // A wrong sign of one bias shows as ≥ 6e-2 m/s or 1e-2 rad, a missing gravity as 2.5 m/s.
  if (worst_p > 2e-3 || worst_v > 1e-2 || worst_th > 1e-4) ++failures;
  if (worst_kdelta > 1e-5) ++failures;
  return failures == 0 ? 0 : 1;
}
