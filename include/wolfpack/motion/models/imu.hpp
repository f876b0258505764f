// wolfpack/motion/models/imu.hpp — IMU pre-integration (accelerometer + gyroscope, biases as calibration).
//
// What: motion::Imu<S>, a motion model (motion_model.hpp) for the generic Preintegrator:
//   u = (a_m, ω_m) in the sensor frame s;  c = (b_a, b_g), the IMU biases (dynamic: one per keyframe,
//   linked by a random walk);  v = (a, ω) = R_b_s (u − c) in the body frame b;
//   δ = (½ a dt², a dt, Exp(ω dt));  Δ = (Δp, Δv, ΔR) as a NavState with tangent (p, v, θ);
//   Δ ∘ δ = (Δp + Δv dt + ΔR δp,  Δv + ΔR δv,  ΔR δR)          (Forster et al., TRO 2017, eq. 33)
//   x ⊞ Δ = (p + v T + ½ g T² + R Δp,  v + g T + R Δv,  R ΔR)  over the delta's duration T.
//
// Minimal use:
//   motion::ImuParams<double> p;               // EuRoC's ADIS16448 noise figures by default
//   motion::Preintegrator<motion::Imu, double> pre{motion::Imu<double>(p)};
//   pre.reset(t0, bias);
//   auto s = pre.integrate(t, u);              // u = (acc, gyro)
//
// Noise: white noise densities σ_a [m/s²/√Hz], σ_g [rad/s/√Hz] (discrete variance σ²/dt per
// sample); bias random walks σ_ba [m/s³/√Hz], σ_bg [rad/s²/√Hz] (variance σ² T over a delta).
// The densities are isotropic, so the acceleration noise is invariant to R_b_s and ΔR.
//
// WARNING
//  * Data order is (acc, gyro); EuRoC's files list gyro first.
//  * Only the mounting rotation R_b_s is compensated. A lever arm between the IMU and the body origin
//    would add ω×(ω×r) + ω̇×r to the acceleration; mount the body frame at the IMU (as EuRoC does).
//  * gravity is the vector g in the world frame (default (0, 0, −9.81)), not its magnitude.
#pragma once

#include <wolfpack/lie/so3.hpp>
#include <wolfpack/motion/motion_model.hpp>
#include <wolfpack/motion/pose_types.hpp>
#include <wolfpack/state/state_key.hpp>

#include <Eigen/Core>

namespace wolfpack::motion {

template <class S>
struct ImuParams {
  S acc_noise = S(2.0e-3);      // σ_a  [m/s²/√Hz]
  S gyro_noise = S(1.6968e-4);  // σ_g  [rad/s/√Hz]
  S acc_drift = S(3.0e-3);      // σ_ba [m/s³/√Hz]
  S gyro_drift = S(1.9393e-5);  // σ_bg [rad/s²/√Hz]
  Eigen::Matrix<S, 3, 1> gravity = Eigen::Matrix<S, 3, 1>(S(0), S(0), S(-9.81));
  Eigen::Matrix<S, 3, 3> R_b_s = Eigen::Matrix<S, 3, 3>::Identity();
  // Measurement range: a sample with |a_m| or |ω_m| above it is refused (Status::kBeyondRange).
  // The defaults are far above any IMU's full scale (MEMS: 2–40 g, 4–70 rad/s) so that real data
  // is never refused, and far below where the integration overflows (|ω| ~1e155 rad/s did).
  S acc_range = S(1.0e4);   // [m/s²], ~1000 g
  S gyro_range = S(1.0e3);  // [rad/s], ~57000 °/s

