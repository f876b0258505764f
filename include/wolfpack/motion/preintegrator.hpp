// wolfpack/motion/preintegrator.hpp — the generic motion pre-integrator of the paper (Sec. IV-C1).
//
// What: Preintegrator<Model, S, Capacity> integrates a stream of motion samples from an origin time
// (a keyframe) into the pre-integrated delta Δ̄, its covariance Q_Δ and its Jacobian J_Δ_c with respect
// to the calibration c, following the pipeline of motion_model.hpp. It keeps a fixed-capacity buffer
// of (stamp, sample, Δ̄ so far), so that it can
//   * answer the state at any buffered time, x_t = x_i ⊞ Δ̄_it (state()),
//   * split at a time t_s — a keyframe made by another processor — into [origin, t_s] and [t_s, last],
//     both halves re-integrated with the calibration the buffer was integrated with (split()),
//   * re-integrate when the calibration guess c̄ moves by more than a threshold (updateCalibration()).
// The result of a buffer (PreintegratedMotion) is what the motion factor consumes; two consecutive
// results compose with join().
//
// Minimal use:
//   motion::Preintegrator<motion::Imu, double> pre{motion::Imu<double>(params)};
//   pre.reset(t_keyframe, bias);
//   for (auto& [t, u] : samples)
//     if (auto s = pre.integrate(t, u); s != motion::Status::kOk) handle(s);
//   auto x_now = pre.state(x_keyframe);                      // x_keyframe ⊞ Δ̄, at the last sample
//   motion::NavState<double> x_t;
//   if (pre.state(x_keyframe, t_query, x_t) != motion::Status::kOk) handle(motion::Status::kOutOfRange);
//   motion::PreintegratedMotion<motion::Imu<double>> m = pre.result();
//
// Sample convention (as WOLF): the sample u_k stamped t_k is applied over (t_{k−1}, t_k] — the first
// one over (origin, t_0]. A split inside a sample interval divides that interval in two at t_s, and
// the model shares the sample between the two parts (Model::fraction): a rate (IMU, twist) holds over
// both, an increment (odometry, wheel angles) is divided as a constant twist would divide it.
//
// Invariants: no heap allocation after construction, no exceptions; a refused call (a Status other
// than kOk) changes nothing. Track::kDelta integrates Δ̄ only (no covariance, no J_Δ_c);
// Track::kDeltaCalib Δ̄ and J_Δ_c (calibration correction without a covariance: covariance() and
// result().covariance stay zero, for a caller that keeps its own). A combined model (Combined<M>,
// motion_model.hpp; e.g. ImuCombined) also integrates the calibration's random walk *inside* the
// buffer under Track::kAll: the joint covariance of (Δ, c_end − c_start), as GTSAM's
// CombinedImuFactor (15×15 for the IMU):
//   Σ = [Q_Δ, C; Cᵀ, Σ_c],  per sample with F = J_Δ_δ J_δ_v J_v_c (the calibration's input matrix):
//   Q_Δ ← A Q_Δ Aᵀ + A C Fᵀ + F Cᵀ Aᵀ + F Σ_c Fᵀ + B Q_u Bᵀ,  C ← A C + F Σ_c,  Σ_c ← Σ_c + Q_c(dt),
// so Q_Δ also holds what the drift during the buffer does to Δ (kAll assumes c constant inside it).
//
// WARNING
//  * state() uses Δ̄ (the delta at c̄); correctedDelta(c) applies the first-order calibration
//    correction to the latest delta only, since J_Δ_c is not buffered per sample.
//  * Capacity is a compile-time size; integrate() answers kBufferFull when it is reached.
#pragma once

#include <wolfpack/motion/detail/fixed_size.hpp>
#include <wolfpack/motion/motion_model.hpp>
#include <wolfpack/motion/status.hpp>
#include <wolfpack/state/time_stamp.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <type_traits>

