// fuzz/params_fuzz.cpp — libFuzzer harness for the JSON parameter loader of two compositions: the
// first byte picks the Problem (WOLF's 2D hello world with a sliding window; the GNSS + IMU example's
// estimator), the rest is the JSON. Reading, finish() (unread keys) and constructing the Problem may
// refuse the input only with params::Error (reading) or std::invalid_argument (what the Problem's
// constructor checks across parameters); anything else is a finding.
#include "../examples/imu_gnss/imu_gnss.hpp"
#include "../tests/problem/hello_world.hpp"

#include <wolfpack/params/params.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/solver/ceres/backend_params_json.hpp>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

namespace {

template <class ProblemT>
void loadOrRefuse(std::string_view json) {
  try {
    wolfpack::params::Reader root(wolfpack::params::parse(json));
    const auto params = wolfpack::readProblemParams<ProblemT>(root);
    root.finish();
    const ProblemT problem(params);
    static_cast<void>(problem);
  } catch (const wolfpack::params::Error&) {
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view json(reinterpret_cast<const char*>(data + 1), size - 1);
  if (data[0] % 2 == 0) {
    loadOrRefuse<wolfpack::test::hello::EstimatorWith<wolfpack::SlidingWindow>>(json);
  } else {
    loadOrRefuse<wolfpack::examples::imu_gnss::Estimator>(json);
  }
  return 0;
}
