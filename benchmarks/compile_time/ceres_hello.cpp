// The yardstick of compile_time_bench: what Ceres' own hello world does (minimize ½(10 − x)² with an
// autodiff cost), so wolfpack's TUs are compared with the cheapest Ceres program in the same run.
#include <ceres/ceres.h>

#include <cstdio>

namespace {
struct Residual {
  template <class T>
  bool operator()(const T* const x, T* r) const {
    r[0] = T(10.0) - x[0];
    return true;
  }
};
}  // namespace

int main() {
  double x = 0.5;
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Residual, 1, 1>(new Residual), nullptr, &x);
  ceres::Solver::Options options;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  std::printf("%s\nx = %g\n", summary.BriefReport().c_str(), x);
  return 0;
}
