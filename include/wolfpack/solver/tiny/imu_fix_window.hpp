// wolfpack/solver/tiny/imu_fix_window.hpp — a whole IMU + position-fix estimator in fixed capacity:
// the sliding window of keyframes, its factors, marginalization and a Gauss–Newton solve, with no heap,
// no exceptions and no virtual call, for a microcontroller (issue 13) or any small window on a host.
//
// What: ImuFixWindow<S, N> keeps up to N keyframes, each a navigation state x = (p, v, R) and an IMU
// bias b = (b_a, b_g), one 15-dim block. Between neighbours: the generic motion factor of the IMU
// (motion::MotionFactor<Imu>, Δ with its covariance and bias Jacobian, plus the bias random walk).
// On each keyframe: its position fix z of an antenna at the known lever arm l,
//   r = (p + v·δt + R l − z)/σ   (δt = fix stamp − keyframe stamp, less than one IMU period),
// with a Huber weight. On the oldest keyframe: a Gaussian prior — the first keyframe's initial
// belief, later the information the removed keyframes had about it (marginalization by the Schur
// complement in square-root form, SqrtChain::marginalFirst), stored as R (x ⊟ x̄) + r and
// evaluated at x through ⊟ with its Jacobian R ∂(x ⊟ x̄)/∂x (Jr⁻¹ on the rotation: the heading can move
// far from x̄; with the identity instead, EuRoC's heading RMSE was 19.5° rather than 14.6°). Each
// Gauss–Newton step is a QR of the chain's Jacobian (sqrt_chain.hpp: not its normal equations, which
// float cannot hold), O(N·33·15²) per iteration. Each fix is one keyframe at the last IMU sample at or
// before it, and one solve (warm-started from the IMU prediction, at most
// max_iterations Gauss–Newton steps, stopping when the largest step is below step_tolerance).
//
// Minimal use:
//   solver::tiny::ImuFixWindow<float, 10> w(params);
//   w.start(t0, x0, b0);   // the first keyframe and its prior
//   if (w.addImu(t, u) != motion::Status::kOk) { /* refused, as by Preintegrator::integrate */ }
//   if (w.addFix(t_fix, z, 0.2f) != solver::tiny::FixResult::kOk) { /* not used: toString() says why */ }
//   motion::NavState<float> x_now = w.stateNow();   // the newest keyframe moved by the IMU since
//
// Invariants: keyframes are in time order, keyframe(0) is the oldest; every keyframe after the first
// has exactly one motion factor from its predecessor; a refused fix or sample changes nothing.
//
// Embedded-safe (docs/conventions.md). Memory: ~N·(2.4 KB factor + 0.1 KB keyframe) + the system
// (SqrtChain: ~3.8 KB per keyframe in float) + the pre-integrator (Capacity entries).
//
// WARNING
//  * The lever arm is known (not estimated) and fixes are positions in the navigation frame of the
//    states (gravity along −z of that frame).
//  * A fix older than the last IMU sample is refused (kOutOfOrder), one more than max_fix_lag after it
//    too (kAheadOfImu: feed the IMU up to it, then the fix). With no IMU sample since the newest
//    keyframe a fix is that keyframe's if it has none, else refused (kNoMotion). A failed solve drops
//    the new keyframe and keeps its IMU samples.
#pragma once

#include <wolfpack/lie/detail/math.hpp>
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>
#include <wolfpack/solver/tiny/sqrt_chain.hpp>
#include <wolfpack/state/time_stamp.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>

namespace wolfpack::solver::tiny {

enum class FixResult {
  kOk,            // used: a keyframe was added and the window solved
  kNotStarted,    // start() was not called
  kNotFinite,     // z or σ is NaN/Inf, or σ ≤ 0
  kOutOfOrder,    // older than the newest keyframe's IMU data
  kNoMotion,      // no IMU sample since the newest keyframe
  kAheadOfImu,    // more than Params::max_fix_lag after the last IMU sample: feed the IMU first
  kBadMotion,     // the pre-integrated covariance is not positive definite
  kSolveFailed,   // a Gauss–Newton step could not be computed: the new keyframe is dropped
};

inline const char* toString(FixResult r) {
  switch (r) {
    case FixResult::kOk: return "ok";
    case FixResult::kNotStarted: return "not started";
    case FixResult::kNotFinite: return "not finite";
    case FixResult::kOutOfOrder: return "out of order";
    case FixResult::kNoMotion: return "no IMU sample since the last keyframe";
    case FixResult::kAheadOfImu: return "ahead of the IMU data";
    case FixResult::kBadMotion: return "motion covariance not positive definite";
    case FixResult::kSolveFailed: return "solve failed (not positive definite)";
  }
  return "?";
}

template <class S, std::size_t N, std::size_t Capacity = 128>
class ImuFixWindow {
  static_assert(N >= 2, "wolfpack::solver::tiny::ImuFixWindow: a window holds at least 2 keyframes");