namespace wolfpack::motion {

/// What to integrate besides the delta.
enum class Track { kAll, kDelta, kDeltaCalib };

template <class Model>
struct PreintegratorParams {
  Duration max_gap = Duration::fromSeconds(1.0);  // a longer time step is refused (kGap)
};

namespace detail {
/// What a combined model's buffer adds (Combined<M>): Σ_Δc, and Σ_cc of c_end − c_start. Empty for
/// any other model, so they pay nothing for it (no storage, no code).
template <class Model, bool = IsCombined<Model>>
struct CalibWalk {};
template <class Model>
struct CalibWalk<Model, true> {
  typename ModelTypes<Model>::CalibJac cross_covariance = ModelTypes<Model>::CalibJac::Zero();
  typename ModelTypes<Model>::CalibCov calib_covariance = ModelTypes<Model>::CalibCov::Zero();
};
}  // namespace detail

/// The result of one buffer: what a motion factor needs (a combined model's: also detail::CalibWalk).
template <class Model>
struct PreintegratedMotion : detail::CalibWalk<Model> {
  using T_ = ModelTypes<Model>;
  using S = typename Model::Scalar;
  typename Model::Delta delta = Model::Delta::identity();            // Δ̄
  typename T_::DeltaCov covariance = T_::DeltaCov::Zero();           // Q_Δ
  typename T_::CalibJac J_delta_calib = T_::CalibJac::Zero();         // J_Δ_c
  typename Model::Calib calib = Model::Calib::Zero();                 // c̄
  TimeStamp t_origin{}, t_end{};
  S duration() const { return (t_end - t_origin).template secondsAs<S>(); }

  /// Δ(c) = Δ̄ ⊕ J_Δ_c (c − c̄).
  typename Model::Delta corrected(const typename Model::Calib& c) const {
    if constexpr (Model::kCalibDim == 0) return delta;  // no 0-inner-size product (motion_factor.hpp says why)
    else return delta.plus(J_delta_calib * (c - calib));
  }

