// embedded_check.cpp — proves the embedded-safe layers compile, and generate code, for the Cortex-M4F.
//
// Built twice by firmware/CMakeLists.txt with the flags of docs/conventions.md (-fno-exceptions
// -fno-rtti -DEIGEN_NO_MALLOC -Os ...), once with WOLFPACK_FW_SCALAR=float and once with double, plus
// -fstack-usage. It includes every embedded-safe public header that exists (the generated
// wolfpack_fw_embedded_headers.hpp, see wolfpack_embedded_headers()), and for every Lie group header
// present it instantiates the whole group API of docs/conventions.md, Jacobians included, inside an
// extern "C" entry point per group (one more for state/'s TimeStamp arithmetic, one per motion model:
// Preintegrator integrate/state/split/join/result/updateCalibration and MotionFactor::residual with every
// Jacobian): code is generated, not just parsed, and each entry point linked alone gives that part's
// flash cost. firmware/size_report.cmake then checks the object references no allocation
// and no exception machinery, has no dynamic stack frames, and reports sizes and the largest frame.
#include "wolfpack_fw_embedded_headers.hpp"

// (Eigen/Core itself includes <sstream>, so only <iostream> — static initializers, cout — is detectable.)
#if defined(_GLIBCXX_IOSTREAM)
#error "an embedded-safe wolfpack header includes <iostream> (printing belongs in *_io.hpp)"
#endif
#if defined(NLOHMANN_JSON_VERSION_MAJOR) || defined(CERES_VERSION_MAJOR)
#error "an embedded-safe wolfpack header includes nlohmann-json or Ceres"
#endif

#include <Eigen/Core>

#include <new>  // placement new only (constructs in static storage; allocates nothing)

#ifndef WOLFPACK_FW_SCALAR
#error "build with -DWOLFPACK_FW_SCALAR=float or double"
#endif

namespace {

using S = WOLFPACK_FW_SCALAR;

// Reads `n` scalars of input; `out` accumulates results so none of them is dead code.
template <class M>
M load(const S*& in) {
  M m = Eigen::Map<const M>(in);
  in += M::SizeAtCompileTime;
  return m;
}
template <class M>
void store(const M& m, S*& out) {
  Eigen::Map<M> dst(out);
  dst = m;
  out += M::SizeAtCompileTime;
}

// The whole API of docs/conventions.md, "Lie group API", with every Jacobian requested.
template <class G>
void exerciseGroup(const S* in, S* out) {
  using Tangent = typename G::Tangent;
  using Jacobian = typename G::Jacobian;
  using Point = typename G::Point;
  using JPointSelf = Eigen::Matrix<S, G::kDim, G::kTangentDim>;
  using JPointPoint = Eigen::Matrix<S, G::kDim, G::kDim>;
  const Tangent a = load<Tangent>(in);
  const Tangent b = load<Tangent>(in);
  const Point p = load<Point>(in);

  Jacobian J_x_a, J_y_b, J_z_x, J_z_y, J_l_z, J_i_z, J_bt_x, J_bt_y, J_pl_x, J_pl_b, J_mi_pl, J_mi_x;
  const G x = G::exp(a, &J_x_a);
  const G y = G::exp(b, &J_y_b);
  const G z = x.compose(y, &J_z_x, &J_z_y);
  const Tangent l = z.log(&J_l_z);
  const G zi = z.inverse(&J_i_z);
  const G bt = x.between(y, &J_bt_x, &J_bt_y);
  const G pl = x.plus(b, &J_pl_x, &J_pl_b);
  const Tangent mi = pl.minus(x, &J_mi_pl, &J_mi_x);
  JPointSelf J_q_z;
  JPointPoint J_q_p;
  const Point q = z.act(p, &J_q_z, &J_q_p);
  const G w = G::identity().compose(zi).compose(bt).template cast<S>();

  store(l, out);
  store(mi, out);
  store(q, out);
  store(w.coeffs(), out);
  store(z.adjoint(), out);
  store(G::rjac(a), out);
  store(G::ljac(a), out);
  store(G::rjacInv(a), out);
  store(G::ljacInv(a), out);
  for (const Jacobian* J : {&J_x_a, &J_y_b, &J_z_x, &J_z_y, &J_l_z, &J_i_z, &J_bt_x, &J_bt_y, &J_pl_x, &J_pl_b,
                            &J_mi_pl, &J_mi_x})
    store(*J, out);
  store(J_q_z, out);
  store(J_q_p, out);
  *out = S(z.isApprox(y, S(1e-4)));
}

}  // namespace

// One entry point per group (C names, so the report can find them with nm). Inputs: two tangents and
// a point; outputs: everything computed. Callers are the linker's business: the object alone is measured.
#define WOLFPACK_FW_ENTRY(name, ...) \
  extern "C" void name(const S* in, S* out) { exerciseGroup<__VA_ARGS__>(in, out); }

#if __has_include(<wolfpack/lie/so2.hpp>)
WOLFPACK_FW_ENTRY(wolfpack_fw_so2, wolfpack::lie::SO2<S>)
#endif
#if __has_include(<wolfpack/lie/se2.hpp>)
WOLFPACK_FW_ENTRY(wolfpack_fw_se2, wolfpack::lie::SE2<S>)
#endif
#if __has_include(<wolfpack/lie/so3.hpp>)
WOLFPACK_FW_ENTRY(wolfpack_fw_so3, wolfpack::lie::SO3<S>)
#endif
#if __has_include(<wolfpack/lie/se3.hpp>)
WOLFPACK_FW_ENTRY(wolfpack_fw_se3, wolfpack::lie::SE3<S>)
#endif
#if __has_include(<wolfpack/lie/se23.hpp>)
WOLFPACK_FW_ENTRY(wolfpack_fw_se23, wolfpack::lie::SE23<S>)
#endif
#if __has_include(<wolfpack/lie/rn.hpp>)
WOLFPACK_FW_ENTRY(wolfpack_fw_r3, wolfpack::lie::Rn<S, 3>)
#endif

