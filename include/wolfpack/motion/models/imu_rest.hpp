// wolfpack/motion/models/imu_rest.hpp — the gyroscope bias from a rest at the start of a run.
//
// What: motion::ImuRest<S> reads the first IMU samples of a platform that starts at rest and
//   measures how long the rest lasts and what the gyroscope reads during it. At rest the angular
//   rate is zero, so the gyroscope's mean is its bias b_g; the rest ends at the first block of
//   samples whose mean departs from the rest's (a rotation, or an acceleration on the
//   accelerometer), or at max_span. The result is a prior on b_g: the mean, and its standard error
//   from the spread of the block means (vibration is correlated within a block, not across blocks).
//
// Why: heading is unobservable while a platform rests, and so is the bias about gravity; with no
//   prior on it the heading drifts at b_g until motion makes it observable (EuRoC V1_01: 0.077 rad/s,
//   42° at 10 s). OpenVINS's static initializer does the same for the same reason.
//
// Minimal use:
//   motion::ImuRest<double> rest;                    // 0.25 s blocks, a rest of 1 s at least
//   for (const auto& [t, u] : samples)                 // u = (acc, gyro), the Imu model's order
//     if (rest.add(t, u) != motion::RestState::kCollecting) break;
//   if (rest.close() == motion::RestState::kRest)      // close(): the samples may end in the rest
//     gyro_prior = rest.updateGyroPrior(gyro_prior);   // {mean, sigma} of b_g, with the rest's
//
// WARNING
//  * Only the user knows that the platform starts at rest: a constant rotation looks like a bias to
//    an IMU. Use it when the run starts still (or moves without rotating, e.g. straight and level).
//  * The samples it reads are not consumed: feed them to the estimator as well. They inform the
//    bias twice only about the axes the estimator already observes (the heading axis it does not).
//  * Heap-free and exception-free (firmware-safe); a non-finite or out-of-order sample is counted
//    (refused()) and skipped, a gap longer than a block ends the rest.
#pragma once

#include <wolfpack/state/time_stamp.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace wolfpack::motion {

enum class RestState : std::uint8_t {
  kCollecting,  // still reading the rest
  kRest,        // a rest of at least min_span was found: gyroMean()/gyroSigma() are the prior
  kTooShort,    // the rest ended (or the stream paused) before min_span: no estimate
};

constexpr const char* toString(RestState s) noexcept {
  switch (s) {
    case RestState::kCollecting: return "collecting";
    case RestState::kRest: return "rest";
    case RestState::kTooShort: return "too short";
  }
  return "unknown";
}

template <class S>
struct ImuRestParams {
  Duration block = Duration::fromMilliseconds(250);
  // A block whose mean differs from the rest's by more than this ends the rest. Motor vibration
  // moves a 0.25 s gyro mean of a hovering-ready drone by ±0.015 rad/s (EuRoC V1_01), its first
  // rotation by ≥ 0.04; an accelerometer block mean moves by the acceleration.
  S max_gyro_change = S(0.03);   // [rad/s]
  S max_accel_change = S(0.5);   // [m/s²]
  Duration min_span = Duration::fromSeconds(1.0);
  Duration max_span = Duration::fromSeconds(10.0);
};

template <class S>
class ImuRest {
 public:
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Vec6 = Eigen::Matrix<S, 6, 1>;
  using Params = ImuRestParams<S>;

  explicit ImuRest(const Params& p = {}) : params_(p) {}

  /// One sample u = (acc, gyro) at t; the state after it. Once not kCollecting, samples are ignored.
  RestState add(TimeStamp t, const Vec6& u) {
    if (state_ != RestState::kCollecting) return state_;
    if (!u.allFinite() || (started_ && t <= last_t_)) {
      ++refused_;
      return state_;
    }
    if (!started_) {
      started_ = true;
      begin_ = block_begin_ = accepted_end_ = t;
    } else if (t - last_t_ > params_.block) {
      return finish();  // a pause: nothing vouches for the platform in it (the open block is dropped)
    }
    if (t - block_begin_ >= params_.block) {
      if (closeBlock(t)) return state_;
      block_begin_ = t;
    }
    block_sum_ += u;
    ++block_n_;
    last_t_ = t;
    return state_;
  }