  /// The same motion for the same model on another scalar (e.g. ceres::Jet, for autodiff checks).
  template <class OtherModel>
  PreintegratedMotion<OtherModel> cast() const {
    using T = typename OtherModel::Scalar;
    PreintegratedMotion<OtherModel> r;
    r.delta = delta.template cast<T>();
    r.covariance = covariance.template cast<T>();
    r.J_delta_calib = J_delta_calib.template cast<T>();
    r.calib = calib.template cast<T>();
    if constexpr (IsCombined<Model>) {
      r.cross_covariance = this->cross_covariance.template cast<T>();
      r.calib_covariance = this->calib_covariance.template cast<T>();
    }
    r.t_origin = t_origin;
    r.t_end = t_end;
    return r;
  }
};

/// The paper's pipeline, dense and generic: the reference every fused model step is tested against.
/// With C and Σ_c (a combined model's buffer, a dynamic calibration): the combined form above.
template <class Model>
void referenceStep(const Model& m, typename Model::Delta& D, typename ModelTypes<Model>::DeltaCov* Q,
                   typename ModelTypes<Model>::CalibJac* J, const typename Model::Data& u,
                   const typename Model::Calib& c, typename Model::Scalar dt,
                   typename ModelTypes<Model>::CalibJac* C = nullptr, typename ModelTypes<Model>::CalibCov* Sc = nullptr) {
  using T_ = ModelTypes<Model>;
  using detail::mul;
  typename T_::J_v_u J_v_u;
  typename T_::J_v_c J_v_c;
  typename T_::J_delta_v J_d_v;
  typename T_::J_delta_delta J_D_D, J_D_d;
  const bool jac = Q || J || C;
  const auto v = m.calibrate(u, c, jac ? &J_v_u : nullptr, jac ? &J_v_c : nullptr);
  const auto d = m.delta(v, dt, jac ? &J_d_v : nullptr);
  D = m.compose(D, d, dt, jac ? &J_D_D : nullptr, jac ? &J_D_d : nullptr);
  if (!jac) return;
  const typename T_::J_delta_v J_D_v = J_D_d * J_d_v;
  if (Q) {
    const Eigen::Matrix<typename Model::Scalar, Model::kDeltaDim, Model::kDataDim> B = J_D_v * J_v_u;
    *Q = J_D_D * *Q * J_D_D.transpose() + B * m.dataCovariance(u, dt) * B.transpose();
    if constexpr (HasCovarianceFloor<Model>) *Q += J_D_d * m.covarianceFloor(dt) * J_D_d.transpose();
  }
  if constexpr (Model::kDynamicCalib) {
    if (Q && C && Sc) {  // the walk's terms, from C and Σ_c before this sample (Q_Δ's do not need them)
      const typename T_::CalibJac F = J_D_v * J_v_c, AC = mul(J_D_D, *C);
      *Q += mul(AC, F.transpose()) + mul(F, AC.transpose()) + mul(mul(F, *Sc), F.transpose());
      *C = AC + mul(F, *Sc);
      *Sc += m.calibDriftCovariance(dt);
    }
  }
  if (J) *J = J_D_D * *J + J_D_v * J_v_c;
}

/// A fused step that keeps Q_Δ and J_Δ_c in a frame of its own provides fusedToRight(Δ̄, Q*, J*).
template <class Model>
concept HasFusedFrame = requires(const Model& m, const typename Model::Delta& D,
                                 typename ModelTypes<Model>::DeltaCov* Q, typename ModelTypes<Model>::CalibJac* J) {
  m.fusedToRight(D, Q, J);
};

/// The fused step's combined form, stepCombined(Δ̄, Q, J, C, Σ_c, u, c̄, dt) (motion_model.hpp).
template <class Model>
concept HasFusedCombinedStep =
    requires(const Model& m, typename Model::Delta& D, typename ModelTypes<Model>::DeltaCov& Q,
             typename ModelTypes<Model>::CalibJac& J, typename ModelTypes<Model>::CalibCov& Sc,
             const typename Model::Data& u, const typename Model::Calib& c, typename Model::Scalar dt) {
      m.stepCombined(D, Q, J, J, Sc, u, c, dt);
    };

template <class Model>
concept HasFusedStep = requires(const Model& m, typename Model::Delta& D, typename ModelTypes<Model>::DeltaCov* Q,
                                typename ModelTypes<Model>::CalibJac* J, const typename Model::Data& u,
                                const typename Model::Calib& c, typename Model::Scalar dt) {
  m.step(D, Q, J, u, c, dt);
};

/// Δ₁₃ = Δ₁₂ ∘ Δ₂₃ with Q₁₃ = A Q₁₂ Aᵀ + B Q₂₃ Bᵀ and J₁₃ = A J₁₂ + B J₂₃ (A, B the Jacobians of ∘).
/// Both must have been integrated with the same calibration c̄ and be consecutive; otherwise
/// kOutOfRange and `out` is untouched.
/// Two results of a combined model join with the drift of the first inside the second:
/// Δ₂₃ depends on c₂ − c₁ through J₂₃, so with D = B J₂₃,
///   Q₁₃ = A Q₁₂ Aᵀ + B Q₂₃ Bᵀ + D Σ₁₂ Dᵀ + A C₁₂ Dᵀ + D C₁₂ᵀ Aᵀ,  C₁₃ = A C₁₂ + D Σ₁₂ + B C₂₃,
///   Σ₁₃ = Σ₁₂ + Σ₂₃ — the same result as one buffer over both.
template <class Model>
[[nodiscard]] Status join(const Model& m, const PreintegratedMotion<Model>& a, const PreintegratedMotion<Model>& b,
                          PreintegratedMotion<Model>& out) {
  using detail::mul;  // not operator*: 9×9 products would take Eigen's blocked GEMM (detail/fixed_size.hpp)
  if (a.t_end != b.t_origin || a.calib != b.calib) return Status::kOutOfRange;
  typename ModelTypes<Model>::J_delta_delta A, B;
  PreintegratedMotion<Model> r;
  r.delta = m.compose(a.delta, b.delta, b.duration(), &A, &B);
  r.covariance = mul(mul(A, a.covariance), A.transpose()) + mul(mul(B, b.covariance), B.transpose());
  if constexpr (IsCombined<Model>) {
    const typename ModelTypes<Model>::CalibJac D = mul(B, b.J_delta_calib), AC = mul(A, a.cross_covariance);
    r.covariance += mul(mul(D, a.calib_covariance), D.transpose()) + mul(AC, D.transpose()) + mul(D, AC.transpose());
    r.cross_covariance = AC + mul(D, a.calib_covariance) + mul(B, b.cross_covariance);
    r.calib_covariance = a.calib_covariance + b.calib_covariance;
  }
  r.J_delta_calib = mul(A, a.J_delta_calib) + mul(B, b.J_delta_calib);
  r.calib = a.calib;
  r.t_origin = a.t_origin;
  r.t_end = b.t_end;
  out = r;
  return Status::kOk;
}

template <template <class> class ModelT, class S = double, std::size_t Capacity = 1024, Track kTrack = Track::kAll>
class Preintegrator {
 public:
  using Model = ModelT<S>;
  static_assert(MotionModel<Model>, "wolfpack::motion::Preintegrator<Model, S>: Model<S> is not a motion model; "
                                    "see the requirements in wolfpack/motion/motion_model.hpp");
  static_assert(!NamesCovarianceFloor<Model> || HasCovarianceFloor<Model>,
                "wolfpack::motion::Preintegrator<Model, S>: Model<S>::covarianceFloor must be "
                "`DeltaCov covarianceFloor(S dt) const` (wolfpack/motion/motion_model.hpp)");
  static_assert(Capacity > 0, "wolfpack::motion::Preintegrator<Model, S, Capacity>: Capacity must be > 0");
  using T_ = ModelTypes<Model>;
  using Data = typename Model::Data;
  using Calib = typename Model::Calib;
  using Delta = typename Model::Delta;
  using State = typename Model::State;
  using DeltaCov = typename T_::DeltaCov;
  using CalibJac = typename T_::CalibJac;
  using CalibCov = typename T_::CalibCov;
  using Params = PreintegratorParams<Model>;
  static constexpr std::size_t kCapacity = Capacity;

