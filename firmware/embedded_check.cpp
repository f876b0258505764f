// embedded_check.cpp — proves the embedded-safe layers compile, and generate code, for the Cortex-M4F.
//
// Built twice by firmware/CMakeLists.txt with the flags of docs/conventions.md (-fno-exceptions
// -fno-rtti -DEIGEN_NO_MALLOC -Os ...), once with WOLFPACK_FW_SCALAR=float and once with double, plus
// -fstack-usage. It includes every embedded-safe public header that exists (the generated
// wolfpack_fw_embedded_headers.hpp, see wolfpack_embedded_headers()), and for every Lie group header
// present it instantiates the whole group API of docs/conventions.md, Jacobians included, inside an
// extern "C" entry point per group (one more for state/'s TimeStamp arithmetic): code is generated,
// not just parsed, and each entry point linked alone gives that part's flash cost. firmware/size_report.cmake then checks the object references no allocation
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