 public:
  static constexpr int kBlock = 15;  // (p, v, θ, b_a, b_g)
  using Model = motion::Imu<S>;
  using State = motion::NavState<S>;
  using Bias = Eigen::Matrix<S, 6, 1>;
  using Data = Eigen::Matrix<S, 6, 1>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using BlockVec = Eigen::Matrix<S, kBlock, 1>;
  using BlockMat = Eigen::Matrix<S, kBlock, kBlock>;
  using Factor = motion::MotionFactor<Model>;
  using Pre = motion::Preintegrator<motion::Imu, S, Capacity>;
  using Chain = SqrtChain<S, kBlock, N, 3, Factor::kResidualDim>;  // unary: the fix; binary: the IMU factor

  struct Params {
    motion::ImuParams<S> imu{};
    Vec3 lever = Vec3::Zero();  // the antenna in the body frame [m]
    // The first keyframe's prior: σ of (p, v, θ, b_a, b_g).
    BlockVec first_sigma = (BlockVec() << 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.05, 0.05, 0.2, 0.3, 0.3, 0.3, 0.1, 0.1, 0.1).finished();
    S huber = S(3);  // fix residuals beyond huber·σ are down-weighted (≤ 0: no robust loss)
    int max_iterations = 5;
    S step_tolerance = S(1e-4);  // stop when max |Δ| (m, m/s, rad, bias units) is below it
    // A fix is related to the last IMU sample by p + v·δt; beyond this δt that is not accurate
    // (nor is it sure that the IMU has not stopped): such a fix waits for the IMU (kAheadOfImu).
    Duration max_fix_lag = Duration::fromMilliseconds(50);
  };

  struct Keyframe {
    TimeStamp t;
    State x;
    Bias b;
    Vec3 fix = Vec3::Zero();
    S fix_sigma = S(0);
    S fix_dt = S(0);  // fix stamp − t
    bool hasFix() const { return fix_sigma > S(0); }  // addFix() refuses σ ≤ 0
  };

  struct SolveStats {
    int iterations = 0;
    S last_step = S(0);  // max |Δ| of the last iteration
    S cost = S(0);       // ½ Σ ‖r‖² at the end (whitened, robust-weighted)
  };

  explicit ImuFixWindow(const Params& p = {}) : params_(p), model_(p.imu), pre_(model_) {}

  /// The first keyframe, at t, with the prior N(x0 ⊞ ·, diag(first_sigma²)). Resets everything.
  void start(TimeStamp t, const State& x0, const Bias& b0) { start(t, x0, b0, params_.first_sigma); }
  /// The same with this run's σ of (p, v, θ, b_a, b_g), e.g. a gyro bias measured at rest
  /// (motion/models/imu_rest.hpp); every σ must be > 0.
  void start(TimeStamp t, const State& x0, const Bias& b0, const BlockVec& sigma) {
    kf_[0] = Keyframe{t, x0, b0};
    n_ = 1;
    marginalized_ = prior_resets_ = 0;
    prior_R_.setZero();
    for (int i = 0; i < kBlock; ++i) prior_R_(i, i) = S(1) / sigma(i);
    prior_r_.setZero();
    prior_x_ = x0;
    prior_b_ = b0;
    pre_.reset(t, b0);
  }

  bool started() const { return n_ > 0; }  // start() makes one keyframe, nothing removes the last
  std::size_t size() const { return n_; }
  const Keyframe& keyframe(std::size_t k) const { return kf_[k]; }
  const Keyframe& newest() const { return kf_[n_ - 1]; }
  const SolveStats& lastSolve() const { return stats_; }
  std::size_t marginalized() const { return marginalized_; }
  /// Marginalizations whose result was not finite: the prior was reset to first_sigma (information lost).
  std::size_t priorResets() const { return prior_resets_; }
  const Pre& preintegrator() const { return pre_; }