  template <class T>
  ImuParams<T> cast() const {
    return {T(acc_noise),  T(gyro_noise), T(acc_drift), T(gyro_drift), gravity.template cast<T>(),
            R_b_s.template cast<T>(), T(acc_range), T(gyro_range)};
  }
};

template <class S>
class Imu {
 public:
  using Scalar = S;
  static constexpr int kDataDim = 6;        // (a_m, ω_m)
  static constexpr int kCalibratedDim = 6;  // (a, ω) in the body frame
  static constexpr int kCalibDim = 6;       // (b_a, b_g)
  static constexpr int kDeltaDim = 9;       // (Δp, Δv, Δθ)
  static constexpr int kStateDim = 9;       // (p, v, θ)
  static constexpr bool kDynamicCalib = true;
  using CalibKey = key::ImuBias;  // the calibration's block in the tree (factor/motion_factor_blocks.hpp)

  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using Data = Eigen::Matrix<S, 6, 1>;
  using Calibrated = Eigen::Matrix<S, 6, 1>;
  using Calib = Eigen::Matrix<S, 6, 1>;
  using Delta = NavState<S>;
  using State = NavState<S>;
  using T_ = ModelTypes<Imu>;

  explicit Imu(const ImuParams<S>& params = {})
      : params_(params), mounted_(!params.R_b_s.isIdentity(S(0))) {}

  const ImuParams<S>& params() const { return params_; }

  /// Whether u is within the measurement range (Preintegrator::integrate refuses it otherwise).
  bool inRange(const Data& u) const {
    return u.template head<3>().squaredNorm() <= params_.acc_range * params_.acc_range &&
           u.template tail<3>().squaredNorm() <= params_.gyro_range * params_.gyro_range;
  }

  /// A rate holds over any part of its interval.
  Data fraction(const Data& u, S) const { return u; }

  /// f: v = R_b_s (u − c);  J_v_u = diag(R_b_s, R_b_s),  J_v_c = −J_v_u.
  Calibrated calibrate(const Data& u, const Calib& c, typename T_::J_v_u* J_v_u = nullptr,
                       typename T_::J_v_c* J_v_c = nullptr) const {
    Calibrated v;
    v.template head<3>() = params_.R_b_s * (u.template head<3>() - c.template head<3>());
    v.template tail<3>() = params_.R_b_s * (u.template tail<3>() - c.template tail<3>());
    if (J_v_u || J_v_c) {
      typename T_::J_v_u J = T_::J_v_u::Zero();
      J.template topLeftCorner<3, 3>() = params_.R_b_s;
      J.template bottomRightCorner<3, 3>() = params_.R_b_s;
      if (J_v_u) *J_v_u = J;
      if (J_v_c) *J_v_c = -J;
    }
    return v;
  }

  /// g: δ = (½ a dt², a dt, Exp(ω dt));  J_δ_v = [½dt² I, 0; dt I, 0; 0, Jr(ω dt) dt].
  Delta delta(const Calibrated& v, S dt, typename T_::J_delta_v* J_delta_v = nullptr) const {
    const Vec3 a = v.template head<3>();
    Mat3 Jr;
    Delta d(S(0.5) * dt * dt * a, dt * a, lie::SO3<S>::exp(v.template tail<3>() * dt, J_delta_v ? &Jr : nullptr));
    if (J_delta_v) {
      J_delta_v->setZero();
      J_delta_v->template block<3, 3>(0, 0).diagonal().setConstant(S(0.5) * dt * dt);
      J_delta_v->template block<3, 3>(3, 0).diagonal().setConstant(dt);
      J_delta_v->template block<3, 3>(6, 3) = Jr * dt;
    }
    return d;
  }

  /// ∘: (Δp + Δv dt + ΔR δp, Δv + ΔR δv, ΔR δR), dt the duration of δ;
  /// J_Δ'_Δ = [I, dt I, −ΔR[δp]×; 0, I, −ΔR[δv]×; 0, 0, δRᵀ],  J_Δ'_δ = diag(ΔR, ΔR, I).
  Delta compose(const Delta& D, const Delta& d, S dt, typename T_::J_delta_delta* J_D = nullptr,
                typename T_::J_delta_delta* J_d = nullptr) const {
    return composeWithGravity(D, d, dt, Vec3::Zero(), J_D, J_d);
  }

