// wolfpack/motion/status.hpp — what a motion-layer call says about the input it was given.
//
// The motion layer builds for firmware without exceptions, so a refused input is reported by a
// status the caller must look at ([[nodiscard]] on every call that returns one). A refused call
// leaves the pre-integrator exactly as it was: buffer, delta, covariance and calibration Jacobian.
//
//   if (auto s = preint.integrate(t, u); s != motion::Status::kOk) log(motion::describe(s));
//
// WARNING
//  * kGap means the sample is too far from the last one to integrate; the stream is not lost: the
//    caller restarts the integration (a new keyframe, `reset(t, calib)`) or accepts the gap with a
//    larger `max_gap`.
//  * kBufferFull means the buffer capacity (a template argument) is reached; make a keyframe.
//  * kBeyondRange: finite but no sensor of the kind reads it (a gyro sample of 1e155 rad/s made
//    the state NaN, and Ceres aborted the process on it). The model says what its range is.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace wolfpack::motion {

enum class Status : std::uint8_t {
  kOk = 0,
  kNonFinite,    // NaN or Inf in the sample or its time step
  kOutOfOrder,   // stamp earlier than the last integrated sample
  kDuplicate,    // stamp equal to the last integrated sample
  kGap,          // time step longer than Params::max_gap
  kBufferFull,   // buffer capacity reached
  kNotStarted,   // no origin yet: call reset(t, calib) first
  kOutOfRange,   // a query or split time outside the buffered interval
  kBadCovariance,  // a measurement covariance that is not symmetric positive definite
  kBeyondRange,    // a finite sample beyond the sensor's measurement range (e.g. ImuParams::gyro_range)
  kTooFarAhead,    // a datum stamped further after the newest keyframe than its processor waits for
};

/// How many statuses there are (the last enumerator + 1): for tables indexed by status.
inline constexpr std::size_t kStatusCount = static_cast<std::size_t>(Status::kTooFarAhead) + 1;

/// A short name for tables and summaries ("non-finite", "duplicate", …).
constexpr std::string_view shortName(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kNonFinite: return "non-finite";
    case Status::kOutOfOrder: return "out of order";
    case Status::kDuplicate: return "duplicate";
    case Status::kGap: return "gap";
    case Status::kBufferFull: return "buffer full";
    case Status::kNotStarted: return "not started";
    case Status::kOutOfRange: return "out of range";
    case Status::kBadCovariance: return "bad covariance";
    case Status::kBeyondRange: return "beyond the sensor's range";
    case Status::kTooFarAhead: return "too far ahead";
  }
  return "unknown status";
}

constexpr std::string_view describe(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kNonFinite: return "sample refused: NaN or Inf in the data";
    case Status::kOutOfOrder: return "sample refused: time stamp earlier than the last sample";
    case Status::kDuplicate: return "sample refused: time stamp equal to the last sample";
    case Status::kGap: return "sample refused: time step longer than max_gap";
    case Status::kBufferFull: return "sample refused: motion buffer is full";
    case Status::kNotStarted: return "refused: no origin, call reset() first";
    case Status::kOutOfRange: return "refused: time outside the buffered interval";
    case Status::kBadCovariance: return "measurement refused: covariance not symmetric positive definite";
    case Status::kBeyondRange: return "sample refused: beyond the sensor's measurement range";
    case Status::kTooFarAhead: return "datum refused: stamped too far ahead of the newest keyframe (max_lead)";
  }
  return "unknown status";
}

}  // namespace wolfpack::motion