// state/: time arithmetic as a motion front-end does it per sample (64-bit nanoseconds, seconds as double).
#if __has_include(<wolfpack/state/time_stamp.hpp>)
extern "C" void wolfpack_fw_time_stamp(const S* in, S* out) {
  const wolfpack::TimeStamp t0 = wolfpack::TimeStamp::fromSeconds(double(in[0]));
  const wolfpack::Duration dt = wolfpack::Duration::fromSeconds(double(in[1]));
  const wolfpack::TimeStamp t1 = t0 + dt * 3;
  out[0] = S((t1 - t0).seconds());
  out[1] = S(t1.seconds());
}
#endif

// motion/: per model, what a firmware front-end runs — a small fixed-capacity pre-integrator fed
// samples (integrate, both state() forms, deltaAt, correctedDelta, split, join, updateCalibration,
// result) and the motion factor's residual with all four Jacobians. Capacity 16: the buffer is the
// object's size, not the code's.
#if __has_include(<wolfpack/motion/preintegrator.hpp>) && __has_include(<wolfpack/motion/motion_factor.hpp>)
namespace {

constexpr std::size_t kFwCapacity = 16;

// The pre-integrators live in static storage, as on a microcontroller: zero-initialized bytes (.bss,
// no static constructor, no function-local static and its __cxa_guard_acquire), constructed in place.
template <class Pre>
alignas(Pre) unsigned char g_motion_storage[3][sizeof(Pre)];

template <template <class> class ModelT>
void exerciseMotion(const S* in, S* out) {
  namespace motion = wolfpack::motion;
  using Pre = motion::Preintegrator<ModelT, S, kFwCapacity>;
  using Model = typename Pre::Model;
  using Factor = motion::MotionFactor<Model>;
  using wolfpack::Duration;
  using wolfpack::TimeStamp;
  const auto calib = load<typename Pre::Calib>(in);
  const auto x0 = Pre::State::identity().plus(load<typename Pre::State::Tangent>(in));
  const TimeStamp t0 = TimeStamp::fromNanoseconds(1'000'000'000);
  const Duration dt = Duration::fromNanoseconds(5'000'000);

  Pre& pre = *new (g_motion_storage<Pre>[0]) Pre();
  Pre& first = *new (g_motion_storage<Pre>[1]) Pre();
  Pre& second = *new (g_motion_storage<Pre>[2]) Pre();
  pre.reset(t0, calib);
  unsigned refused = 0;
  for (int k = 0; k < 8; ++k) {
    const auto u = load<typename Pre::Data>(in);
    refused += pre.integrate(t0 + dt * (k + 1), u) != motion::Status::kOk;
  }
  typename Pre::State x_t;
  refused += pre.state(x0, t0 + dt * 3, x_t) != motion::Status::kOk;
  const typename Pre::State x_last = pre.state(x0);
  typename Pre::Delta D_t;
  refused += pre.deltaAt(t0 + dt * 2, D_t) != motion::Status::kOk;
  const typename Pre::Delta D_c = pre.correctedDelta(calib * S(1.01));
  refused += pre.split(t0 + dt * 4 + dt / 2, first) != motion::Status::kOk;  // inside a sample interval
  motion::PreintegratedMotion<Model> joined;
  refused += motion::join(pre.model(), first.result(), pre.result(), joined) != motion::Status::kOk;
  second = pre;
  refused += second.updateCalibration(calib * S(1.5), S(1e-6)) ? 0u : 1u;

  const Factor f(pre.model(), joined);
  typename Factor::J_res_state J_xi, J_xj;
  typename Factor::J_res_calib J_ci, J_cj;
  const typename Factor::Residual r = f.residual(x0, x_last, calib, calib, &J_xi, &J_xj, &J_ci, &J_cj);

  store(x_t.minus(x0), out);
  store(D_t.minus(D_c), out);
  store(second.delta().minus(first.delta()), out);
  store(second.covariance(), out);
  store(second.jacobianCalib(), out);
  store(r, out);
  store(J_xi, out);
  store(J_xj, out);
  store(J_ci, out);
  store(J_cj, out);
  *out++ = S(refused);
  *out = S(f.valid());
}

}  // namespace

#define WOLFPACK_FW_MOTION_ENTRY(name, Model) \
  extern "C" void name(const S* in, S* out) { exerciseMotion<Model>(in, out); }
WOLFPACK_FW_MOTION_ENTRY(wolfpack_fw_motion_imu, wolfpack::motion::Imu)
WOLFPACK_FW_MOTION_ENTRY(wolfpack_fw_motion_odom2d, wolfpack::motion::Odom2d)
WOLFPACK_FW_MOTION_ENTRY(wolfpack_fw_motion_odom2d_twist, wolfpack::motion::Odom2dTwist)
WOLFPACK_FW_MOTION_ENTRY(wolfpack_fw_motion_odom3d, wolfpack::motion::Odom3d)
WOLFPACK_FW_MOTION_ENTRY(wolfpack_fw_motion_diffdrive, wolfpack::motion::DiffDrive)
WOLFPACK_FW_MOTION_ENTRY(wolfpack_fw_motion_odom3d_cov, wolfpack::motion::Odom3dWithCovariance)
#endif