  /// Q_u = diag(σ_a²/dt I, σ_g²/dt I): white noise densities integrated over one sample.
  typename T_::DataCov dataCovariance(const Data&, S dt) const {
    typename T_::DataCov Q = T_::DataCov::Zero();
    Q.diagonal() << Vec3::Constant(params_.acc_noise * params_.acc_noise / dt),
        Vec3::Constant(params_.gyro_noise * params_.gyro_noise / dt);
    return Q;
  }

  /// Random walk of the biases over T: diag(σ_ba² T I, σ_bg² T I).
  typename T_::CalibCov calibDriftCovariance(S T) const {
    typename T_::CalibCov Q = T_::CalibCov::Zero();
    Q.diagonal() << Vec3::Constant(params_.acc_drift * params_.acc_drift * T),
        Vec3::Constant(params_.gyro_drift * params_.gyro_drift * T);
    return Q;
  }

  /// ⊞: x ∘ Δ plus gravity over T;  Jacobians as compose()'s (gravity is constant).
  State plus(const State& x, const Delta& D, S T, typename T_::J_state_state* J_x = nullptr,
             typename T_::J_state_delta* J_D = nullptr) const;

  /// ⊟: the delta that takes x_i to x_j over T:
  ///   (R_iᵀ(p_j − p_i − v_i T − ½gT²),  R_iᵀ(v_j − v_i − gT),  R_iᵀ R_j).
  Delta between(const State& x_i, const State& x_j, S T, typename T_::J_delta_state* J_i = nullptr,
                typename T_::J_delta_state* J_j = nullptr) const;

  /// G·J_i and G·J_j for D = between(x_i, x_j, T), per 3×3 column block of G = [G_p G_v G_θ]:
  ///   G J_i = [−G_p Rᵀ,  −T G_p Rᵀ − G_v Rᵀ,  G_p [Δp]× + G_v [Δv]× − G_θ ΔRᵀ],
  ///   G J_j = [G_p Rᵀ,  G_v Rᵀ,  G_θ]                                     (R = R_i).
  /// Five 9×3·3×3 products instead of two dense 9×9·9×9 ones (the motion factor's Jacobians).
  void betweenJacobiansTimes(const State& x_i, const State&, S T, const Delta& D,
                             const typename T_::J_delta_delta& G, typename T_::J_delta_state* G_J_i,
                             typename T_::J_delta_state* G_J_j) const;

  /// The fused per-sample update: the generic pipeline's result (referenceStep), written per 3×3
  /// block, with the rotation part of Q_Δ and J_Δ_c kept in the delta's *start* frame: the left
  /// perturbation ΔR = Exp(φ) ΔR̄, φ = ΔR τ_θ. There J_Δ_Δ has an identity rotation block,
  ///   J_Δ_Δ = [I, dt I, ½dt² K; 0, I, dt K; 0, 0, I],  K = −[ΔR a]×  (k = ΔR a: cross products only),
  /// and the noise and bias enter the rotation through G = ΔR' Jr(ω dt) dt, ΔR' = ΔR δR:
  ///   B Q_u Bᵀ = [¼dt³σ_a² I, ½dt²σ_a² I, 0; ·, dt σ_a² I, 0; ·, ·, σ_g²/dt G Gᵀ]  (isotropic noise),
  ///   J_Δ_c ← J_Δ_Δ J_Δ_c − [½dt² ΔR R_b_s, 0; dt ΔR R_b_s, 0; 0, G R_b_s].
  /// That saves the δRᵀ(·)δR products of the right form; fusedToRight() maps Q and J back to the right
  /// tangent (τ_θ = ΔRᵀ φ) when they are read. Only the upper block triangle of Q is computed, then
  /// mirrored; the rotation rows of J_Δ_c never depend on b_a (that block stays zero).
  void step(Delta& D, typename T_::DeltaCov* Q, typename T_::CalibJac* J, const Data& u, const Calib& c,
            S dt) const;

