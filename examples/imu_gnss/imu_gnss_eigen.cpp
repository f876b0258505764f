// examples/imu_gnss/imu_gnss_eigen.cpp — runEigen(): the example's run with the same Problem on the
// Eigen back-end (solver/eigen/), its own TU so that it compiles beside imu_gnss_estimator.cpp
// (imu_gnss --backend eigen, benchmarks/backends_bench).
#include "imu_gnss.hpp"
#include "imu_gnss_run.hpp"

#include <stdexcept>

namespace wolfpack::examples::imu_gnss {

Report runEigen(const Inputs& in, Estimator::Params params, const RunOptions& opt) {
  if (opt.at_end) throw std::invalid_argument("imu_gnss runEigen: RunOptions::at_end takes the Ceres Estimator only");
  const std::optional<Report::Rest> rest = prepareParams(in, params, opt);
  EigenEstimator::Params d;
  d.first_frame = params.first_frame;
  d.sensors = params.sensors;
  d.processors = params.processors;
  d.manager = params.manager;
  d.map = params.map;
  d.prune_empty_parents = params.prune_empty_parents;
  d.backend.max_iterations = params.backend.max_iterations;
  d.backend.function_tolerance = params.backend.function_tolerance;
  d.backend.gradient_tolerance = params.backend.gradient_tolerance;
  d.backend.parameter_tolerance = params.backend.parameter_tolerance;
  d.backend.initial_trust_region_radius = params.backend.initial_trust_region_radius;
  return detail::runWith<EigenEstimator>(in, d, rest, opt);
}

}  // namespace wolfpack::examples::imu_gnss
