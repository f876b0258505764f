// The worked example of tests/params: a plain parameter struct and its reader.
//
// The struct itself stays free of JSON (it could live in an embedded-safe motion/ header); the
// reader is a free function found by ADL, declared where params/ may be included.
#pragma once

#include "wolfpack/params/params.hpp"

namespace wolfpack_test {

struct ImuNoiseParams {
  double acc_noise = 0.0;    // [m/s²/√Hz], required
  double gyro_noise = 0.0;   // [rad/s/√Hz], required
  double acc_drift = 1e-4;   // [m/s³/√Hz], optional: default as declared
  double gyro_drift = 1e-5;  // [rad/s²/√Hz], optional: default as declared
};

inline void readParams(wolfpack::params::Reader& r, ImuNoiseParams& p) {
  namespace params = wolfpack::params;
  p.acc_noise = r.required<double>("acc_noise", params::positive());
  p.gyro_noise = r.required<double>("gyro_noise", params::positive());
  p.acc_drift = r.optional("acc_drift", p.acc_drift, params::nonNegative());
  p.gyro_drift = r.optional("gyro_drift", p.gyro_drift, params::nonNegative());
}

}  // namespace wolfpack_test