  /// step() with the biases' random walk inside the buffer (ImuCombined, preintegrator.hpp), C = Σ_Δb
  /// and Σ_c = Σ_bb so far: F = −[½dt² X, 0; dt X, 0; 0, dt Y], X = ΔR R_b_s, Y = G/dt R_b_s, and
  /// Σ_c = diag(s_a I, s_g I) (isotropic walks), so F Σ_c Fᵀ = [¼dt⁴ s_a I, ½dt³ s_a I, 0; ·, dt² s_a I,
  /// 0; ·, ·, s_g G Gᵀ] joins the noise terms, and A C Fᵀ + F Cᵀ Aᵀ is two 9×3·3×3 products
  /// (crossStep). A function of its own, so that step()'s code (and the firmware's flash) has none of it.
  void stepCombined(Delta& D, typename T_::DeltaCov& Q, typename T_::CalibJac& J, typename T_::CalibJac& C,
                    typename T_::CalibCov& Sc, const Data& u, const Calib& c, S dt) const;

  /// Maps a Q_Δ and J_Δ_c (or Σ_Δc) kept by step() (rotation in the start frame) to the right tangent
  /// of D: T = diag(I, I, ΔRᵀ), Q ← T Q Tᵀ, J ← T J.
  void fusedToRight(const Delta& D, typename T_::DeltaCov* Q, typename T_::CalibJac* J) const;

 private:
  /// Δ̄ ← Δ̄ ∘ δ for sample u: returns ½dt², with ΔR before the step (R), the acceleration in the
  /// delta's start frame (k = ΔR a) and Jr(ω dt) when asked. step() and stepCombined() each write
  /// their covariance part themselves: one step template under both, with the form as a parameter,
  /// cost the Cortex-M4F 16 % more instructions per plain sample (1905 → 2217 at -O2; measured).
  S advance(Delta& D, const Data& u, const Calib& c, S dt, Mat3* Jr, Mat3& R, Vec3& k) const {
    const Vec3 a = mounted_ ? Vec3(params_.R_b_s * (u.template head<3>() - c.template head<3>()))
                            : Vec3(u.template head<3>() - c.template head<3>());
    const Vec3 w = mounted_ ? Vec3(params_.R_b_s * (u.template tail<3>() - c.template tail<3>()))
                            : Vec3(u.template tail<3>() - c.template tail<3>());
    const lie::SO3<S> dR = lie::SO3<S>::exp(w * dt, Jr);
    R = D.R.rotation();
    k = R * a;
    const S h = S(0.5) * dt * dt;
    D.p() += D.v() * dt + h * k;
    D.v() += dt * k;
    D.R = D.R.compose(dR);
    return h;
  }

  template <class JA, class JB>
  NavState<S> composeWithGravity(const NavState<S>& A, const NavState<S>& B, S dt, const Vec3& g, JA* J_A,
                                 JB* J_B) const {
    const Mat3 R = A.R.rotation();
    NavState<S> out(A.p() + A.v() * dt + S(0.5) * dt * dt * g + R * B.p(), A.v() + g * dt + R * B.v(),
                    A.R.compose(B.R));
    if (J_A) {
      J_A->setIdentity();
      J_A->template block<3, 3>(0, 3).diagonal().setConstant(dt);
      J_A->template block<3, 3>(0, 6) = -R * lie::detail::skew(B.p());
      J_A->template block<3, 3>(3, 6) = -R * lie::detail::skew(B.v());
      J_A->template block<3, 3>(6, 6) = B.R.rotation().transpose();
    }
    if (J_B) {
      J_B->setZero();
      J_B->template block<3, 3>(0, 0) = R;
      J_B->template block<3, 3>(3, 3) = R;
      J_B->template block<3, 3>(6, 6).setIdentity();
    }
    return out;
  }

