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
  eigen_backend::Params backend;
  static_cast<solver::TrustRegionOptions&>(backend) = params.backend;  // the shared options; Ceres' own stay behind
  const EigenEstimator::Params d = withBackend<EigenBackend>(params, backend);
  return detail::runWith<EigenEstimator>(in, d, rest, opt);
}

}  // namespace wolfpack::examples::imu_gnss