  explicit Preintegrator(const Model& model = Model(), const Params& params = {}) : model_(model), params_(params) {}

  /// Starts a new, empty buffer at `t_origin` (a keyframe) with calibration guess c̄.
  void reset(TimeStamp t_origin, const Calib& calib = Calib::Zero()) {
    calib_ = calib;
    origin_ = t_origin;
    size_ = 0;
    started_ = true;
    clearIntegrals();
  }

  /// Integrates one sample; refuses (changing nothing) NaN/Inf, samples beyond the model's range or
  /// with an invalid reported covariance, stamps not after the last, gaps, overflow.
  [[nodiscard]] Status integrate(TimeStamp t, const Data& u) {
    if (!started_) return Status::kNotStarted;
    if (!u.allFinite()) return Status::kNonFinite;
    if constexpr (requires { model_.inRange(u); }) {  // a model with a measurement range (motion_model.hpp)
      if (!model_.inRange(u)) return Status::kBeyondRange;
    }
    if constexpr (requires { model_.covarianceValid(u); }) {  // a sample that carries its covariance
      if (!model_.covarianceValid(u)) return Status::kBadCovariance;
    }
    const TimeStamp t_last = last();
    if (t < t_last) return Status::kOutOfOrder;
    if (t == t_last) return Status::kDuplicate;
    if (size_ == Capacity) return Status::kBufferFull;  // before kGap: a full buffer is the cause to report
    if (t - t_last > params_.max_gap) return Status::kGap;
    step((t - t_last).template secondsAs<S>(), u);
    buffer_[size_++] = Entry{t, u, delta_};
    return Status::kOk;
  }