  /// [k]× X, column by column (a skew product is two-thirds of a 3×3 product).
  template <class X>
  static Eigen::Matrix<S, 3, X::ColsAtCompileTime> skewTimes(const Vec3& k, const Eigen::MatrixBase<X>& x) {
    Eigen::Matrix<S, 3, X::ColsAtCompileTime> out;
    for (int j = 0; j < X::ColsAtCompileTime; ++j) out.col(j) = lie::detail::cross(k, x.col(j));
    return out;
  }

  /// Q ← J_Δ_Δ Q J_Δ_Δᵀ + B Q_u Bᵀ (+ F Σ_c Fᵀ when combined) in the start frame, K = −[k]×: with
  /// M = J_Δ_Δ Q,
  /// Q' = [M_pp + dt M_pv + ½dt² M_pθ Kᵀ, M_pv + dt M_pθ Kᵀ, M_pθ; ·, M_vv + dt M_vθ Kᵀ, M_vθ; ·, ·, Q_θθ].
  template <bool kCombined>
  void covarianceStep(typename T_::DeltaCov& Q, const Vec3& k, const Mat3& RJr, S dt, S h, S s_a, S s_g) const {
    const Mat3 Qvp = Q.template block<3, 3>(3, 0);
    const Mat3 Qvv = Q.template block<3, 3>(3, 3);
    const Eigen::Matrix<S, 6, 3> Qt = Q.template block<6, 3>(0, 6);  // (Q_pθ; Q_vθ)
    const Mat3 Qtt = Q.template block<3, 3>(6, 6);
    // K Q_θ• = −[k]× Q_θ•, for the columns p, v, θ.
    const Mat3 KQtp = -skewTimes(k, Qt.template topRows<3>().transpose());
    const Mat3 KQtv = -skewTimes(k, Qt.template bottomRows<3>().transpose());
    const Mat3 KQtt = -skewTimes(k, Qtt);
    const Mat3 Mpp = Q.template block<3, 3>(0, 0) + dt * Qvp + h * KQtp;
    const Mat3 Mpv = Q.template block<3, 3>(0, 3) + dt * Qvv + h * KQtv;
    const Mat3 Mvv = Qvv + dt * KQtv;
    Eigen::Matrix<S, 6, 3> Mt;  // (M_pθ; M_vθ)
    Mt.template topRows<3>() = Qt.template topRows<3>() + dt * Qt.template bottomRows<3>() + h * KQtt;
    Mt.template bottomRows<3>() = Qt.template bottomRows<3>() + dt * KQtt;
    // M_•θ Kᵀ = M_•θ [k]× = −([k]× M_•θᵀ)ᵀ.
    const Eigen::Matrix<S, 6, 3> MtKt = -skewTimes(k, Mt.transpose()).transpose();
    const S va = params_.acc_noise * params_.acc_noise, vg = params_.gyro_noise * params_.gyro_noise;
    Mat3 Q_pp = Mpp + dt * Mpv + h * MtKt.template topRows<3>();
    Mat3 Q_pv = Mpv + dt * MtKt.template topRows<3>();
    Mat3 Q_vv = Mvv + dt * MtKt.template bottomRows<3>();
    S n_pp = S(0.5) * h * dt * va, n_pv = h * va, n_vv = dt * va, n_tt = dt * vg;  // the noise terms
    if constexpr (kCombined) {
      n_pp += h * h * s_a;
      n_pv += h * dt * s_a;
      n_vv += dt * dt * s_a;
      n_tt += dt * dt * s_g;
    }
    Q_pp.diagonal().array() += n_pp;
    Q_pv.diagonal().array() += n_pv;
    Q_vv.diagonal().array() += n_vv;
    Q.template block<3, 3>(0, 0) = Q_pp;
    Q.template block<3, 3>(0, 3) = Q_pv;
    Q.template block<3, 3>(3, 3) = Q_vv;
    Q.template block<6, 3>(0, 6) = Mt;
    Q.template block<3, 3>(6, 6) = Qtt + n_tt * RJr.lazyProduct(RJr.transpose());
    Q.template block<3, 3>(3, 0) = Q_pv.transpose();
    Q.template block<3, 6>(6, 0) = Mt.transpose();
  }