  /// No more samples (the stream ended while collecting): the rest so far, its open block dropped.
  RestState close() { return state_ == RestState::kCollecting ? finish() : state_; }

  RestState state() const { return state_; }
  TimeStamp begin() const { return begin_; }
  TimeStamp end() const { return end_; }          // the rest is [begin, end) once not kCollecting
  int blocks() const { return blocks_; }
  std::uint32_t refused() const { return refused_; }
  Vec3 gyroMean() const { return mean_.template tail<3>(); }
  Vec3 accelMean() const { return mean_.template head<3>(); }
  /// Standard error of gyroMean(), per axis: the block means' spread over √blocks.
  Vec3 gyroSigma() const {
    if (blocks_ < 2) return Vec3::Constant(S(-1));
    return (m2_.template tail<3>() / S(blocks_ - 1)).cwiseSqrt() / std::sqrt(S(blocks_));
  }

  struct Belief {
    Vec3 mean, sigma;
  };
  /// A prior N(mean, σ²) on b_g updated by this rest, per axis (information adds). Needs kRest;
  /// an axis whose prior σ is ≤ 0 or not finite (or its mean not finite) has none: the rest's alone.
  Belief updateGyroPrior(const Belief& prior) const {
    Belief out{gyroMean(), gyroSigma()};
    for (int i = 0; i < 3; ++i) {
      if (!(out.sigma(i) > S(0))) continue;  // noise-free samples: the rest's mean is exact
      if (!(prior.sigma(i) > S(0)) || !std::isfinite(prior.sigma(i)) || !std::isfinite(prior.mean(i))) continue;
      const S w_p = S(1) / (prior.sigma(i) * prior.sigma(i)), w_r = S(1) / (out.sigma(i) * out.sigma(i));
      out.mean(i) = (w_p * prior.mean(i) + w_r * out.mean(i)) / (w_p + w_r);
      out.sigma(i) = S(1) / std::sqrt(w_p + w_r);
    }
    return out;
  }

 private:
  // The block [block_begin_, t) is complete: true if that ended the rest.
  bool closeBlock(TimeStamp t) {
    const Vec6 m = block_sum_ / S(block_n_);
    block_sum_.setZero();
    block_n_ = 0;
    if (blocks_ > 0) {
      const Vec6 d = (m - mean_).cwiseAbs();
      if ((d.template head<3>().array() > params_.max_accel_change).any() ||
          (d.template tail<3>().array() > params_.max_gyro_change).any()) {
        finish();
        return true;
      }
    }
    ++blocks_;  // Welford's update of the block means' mean and spread
    const Vec6 delta = m - mean_;
    mean_ += delta / S(blocks_);
    m2_ += delta.cwiseProduct(m - mean_);
    accepted_end_ = t;
    if (t - begin_ >= params_.max_span) {
      finish();
      return true;
    }
    return false;
  }

  RestState finish() {
    end_ = accepted_end_;
    state_ = (blocks_ >= 2 && end_ - begin_ >= params_.min_span) ? RestState::kRest : RestState::kTooShort;
    return state_;
  }

  Params params_;
  RestState state_ = RestState::kCollecting;
  bool started_ = false;
  TimeStamp begin_{}, end_{}, block_begin_{}, last_t_{}, accepted_end_{};
  Vec6 block_sum_ = Vec6::Zero(), mean_ = Vec6::Zero(), m2_ = Vec6::Zero();
  int block_n_ = 0, blocks_ = 0;
  std::uint32_t refused_ = 0;
};

}  // namespace wolfpack::motion
