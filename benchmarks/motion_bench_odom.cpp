// motion_bench (motion_bench.hpp): the odometry streams — 2D increments, twist, 3D increments, differential drive.
#include "motion_bench.hpp"

#include <wolfpack/motion/models/diffdrive.hpp>
#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/models/odom3d.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <cmath>

namespace {

using namespace wolfpack;
using namespace wolfpack::bench;
using motion::Track;

/// 100 Hz planar odometry increments of a robot at ~0.5 m/s, turning slowly.
const Stream<Eigen::Vector3d>& odom2dStream() {
  static const auto s = makeStream<Eigen::Vector3d>(100.0, [](double t, double dt) {
    const double v = 0.5 + 0.2 * std::sin(0.1 * t), w = 0.3 * std::sin(0.05 * t);
    return Eigen::Vector3d(v * dt, 0.001 * v * dt * std::cos(t), w * dt);
  });
  return s;
}

/// 70 Hz twist (v, ω), as MRCLAM's robots log it.
const Stream<Eigen::Vector2d>& twistStream() {
  static const auto s = makeStream<Eigen::Vector2d>(70.0, [](double t, double) {
    return Eigen::Vector2d(0.5 + 0.2 * std::sin(0.1 * t), 0.3 * std::sin(0.05 * t));
  });
  return s;
}

/// 100 Hz 3D odometry increments (dp, dθ).
const Stream<Eigen::Matrix<double, 6, 1>>& odom3dStream() {
  static const auto s = makeStream<Eigen::Matrix<double, 6, 1>>(100.0, [](double t, double dt) {
    Eigen::Matrix<double, 6, 1> u;
    u << 0.5 * dt, 0.02 * std::sin(t) * dt, 0.01 * std::cos(0.3 * t) * dt,  //
        0.05 * std::sin(0.2 * t) * dt, 0.03 * std::cos(0.4 * t) * dt, 0.3 * std::sin(0.05 * t) * dt;
    return u;
  });
  return s;
}

/// 100 Hz wheel angle increments (Δφ_L, Δφ_R) of 0.1 m wheels, 0.5 m apart.
const Stream<Eigen::Vector2d>& wheelStream() {
  static const auto s = makeStream<Eigen::Vector2d>(100.0, [](double t, double dt) {
    const double v = 0.5 + 0.2 * std::sin(0.1 * t), w = 0.3 * std::sin(0.05 * t);
    return Eigen::Vector2d((v - 0.25 * w) / 0.1 * dt, (v + 0.25 * w) / 0.1 * dt);
  });
  return s;
}

template <Track kTrack>
void StreamOdom2d(benchmark::State& s) {
  runModelStream<motion::Odom2d, kTrack>(s, [](auto x) { return motion::Odom2d<decltype(x)>(); }, odom2dStream(), {});
}
template <Track kTrack>
void StreamOdom2dTwist(benchmark::State& s) {
  runModelStream<motion::Odom2dTwist, kTrack>(s, [](auto x) { return motion::Odom2dTwist<decltype(x)>(); }, twistStream(), {});
}
template <Track kTrack>
void StreamOdom3d(benchmark::State& s) {
  runModelStream<motion::Odom3d, kTrack>(s, [](auto x) { return motion::Odom3d<decltype(x)>(); }, odom3dStream(), {});
}
template <Track kTrack>
void StreamDiffDrive(benchmark::State& s) {
  runModelStream<motion::DiffDrive, kTrack>(s, [](auto x) { return motion::DiffDrive<decltype(x)>(); }, wheelStream(),
                                            Eigen::Vector3d(0.1, 0.1, 0.5));
}

[[maybe_unused]] const bool registered = [] {
  using benchmark::RegisterBenchmark;
  const auto ms = benchmark::kMillisecond;
  RegisterBenchmark("stream/odom2d/all/double", StreamOdom2d<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/odom2d/delta/double", StreamOdom2d<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("stream/odom2d_twist/all/double", StreamOdom2dTwist<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/odom2d_twist/delta/double", StreamOdom2dTwist<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("stream/odom3d/all/double", StreamOdom3d<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/odom3d/delta/double", StreamOdom3d<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("stream/diffdrive/all/double", StreamDiffDrive<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/diffdrive/delta/double", StreamDiffDrive<Track::kDelta>)->Unit(ms);
  return true;
}();

}  // namespace