  /// Q ← Q + A C Fᵀ + F Cᵀ Aᵀ and C ← A C + F Σ_c in the start frame (step()'s combined form), with
  /// M = A C per 3×3 block as J_Δ_c's update (C_θ,b_a ≡ 0 as J's), Z_a = M_•a Xᵀ, Z_g = M_•g Yᵀ:
  /// M Fᵀ = [−½dt² Z_a, −dt Z_a, −dt Z_g] by column blocks; only the upper block triangle is summed.
  void crossStep(typename T_::DeltaCov& Q, typename T_::CalibJac& C, const Vec3& k, const Mat3& X, const Mat3& Y,
                 S dt, S h, S s_a, S s_g) const {
    const Mat3 KCtg = -skewTimes(k, C.template block<3, 3>(6, 3));
    Eigen::Matrix<S, 6, 3> Ma;  // (M_pa; M_va)
    Ma.template topRows<3>() = C.template block<3, 3>(0, 0) + dt * C.template block<3, 3>(3, 0);
    Ma.template bottomRows<3>() = C.template block<3, 3>(3, 0);
    Eigen::Matrix<S, 9, 3> Mg;  // (M_pg; M_vg; M_θg)
    Mg.template topRows<3>() = C.template block<3, 3>(0, 3) + dt * C.template block<3, 3>(3, 3) + h * KCtg;
    Mg.template middleRows<3>(3) = C.template block<3, 3>(3, 3) + dt * KCtg;
    Mg.template bottomRows<3>() = C.template block<3, 3>(6, 3);
    const Eigen::Matrix<S, 6, 3> Za = Ma.lazyProduct(X.transpose());
    const Eigen::Matrix<S, 9, 3> Zg = Mg.lazyProduct(Y.transpose());
    const auto Za_p = Za.template topRows<3>(), Za_v = Za.template bottomRows<3>();
    Q.template block<3, 3>(0, 0) -= h * (Za_p + Za_p.transpose());
    Q.template block<3, 3>(0, 3) -= dt * Za_p + h * Za_v.transpose();
    Q.template block<6, 3>(0, 6) -= dt * Zg.template topRows<6>();
    Q.template block<3, 3>(3, 3) -= dt * (Za_v + Za_v.transpose());
    Q.template block<3, 3>(6, 6) -= dt * (Zg.template bottomRows<3>() + Zg.template bottomRows<3>().transpose());
    Q.template block<3, 3>(3, 0) = Q.template block<3, 3>(0, 3).transpose();
    Q.template block<3, 6>(6, 0) = Q.template block<6, 3>(0, 6).transpose();
    C.template block<3, 3>(0, 0) = Ma.template topRows<3>() - (h * s_a) * X;
    C.template block<3, 3>(3, 0) = Ma.template bottomRows<3>() - (dt * s_a) * X;
    C.template block<3, 3>(0, 3) = Mg.template topRows<3>();
    C.template block<3, 3>(3, 3) = Mg.template middleRows<3>(3);
    C.template block<3, 3>(6, 3) = Mg.template bottomRows<3>() - (dt * s_g) * Y;
  }

  /// J_Δ_c ← J_Δ_Δ J_Δ_c + F in the start frame; rows (p, v, θ) × cols (b_a, b_g), J_θ,b_a ≡ 0.
  void calibJacobianStep(typename T_::CalibJac& J, const Vec3& k, const Mat3& X, const Mat3& Y, S dt, S h) const {
    const Mat3 KJtg = -skewTimes(k, J.template block<3, 3>(6, 3));
    J.template block<3, 3>(0, 0) += dt * J.template block<3, 3>(3, 0) - h * X;
    J.template block<3, 3>(0, 3) += dt * J.template block<3, 3>(3, 3) + h * KJtg;
    J.template block<3, 3>(3, 0) -= dt * X;
    J.template block<3, 3>(3, 3) += dt * KJtg;
    J.template block<3, 3>(6, 3) -= dt * Y;
  }