  // --- the current buffer ---
  bool started() const { return started_; }
  TimeStamp origin() const { return origin_; }
  TimeStamp last() const { return size_ ? buffer_[size_ - 1].t : origin_; }
  std::size_t size() const { return size_; }
  S duration() const { return S((last() - origin_).seconds()); }
  const Delta& delta() const { return delta_; }
  /// Q_Δ and J_Δ_c in the right tangent of Δ̄ (a fused model step may keep them in its own frame).
  DeltaCov covariance() const { return rightFrame(cov_); }
  CalibJac jacobianCalib() const { return rightFrame(J_calib_); }
  /// A combined model's: Σ_Δc (right tangent of Δ̄) and Σ_cc of the calibration's drift over the buffer.
  CalibJac crossCovariance() const
    requires IsCombined<Model>
  {
    return rightFrame(walk_.cross_covariance);
  }
  const CalibCov& calibCovariance() const
    requires IsCombined<Model>
  {
    return walk_.calib_covariance;
  }
  const Calib& calibration() const { return calib_; }
  const Model& model() const { return model_; }
  const Params& params() const { return params_; }

  /// Δ(c) = Δ̄ ⊕ J_Δ_c (c − c̄), for the latest delta.
  Delta correctedDelta(const Calib& c) const { return delta_.plus(jacobianCalib() * (c - calib_)); }

  PreintegratedMotion<Model> result() const {
    PreintegratedMotion<Model> r;
    r.delta = delta_;
    r.covariance = covariance();
    r.J_delta_calib = jacobianCalib();
    if constexpr (IsCombined<Model>) {
      r.cross_covariance = crossCovariance();
      r.calib_covariance = walk_.calib_covariance;
    }
    r.calib = calib_;
    r.t_origin = origin_;
    r.t_end = last();
    return r;
  }

  /// Δ̄ from the origin to the last sample stamped at or before t (identity before the first sample).
  [[nodiscard]] Status deltaAt(TimeStamp t, Delta& out, TimeStamp* t_used = nullptr) const {
    if (!started_) return Status::kNotStarted;
    if (t < origin_ || t > last()) return Status::kOutOfRange;
    const std::size_t n = countUpTo(t);
    out = n ? buffer_[n - 1].delta : Delta::identity();
    if (t_used) *t_used = n ? buffer_[n - 1].t : origin_;
    return Status::kOk;
  }

  /// Sample k of the buffer (k < size()): its stamp and Δ̄ from the origin to it.
  TimeStamp sampleTime(std::size_t k) const { return buffer_[k].t; }
  const Delta& sampleDelta(std::size_t k) const { return buffer_[k].delta; }

  /// x_t = x_origin ⊞ Δ̄_origin,t (at the last sample stamped at or before t).
  [[nodiscard]] Status state(const State& x_origin, TimeStamp t, State& out) const {
    Delta D;
    TimeStamp t_used;
    if (const Status s = deltaAt(t, D, &t_used); s != Status::kOk) return s;
    out = model_.plus(x_origin, D, S((t_used - origin_).seconds()));
    return Status::kOk;
  }

  /// x_last = x_origin ⊞ Δ̄ — the high-rate estimate, one ⊞ per call.
  State state(const State& x_origin) const { return model_.plus(x_origin, delta_, duration()); }

  /// Splits at t_s ∈ (origin, last]: `first` receives [origin, t_s], *this keeps [t_s, last]; both are
  /// re-integrated with this buffer's calibration. `first` must be a different object.
  [[nodiscard]] Status split(TimeStamp t_s, Preintegrator& first) {
    if (!started_) return Status::kNotStarted;
    if (&first == this || t_s <= origin_ || t_s > last()) return Status::kOutOfRange;
    const std::size_t n = countUpTo(t_s);  // samples wholly inside [origin, t_s]
    const bool cuts_sample = n == 0 || buffer_[n - 1].t != t_s;

    first.model_ = model_;
    first.params_ = params_;
    first.reset(origin_, calib_);
    for (std::size_t k = 0; k < n; ++k) first.append(buffer_[k].t, buffer_[k].u);
    // The sample that spans t_s is shared between the halves by the model (Model::fraction).
    Data u_after = Data::Zero();
    if (cuts_sample) {
      const TimeStamp t_before = n ? buffer_[n - 1].t : origin_;
      const S alpha = S((t_s - t_before).seconds() / (buffer_[n].t - t_before).seconds());
      first.append(t_s, model_.fraction(buffer_[n].u, alpha));
      u_after = model_.fraction(buffer_[n].u, S(1) - alpha);
    }

    // Second half, in place: entry k of the new buffer reads entry ≥ k of the old one.
    const std::size_t old_size = size_;
    reset(t_s, calib_);
    for (std::size_t k = n; k < old_size; ++k) append(buffer_[k].t, k == n && cuts_sample ? u_after : buffer_[k].u);
    return Status::kOk;
  }