  /// The state at the last IMU sample: the newest keyframe moved by the IMU since.
  State stateNow() const { return pre_.state(newest().x); }

  /// One IMU sample (stamped t, applied over the interval since the previous one).
  motion::Status addImu(TimeStamp t, const Data& u) {
    if (!started()) return motion::Status::kNotStarted;
    return pre_.integrate(t, u);
  }

  /// A position fix z (σ per axis) at t: a new keyframe at the last IMU sample, then one solve.
  FixResult addFix(TimeStamp t, const Vec3& z, S sigma) {
    using std::isfinite;
    if (!started()) return FixResult::kNotStarted;
    if (!z.allFinite() || !isfinite(sigma) || !(sigma > S(0))) return FixResult::kNotFinite;
    if (t < pre_.last()) return FixResult::kOutOfOrder;
    if (t - pre_.last() > params_.max_fix_lag) return FixResult::kAheadOfImu;
    if (pre_.size() == 0) {
      // No motion since the newest keyframe: the fix is one more observation of it (the first fix
      // lands here, right after start()).
      if (kf_[n_ - 1].hasFix()) return FixResult::kNoMotion;
      Keyframe& k = kf_[n_ - 1];
      const Keyframe saved = k;
      k.fix = z;
      k.fix_sigma = sigma;
      k.fix_dt = (t - k.t).template secondsAs<S>();
      if (!solve()) {
        k = saved;
        return FixResult::kSolveFailed;
      }
      return FixResult::kOk;
    }
    // The new factor is built in place in the first free slot, n − 1 (a 2.4 KB temporary would sit on
    // the stack): factors_[k] links keyframes k and k + 1, so slots n − 1 … N − 1 are free.
    Factor& f = factors_[n_ - 1];
    f = Factor(model_, pre_.result());
    if (!f.valid()) return FixResult::kBadMotion;
    if (n_ == N) {  // stays done if the solve below fails: it is valid either way
      marginalizeOldest();
      factors_[n_ - 1] = factors_[n_];  // the new factor follows the shift
    }
    const Keyframe& last = kf_[n_ - 1];
    kf_[n_] = Keyframe{pre_.last(), pre_.state(last.x), last.b, z, sigma, (t - pre_.last()).template secondsAs<S>()};
    ++n_;
    if (!solve()) {  // the new keyframe goes; its IMU samples stay in the pre-integrator for the next fix
      --n_;
      return FixResult::kSolveFailed;
    }
    pre_.reset(newest().t, newest().b);
    return FixResult::kOk;
  }

 private:
  // d = x ⊟ x̄ (with the biases' difference) and its Jacobian: identity but the rotation's Jr⁻¹(d_θ).
  static BlockVec priorError(const Keyframe& k, const State& x_bar, const Bias& b_bar, BlockMat* J = nullptr) {
    BlockVec d;
    typename State::Jacobian J_x;
    d.template head<9>() = k.x.minus(x_bar, J ? &J_x : nullptr);
    d.template tail<6>() = k.b - b_bar;
    if (J) {
      J->setIdentity();
      J->template topLeftCorner<9, 9>() = J_x;
    }
    return d;
  }

  // The fix factor's whitened residual and Jacobian (3×15, zeros in the bias columns), Huber-weighted.
  void fixTerms(const Keyframe& k, Vec3& r, Eigen::Matrix<S, 3, kBlock>& J) const {
    const Mat3 R = k.x.R.rotation();
    const Vec3 Rl = R.lazyProduct(params_.lever);
    const S w = S(1) / k.fix_sigma;
    r = w * (k.x.p() + k.fix_dt * k.x.v() + Rl - k.fix);
    J.setZero();
    J.template block<3, 3>(0, 0) = w * Mat3::Identity();
    J.template block<3, 3>(0, 3) = (w * k.fix_dt) * Mat3::Identity();
    // ∂(R Exp(δθ) l)/∂δθ = −R [l]×
    J.template block<3, 3>(0, 6) = -w * R.lazyProduct(lie::detail::skew(params_.lever));
    using std::sqrt;
    const S e = r.norm();
    if (params_.huber > S(0) && e > params_.huber) {  // IRLS: √ρ'(e²) on both
      const S s = sqrt(params_.huber / e);
      r *= s;
      J *= s;
    }
  }