  ImuParams<S> params_;
  bool mounted_;  // R_b_s ≠ I
};

// --- Imu<S>'s per-sample and factor entry points, defined outside the class: not inline, so that
// a TU that sees them declared extern (WOLFPACK_MOTION_PRECOMPILED, below) compiles none of them. ---

template <class S>
NavState<S> Imu<S>::plus(const State& x, const Delta& D, S T, typename T_::J_state_state* J_x,
                         typename T_::J_state_delta* J_D) const {
  return composeWithGravity(x, D, T, params_.gravity, J_x, J_D);
}

template <class S>
NavState<S> Imu<S>::between(const State& x_i, const State& x_j, S T, typename T_::J_delta_state* J_i,
                            typename T_::J_delta_state* J_j) const {
  const Mat3 Rt = x_i.R.rotation().transpose();
  const Vec3 g = params_.gravity;
  Delta D(Rt * (x_j.p() - x_i.p() - x_i.v() * T - S(0.5) * T * T * g), Rt * (x_j.v() - x_i.v() - g * T),
          x_i.R.between(x_j.R));
  if (J_i) {
    J_i->setZero();
    J_i->template block<3, 3>(0, 0) = -Rt;
    J_i->template block<3, 3>(0, 3) = -T * Rt;
    J_i->template block<3, 3>(0, 6) = lie::detail::skew(D.p());
    J_i->template block<3, 3>(3, 3) = -Rt;
    J_i->template block<3, 3>(3, 6) = lie::detail::skew(D.v());
    J_i->template block<3, 3>(6, 6) = -D.R.rotation().transpose();
  }
  if (J_j) {
    J_j->setZero();
    J_j->template block<3, 3>(0, 0) = Rt;
    J_j->template block<3, 3>(3, 3) = Rt;
    J_j->template block<3, 3>(6, 6).setIdentity();
  }
  return D;
}

template <class S>
void Imu<S>::betweenJacobiansTimes(const State& x_i, const State&, S T, const Delta& D,
                                   const typename T_::J_delta_delta& G, typename T_::J_delta_state* G_J_i,
                                   typename T_::J_delta_state* G_J_j) const {
  using Cols = Eigen::Matrix<S, 9, 3>;
  const Mat3 Rt = x_i.R.rotation().transpose();
  const auto G_p = G.template leftCols<3>(), G_v = G.template middleCols<3>(3), G_t = G.template rightCols<3>();
  const Cols G_p_Rt = G_p.lazyProduct(Rt), G_v_Rt = G_v.lazyProduct(Rt);
  if (G_J_i) {
    G_J_i->template leftCols<3>() = -G_p_Rt;
    G_J_i->template middleCols<3>(3) = -T * G_p_Rt - G_v_Rt;
    G_J_i->template rightCols<3>() = G_p.lazyProduct(lie::detail::skew(Vec3(D.p()))) +
                                     G_v.lazyProduct(lie::detail::skew(Vec3(D.v()))) -
                                     G_t.lazyProduct(D.R.rotation().transpose());
  }
  if (G_J_j) {
    G_J_j->template leftCols<3>() = G_p_Rt;
    G_J_j->template middleCols<3>(3) = G_v_Rt;
    G_J_j->template rightCols<3>() = G_t;
  }
}

template <class S>
void Imu<S>::step(Delta& D, typename T_::DeltaCov* Q, typename T_::CalibJac* J, const Data& u, const Calib& c,
                  S dt) const {
  Mat3 Jr, R;
  Vec3 k;
  const S h = advance(D, u, c, dt, (Q || J) ? &Jr : nullptr, R, k);
  if (Q || J) {
    const Mat3 RJr = D.R.rotation() * Jr;  // G / dt
    if (Q) covarianceStep<false>(*Q, k, RJr, dt, h, S(0), S(0));
    if (J)
      calibJacobianStep(*J, k, mounted_ ? Mat3(R * params_.R_b_s) : R, mounted_ ? Mat3(RJr * params_.R_b_s) : RJr,
                        dt, h);
  }
}

template <class S>
void Imu<S>::stepCombined(Delta& D, typename T_::DeltaCov& Q, typename T_::CalibJac& J, typename T_::CalibJac& C,
                          typename T_::CalibCov& Sc, const Data& u, const Calib& c, S dt) const {
  Mat3 Jr, R;
  Vec3 k;
  const S h = advance(D, u, c, dt, &Jr, R, k);
  const Mat3 RJr = D.R.rotation() * Jr;
  const Mat3 X = mounted_ ? Mat3(R * params_.R_b_s) : R;
  const Mat3 Y = mounted_ ? Mat3(RJr * params_.R_b_s) : RJr;
  const S s_a = Sc(0, 0), s_g = Sc(3, 3);
  covarianceStep<true>(Q, k, RJr, dt, h, s_a, s_g);
  crossStep(Q, C, k, X, Y, dt, h, s_a, s_g);
  Sc.diagonal() += calibDriftCovariance(dt).diagonal();  // diagonal: isotropic walks
  calibJacobianStep(J, k, X, Y, dt, h);
}

template <class S>
void Imu<S>::fusedToRight(const Delta& D, typename T_::DeltaCov* Q, typename T_::CalibJac* J) const {
  const Mat3 R = D.R.rotation();
  if (Q) {
    Q->template block<6, 3>(0, 6) = Q->template block<6, 3>(0, 6) * R;
    Q->template block<3, 3>(6, 6) = R.transpose() * Q->template block<3, 3>(6, 6) * R;
    Q->template block<3, 6>(6, 0) = Q->template block<6, 3>(0, 6).transpose();
  }
  if (J) J->template bottomRows<3>() = R.transpose() * J->template bottomRows<3>();
}
/// The combined form (motion_model.hpp): Δ, Q_Δ and J_Δ_c as Imu's, and the biases' walk inside the
/// buffer, so that the factor whitens by the 15×15 covariance of (Δ, b_j − b_i).
template <class S>
using ImuCombined = Combined<Imu<S>>;

}  // namespace wolfpack::motion

