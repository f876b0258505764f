// IMU pre-integration on real data: EuRoC V1_01_easy (ADIS16448, 200 Hz). From every 20 Hz
// full-state ground-truth row i (IMU frame: p, q, v, biases), pre-integrate the recorded IMU over
// the next H seconds with the ground-truth biases as calibration, predict x_j = x_i ⊞ Δ(c), and compare
// with the ground truth at t_j (interpolated at the last IMU stamp used). Horizons 1 s and 5 s, over
// the whole sequence. Reference figures for this procedure: median position error ≈ 2 cm after 1 s and
// ≈ 0.6 m after 5 s (shared/data/README.md).
// One test case per horizon, so ctest runs them side by side. The 1 s run integrates everything
// (covariance and J_Δ_c on real data); the 5 s run (2.7 M samples, 80 % of the work) integrates Δ̄
// only (Track::kDelta): the prediction uses Δ̄ alone, since the calibration is the one of reset().
#include "support/data.hpp"

#include <wolfpack/io/euroc.hpp>
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace wolfpack;

namespace {

struct Errors {
  std::vector<double> p, v, r_deg;
  int refused = 0;  // samples the pre-integrator refused (none expected: the file is clean)
};

double percentile(std::vector<double> x, double q) {
  std::sort(x.begin(), x.end());
  return x[std::min(x.size() - 1, static_cast<std::size_t>(q * (x.size() - 1) + 0.5))];
}

template <motion::Track kTrack>
Errors deadReckon(const std::vector<io::EurocImuSample>& imu, const std::vector<io::EurocState>& gt,
                  const motion::Imu<double>& model, double horizon_s) {
  using Pre = motion::Preintegrator<motion::Imu, double, 1100, kTrack>;
  Pre pre(model);
  Errors e;
  const Duration horizon = Duration::fromSeconds(horizon_s);
  auto first_after = [&](TimeStamp t) {
    return std::upper_bound(imu.begin(), imu.end(), t, [](TimeStamp x, const io::EurocImuSample& s) { return x < s.t; });
  };
  for (const io::EurocState& x_i : gt) {
    const TimeStamp t_end = x_i.t + horizon;
    if (t_end > gt.back().t || x_i.t < imu.front().t) continue;
    motion::Imu<double>::Calib c;
    c << x_i.b_a, x_i.b_g;
    pre.reset(x_i.t, c);
    for (auto it = first_after(x_i.t); it != imu.end() && it->t <= t_end; ++it) {
      motion::Imu<double>::Data u;
      u << it->acc, it->gyro;
      if (pre.integrate(it->t, u) != motion::Status::kOk) ++e.refused;
    }
    const motion::NavState<double> x0(x_i.p, x_i.v, lie::SO3d(x_i.q));
    // c is the calibration of reset(): Δ(c) = Δ̄ (kDelta keeps no J_Δ_c to apply).
    const auto delta = kTrack == motion::Track::kAll ? pre.correctedDelta(c) : pre.delta();
    const motion::NavState<double> x_pred = pre.model().plus(x0, delta, pre.duration());
    const io::EurocState truth = io::interpolate(gt, pre.last());
    e.p.push_back((x_pred.p() - truth.p).norm());
    e.v.push_back((x_pred.v() - truth.v).norm());
    e.r_deg.push_back(x_pred.R.minus(lie::SO3d(truth.q)).norm() * 180.0 / M_PI);
  }
  return e;
}

struct EurocRun {
  std::vector<io::EurocImuSample> imu;
  std::vector<io::EurocState> gt;
  motion::Imu<double> model;
};

EurocRun loadEuroc() {
  const std::string dir = "euroc_v1_01_easy/";
  auto imu = io::readEurocImu(test::dataPath(dir + "mav0/imu0/data.csv"));
  auto gt = io::readEurocGroundTruth(test::dataPath(dir + "groundtruth_V1_01_easy_fullstate_20hz.csv"));
  const auto sensor = io::readEurocImuSensor(test::dataPath(dir + "mav0/imu0/sensor.yaml"));
  motion::ImuParams<double> p;
  p.acc_noise = sensor.acc_noise;
  p.gyro_noise = sensor.gyro_noise;
  p.acc_drift = sensor.acc_drift;
  p.gyro_drift = sensor.gyro_drift;
  p.R_b_s = sensor.T_B_S.topLeftCorner<3, 3>();  // identity for EuRoC: the IMU frame is the body frame
  return {std::move(imu), std::move(gt), motion::Imu<double>(p)};
}

void report(const char* name, const Errors& e) {
  std::printf("EuRoC V1_01 dead reckoning %s over %zu starts: position median %.4f p90 %.4f max %.4f m | "
              "velocity median %.4f p90 %.4f max %.4f m/s | rotation median %.3f p90 %.3f max %.3f deg\n",
              name, e.p.size(), percentile(e.p, 0.5), percentile(e.p, 0.9), percentile(e.p, 1.0),
              percentile(e.v, 0.5), percentile(e.v, 0.9), percentile(e.v, 1.0), percentile(e.r_deg, 0.5),
              percentile(e.r_deg, 0.9), percentile(e.r_deg, 1.0));
}

}  // namespace

// Bounds = measured (g++ 12, x86-64, this procedure) plus a margin, written beside each.
TEST_CASE("motion: EuRoC V1_01 IMU dead reckoning from the ground truth, 1 s", "[motion][euroc][data]") {
  const EurocRun run = loadEuroc();
  const Errors e1 = deadReckon<motion::Track::kAll>(run.imu, run.gt, run.model, 1.0);
  report("1 s", e1);
  REQUIRE(e1.p.size() > 2800);
  CHECK(e1.refused == 0);
  CHECK(percentile(e1.p, 0.5) < 0.030);     // measured 0.0231 m
  CHECK(percentile(e1.p, 0.9) < 0.042);     // measured 0.0319 m
  CHECK(percentile(e1.v, 0.5) < 0.060);     // measured 0.0462 m/s
  CHECK(percentile(e1.r_deg, 0.5) < 0.17);  // measured 0.126 deg
}

TEST_CASE("motion: EuRoC V1_01 IMU dead reckoning from the ground truth, 5 s", "[motion][euroc][data]") {
  const EurocRun run = loadEuroc();
  const Errors e5 = deadReckon<motion::Track::kDelta>(run.imu, run.gt, run.model, 5.0);
  report("5 s", e5);
  REQUIRE(e5.p.size() > 2700);
  CHECK(e5.refused == 0);
  CHECK(percentile(e5.p, 0.5) < 0.70);      // measured 0.554 m
  CHECK(percentile(e5.p, 1.0) < 1.25);      // measured 0.987 m
  CHECK(percentile(e5.v, 0.5) < 0.29);      // measured 0.228 m/s
  CHECK(percentile(e5.r_deg, 0.5) < 0.40);  // measured 0.306 deg
}