  /// Sets c̄ and re-integrates the whole buffer with it when |c − c̄| > threshold (returns whether it
  /// did); below the threshold the first-order correction Δ(c) is accurate enough and c̄ stays.
  bool updateCalibration(const Calib& c, S threshold) {
    if ((c - calib_).norm() <= threshold) return false;
    reintegrate(c);
    return true;
  }

  /// Re-integrates the whole buffer with calibration c.
  void reintegrate(const Calib& c) {
    const std::size_t n = size_;
    reset(origin_, c);
    for (std::size_t k = 0; k < n; ++k) append(buffer_[k].t, buffer_[k].u);
  }

 private:
  struct Entry {
    TimeStamp t;
    Data u;
    Delta delta;  // Δ̄ from the origin to t
  };

  void clearIntegrals() {
    delta_ = Delta::identity();
    cov_.setZero();
    J_calib_.setZero();
    walk_ = {};
  }

  void step(S dt, const Data& u) {
    DeltaCov* Q = kTrack == Track::kAll ? &cov_ : nullptr;
    CalibJac* J = kTrack != Track::kDelta ? &J_calib_ : nullptr;
    if constexpr (IsCombined<Model> && kTrack == Track::kAll) {
      if constexpr (HasFusedCombinedStep<Model>)
        model_.stepCombined(delta_, cov_, J_calib_, walk_.cross_covariance, walk_.calib_covariance, u, calib_, dt);
      else
        referenceStep(model_, delta_, Q, J, u, calib_, dt, &walk_.cross_covariance, &walk_.calib_covariance);
    } else if constexpr (HasFusedStep<Model>) {
      model_.step(delta_, Q, J, u, calib_, dt);
    } else {
      referenceStep(model_, delta_, Q, J, u, calib_, dt);
    }
  }

  /// The right-tangent form of what step() keeps: the identity unless the model's fused step keeps Q_Δ
  /// and J_Δ_c in a frame of its own (HasFusedFrame), which it then converts.
  template <class M>
  M rightFrame(M m) const {
    if constexpr (HasFusedStep<Model> && HasFusedFrame<Model>) {
      if constexpr (std::is_same_v<M, DeltaCov>)
        model_.fusedToRight(delta_, &m, nullptr);
      else
        model_.fusedToRight(delta_, nullptr, &m);
    }
    return m;
  }

  /// Integrates a sample already known to be valid and in order (re-integration, split).
  void append(TimeStamp t, const Data& u) {
    step((t - last()).template secondsAs<S>(), u);
    buffer_[size_++] = Entry{t, u, delta_};
  }

  /// How many buffered samples are stamped at or before t (binary search).
  std::size_t countUpTo(TimeStamp t) const {
    std::size_t lo = 0, hi = size_;
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (buffer_[mid].t <= t)
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo;
  }

  Model model_;
  Params params_;
  Calib calib_ = Calib::Zero();
  TimeStamp origin_{};
  bool started_ = false;
  Delta delta_ = Delta::identity();
  DeltaCov cov_ = DeltaCov::Zero();
  CalibJac J_calib_ = CalibJac::Zero();
  [[no_unique_address]] detail::CalibWalk<Model> walk_;  // a combined model's (Σ_Δc in the fused step's frame)
  std::array<Entry, Capacity> buffer_{};
  std::size_t size_ = 0;
};

}  // namespace wolfpack::motion