#ifdef WOLFPACK_MOTION_PRECOMPILED
// Compiled once in wolfpack::motion (src/motion/), which defines the macro for what links it.
#include <wolfpack/motion/motion_factor.hpp>

namespace wolfpack::motion {
// Imu<double>'s out-of-class members one by one, not the class: a class instantiated explicitly emits
// every private helper too, and GCC then compiled step() slower (IMU stream 134 → 165 ns/sample).
extern template void Imu<double>::step(Delta&, T_::DeltaCov*, T_::CalibJac*, const Data&, const Calib&, double) const;
extern template void Imu<double>::stepCombined(Delta&, T_::DeltaCov&, T_::CalibJac&, T_::CalibJac&, T_::CalibCov&,
                                               const Data&, const Calib&, double) const;
extern template Imu<double>::State Imu<double>::plus(const State&, const Delta&, double, T_::J_state_state*,
                                                     T_::J_state_delta*) const;
extern template Imu<double>::Delta Imu<double>::between(const State&, const State&, double, T_::J_delta_state*,
                                                        T_::J_delta_state*) const;
extern template void Imu<double>::betweenJacobiansTimes(const State&, const State&, double, const Delta&,
                                                        const T_::J_delta_delta&, T_::J_delta_state*,
                                                        T_::J_delta_state*) const;
extern template void Imu<double>::fusedToRight(const Delta&, T_::DeltaCov*, T_::CalibJac*) const;
extern template class MotionFactor<Imu<double>>;
extern template class MotionFactor<ImuCombined<double>>;
}  // namespace wolfpack::motion
#endif