  // The motion factor between keyframes k and k+1 as the chain's binary rows k.
  template <class C>
  void setMotion(C& c, std::size_t k) {
    // The Jacobians go to members: 3.6 KB of them on the stack broke the firmware's 4 KB frame budget.
    const typename Factor::Residual r =
        factors_[k].residual(kf_[k].x, kf_[k + 1].x, kf_[k].b, kf_[k + 1].b, &J_xi_, &J_xj_, &J_bi_, &J_bj_);
    c.binaryJi(k) << J_xi_, J_bi_;
    c.binaryJj(k) << J_xj_, J_bj_;
    c.binaryR(k) = r;
  }
  template <class C>
  void setFix(C& c, std::size_t k) const {
    if (!kf_[k].hasFix()) return;
    Vec3 r;
    Eigen::Matrix<S, 3, kBlock> J;
    fixTerms(kf_[k], r, J);
    c.setUnary(k, J, r);
  }
  // The prior on keyframe 0, R (x ⊟ x̄) + r, as the chain's first rows, Jacobian R ∂(x ⊟ x̄)/∂x.
  template <class C>
  void resetChain(C& c, std::size_t n) {
    const BlockVec d = priorError(kf_[0], prior_x_, prior_b_, &J_prior_);
    c.reset(n, prior_R_.lazyProduct(J_prior_), prior_R_.lazyProduct(d) + prior_r_);
  }

  // The information keyframe 0 holds about keyframe 1 becomes the prior on keyframe 1; the window shifts.
  void marginalizeOldest() {
    resetChain(marg_, 2);
    setFix(marg_, 0);
    setMotion(marg_, 0);
    BlockMat R;
    BlockVec r;
    if (marg_.marginalFirst(R, r)) {
      prior_R_ = R;
      prior_r_ = r;
    } else {  // not finite: keep keyframe 1 loosely anchored rather than poisoned, and say so
      ++prior_resets_;
      prior_R_.setZero();
      for (int i = 0; i < kBlock; ++i) prior_R_(i, i) = S(1) / params_.first_sigma(i);
      prior_r_.setZero();
    }
    prior_x_ = kf_[1].x;
    prior_b_ = kf_[1].b;
    for (std::size_t k = 0; k + 1 < n_; ++k) {
      kf_[k] = kf_[k + 1];
      if (k + 2 < n_) factors_[k] = factors_[k + 1];
    }
    --n_;
    ++marginalized_;
  }

  // Gauss–Newton on the window; false (estimates unchanged) when a step cannot be computed.
  bool solve() {
    before_ = kf_;
    stats_ = SolveStats{};
    for (int it = 0; it < params_.max_iterations; ++it) {
      resetChain(chain_, n_);
      for (std::size_t k = 0; k < n_; ++k) {
        setFix(chain_, k);
        if (k + 1 < n_) setMotion(chain_, k);
      }
      if (!chain_.solve(dx_.data(), &stats_.cost)) {
        kf_ = before_;
        return false;
      }
      S step = S(0);
      for (std::size_t k = 0; k < n_; ++k) {
        kf_[k].x = kf_[k].x.plus(dx_[k].template head<9>());
        kf_[k].b += dx_[k].template tail<6>();
        step = std::fmax(step, dx_[k].cwiseAbs().maxCoeff());
      }
      stats_.iterations = it + 1;
      stats_.last_step = step;
      if (step < params_.step_tolerance) break;
    }
    return true;
  }

  Params params_;
  Model model_;
  Pre pre_;
  std::size_t n_ = 0, marginalized_ = 0, prior_resets_ = 0;
  std::array<Keyframe, N> kf_{};
  std::array<Factor, N> factors_;  // factors_[k]: keyframe k → k+1
  BlockMat prior_R_ = BlockMat::Zero();  // the prior R (x ⊟ x̄) + r on keyframe 0, square-root form
  BlockVec prior_r_ = BlockVec::Zero();
  State prior_x_{};
  Bias prior_b_ = Bias::Zero();
  Chain chain_;
  SqrtChain<S, kBlock, 2, 3, Factor::kResidualDim> marg_;  // keyframes 0 and 1 alone
  std::array<BlockVec, N> dx_{};
  // Scratch of solve() and setMotion(): members, not locals, to keep the stack frames small on firmware.
  std::array<Keyframe, N> before_{};
  BlockMat J_prior_;
  typename Factor::J_res_state J_xi_, J_xj_;
  typename Factor::J_res_calib J_bi_, J_bj_;
  SolveStats stats_;
};

}  // namespace wolfpack::solver::tiny
