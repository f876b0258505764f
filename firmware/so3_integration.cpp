// so3_integration.cpp — the firmware harness's demonstration: integrate a rotation on the board.
//
// 200 steps of a fixed, smooth gyro sequence (dt = 5 ms) are integrated with lie::SO3::plus,
// R_k+1 = R_k ⊕ (ω_k − b)·dt, together with the Jacobian of the final rotation w.r.t. the gyro bias b,
// J_R_b ← J_R_R · J_R_b − J_R_τ · dt (right convention, docs/conventions.md). It prints the final
// quaternion and that Jacobian. The host build (double) is the reference; the board build (float,
// WOLFPACK_DEMO_SCALAR=float) must print the same within tolerance — see
// wolfpack_add_firmware_test(... EXPECTED_OUTPUT_FROM ...) in firmware/CMakeLists.txt. Under ICOUNT the
// board also reports instructions per integration step as a '#' note line.
#include <wolfpack/lie/so3.hpp>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>

#ifdef WOLFPACK_FIRMWARE
#include "wolfpack_fw.h"
#endif

#ifndef WOLFPACK_DEMO_SCALAR
#define WOLFPACK_DEMO_SCALAR double
#endif

namespace {

using S = WOLFPACK_DEMO_SCALAR;
using SO3 = wolfpack::lie::SO3<S>;
constexpr int kSteps = 200;

struct Result {
  SO3 R;
  SO3::Jacobian J_R_b;
};

// Gyro sample k [rad/s]: a smooth, non-planar sequence, so the rotation's axis wanders.
SO3::Tangent gyro(int k) {
  const S t = S(k) * S(0.005);
  return SO3::Tangent(S(0.8) * std::sin(S(3) * t), S(-0.5) + S(0.3) * std::cos(S(2) * t), S(1.2) * t);
}

Result integrate(const SO3::Tangent& bias) {
  const S dt = S(0.005);
  Result r{SO3::identity(), SO3::Jacobian::Zero()};
  SO3::Jacobian J_R_R, J_R_tau;
  for (int k = 0; k < kSteps; ++k) {
    r.R = r.R.plus((gyro(k) - bias) * dt, &J_R_R, &J_R_tau);
    r.J_R_b = J_R_R * r.J_R_b - J_R_tau * dt;
  }
  return r;
}

}  // namespace

int main() {
  const SO3::Tangent bias(S(0.01), S(-0.02), S(0.005));
#ifdef WOLFPACK_FW_ICOUNT
  wolfpack_fw_counter_start();
  const uint32_t t0 = wolfpack_fw_ticks();
#endif
  const Result r = integrate(bias);
#ifdef WOLFPACK_FW_ICOUNT
  const uint32_t instructions = wolfpack_fw_instructions_since(t0);
  std::printf("# %d steps of SO3 plus with both Jacobians + bias Jacobian update: %lu instructions, %lu per step\n",
              kSteps, static_cast<unsigned long>(instructions), static_cast<unsigned long>(instructions / kSteps));
#endif
  const auto& q = r.R.coeffs();  // x y z w
  std::printf("q_xyzw %.7f %.7f %.7f %.7f\n", double(q(0)), double(q(1)), double(q(2)), double(q(3)));
  for (int i = 0; i < 3; ++i)
    std::printf("J_R_b row %d %.6f %.6f %.6f\n", i, double(r.J_R_b(i, 0)), double(r.J_R_b(i, 1)),
                double(r.J_R_b(i, 2)));
  // The quaternion stays unit (the group's invariant) after 200 compositions in this scalar type.
  const double norm_error = std::fabs(double(q.norm()) - 1.0);
  std::printf("# |q| - 1 = %.3g\n", norm_error);
  return norm_error < 1e-5 ? 0 : 1;
}
