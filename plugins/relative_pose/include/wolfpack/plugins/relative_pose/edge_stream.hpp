// wolfpack/plugins/relative_pose/edge_stream.hpp — a pose graph replayed as a robot's stream: its
// odometry edges as motion samples with their covariance, its other edges as loop-closure data that
// arrive with their newer vertex (issue 12, item 5: the loop closer on real data).
//
// What: toStream(graph) gives one StreamStep per vertex k, in order: the odometry edge (k−1 → k) as
// an increment with its covariance Σ (for motion::Odom2dWithCovariance / Odom3dWithCovariance), and
// every other edge whose newer vertex is k as a LoopEdgeDatum (target: the older vertex), plus one
// datum with no target, so that every vertex enters the loop closer's database. Σ is on
// RelativePose's error e_w (its rows: position, rotation), from g2o's information Λ through
// residualSqrtInformation (W = Lᵀ B): Σ = (WᵀW)⁻¹, so a factor weighted by Σ costs g2o's eᵀΛe.
// LoopEdgePolicy is the core LoopCloser's policy: a datum is similar (1) to the stored datum of its
// target vertex only; confirm returns its measurement; the factor is RelativePose<Space>.
//
// Minimal use (a whole online run: examples/pose_graph/pose_graph_online.cpp):
//   // in a Problem: Sensor<"odom", Odom2dSensor, Odom2dCovProcessor>,
//   //               Sensor<"loops", pose_graph::EdgeSensor, pose_graph::LoopEdgeCloser<Space2d>>
//   const auto stream = pose_graph::toStream(graph);   // graph: pose_graph::fromG2o<Space2d>(…)
//   for (const pose_graph::StreamStep<Space2d>& step : stream) {  // vertex k, at t = k s:
//     using Odometry = motion::Odom2dWithCovariance<double>;   // est.process<"odom">(t, sample), then
//     samples.push_back(Odometry::sample(step.odometry.vector(), step.odometry.covariance));
//     loop_data += step.loops.size() - 1;                       // est.process<"loops">(t, d) for each d
//   }
//
// Invariants: an edge measured from the newer vertex to the older (g2o allows both) is inverted, its
// covariance carried by the first-order map of the two errors (exact at zero error); every edge of
// the graph is in the stream exactly once, as the odometry of a step or as one loop datum.
//
// WARNING
//  * The stream needs an edge (k−1, k) for every k ≥ 1 (the odometry chain): toStream throws
//    std::invalid_argument naming the first vertex without one.
//  * In 3D g2o's rotation error is the quaternion's vector part: Σ matches it to second order (as
//    pose_graph::solve's Objective::kInformation does).
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/so3.hpp>
#include <wolfpack/plugins/relative_pose/pose_graph.hpp>
#include <wolfpack/plugins/relative_pose/relative_pose_factor.hpp>
#include <wolfpack/problem/processors/loop_closer.hpp>
#include <wolfpack/state/space.hpp>

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wolfpack::pose_graph {

/// A relative pose of vertex j in vertex i, its covariance on RelativePose's error.
template <class Space>
struct EdgeMeasurement {
  static constexpr int kDim = Space::kDim, kInfo = Graph<Space>::kInfo;
  Eigen::Matrix<double, kDim, 1> z_p = Eigen::Matrix<double, kDim, 1>::Zero();
  KeyGroup<key::O, Space> R_z = KeyGroup<key::O, Space>::identity();
  Eigen::Matrix<double, kInfo, kInfo> covariance = Eigen::Matrix<double, kInfo, kInfo>::Identity();
  /// (z_p, Log R_z): the increment of a motion sample and the feature's measurement vector.
  Eigen::Matrix<double, kInfo, 1> vector() const {
    Eigen::Matrix<double, kInfo, 1> v;
    v << z_p, R_z.log();
    return v;
  }
};

/// At vertex `vertex`'s time: the measurement of it in the frame of the older vertex `target`
/// (target < 0: no measurement, the vertex only enters the database).
template <class Space>
struct LoopEdgeDatum {
  int vertex = 0;
  int target = -1;
  EdgeMeasurement<Space> m{};
};

template <class Space>
struct StreamStep {
  int vertex = 0;
  EdgeMeasurement<Space> odometry{};         ///< (vertex − 1 → vertex); unused at vertex 0
  std::vector<LoopEdgeDatum<Space>> loops;   ///< the vertex's own datum first, then its loop edges
};

template <class Space>
struct LoopEdgePolicy {
  using Datum = LoopEdgeDatum<Space>;
  using Measurement = EdgeMeasurement<Space>;
  using Factor = RelativePose<Space>;

  static bool valid(const Datum& d) {
    return d.m.z_p.allFinite() && d.m.R_z.coeffs().allFinite() && d.m.covariance.allFinite();
  }
  static double similarity(const Datum& current, const Datum& stored) {
    return current.target >= 0 && stored.vertex == current.target ? 1.0 : 0.0;
  }
  static std::optional<Measurement> confirm(const Datum& current, const Datum&) {
    if (current.target < 0) return std::nullopt;
    return current.m;
  }
  static std::optional<Factor> factor(const Measurement& m) {
    const auto W = sqrtInformation(m.covariance);
    if (!W) return std::nullopt;
    return Factor(m.z_p, m.R_z, *W);
  }
  static auto vector(const Measurement& m) { return m.vector(); }
  static const auto& covariance(const Measurement& m) { return m.covariance; }
};

template <class Space>
using LoopEdgeCloser = LoopCloser<"loop_edges", LoopEdgePolicy<Space>>;

/// An edge's measurement with the covariance whose RelativePose factor costs g2o's χ² term.
template <class Space>
EdgeMeasurement<Space> measurementOf(const typename Graph<Space>::Edge& e) {
  EdgeMeasurement<Space> m;
  m.z_p = e.z_p;
  m.R_z = e.R_z;
  m.covariance = residualCovariance(e);  // (WᵀW)⁻¹, W = residualSqrtInformation(e)
  return m;
}

/// The same relative pose measured the other way (i in j), Σ' = A Σ Aᵀ with e' ≈ A e:
/// e'_p = −R_zᵀ e_p − [R_zᵀ z_p]× e_θ, e'_θ = −R_z e_θ (2D: [v]× e_θ ≡ −S v e_θ, R_z e_θ = e_θ).
template <class Space>
EdgeMeasurement<Space> inverted(const EdgeMeasurement<Space>& m) {
  constexpr int d = Space::kDim, n = EdgeMeasurement<Space>::kInfo;
  const Eigen::Matrix<double, d, d> Rt = m.R_z.rotation().transpose();
  const Eigen::Matrix<double, d, 1> q = Rt * m.z_p;
  Eigen::Matrix<double, n, n> A = Eigen::Matrix<double, n, n>::Zero();
  A.template topLeftCorner<d, d>() = -Rt;
  if constexpr (d == 2) {
    A.template block<2, 1>(0, 2) = Eigen::Vector2d(-q.y(), q.x());  // S q, S = [0 −1; 1 0]
    A(2, 2) = -1.0;
  } else {
    A.template block<3, 3>(0, 3) = -lie::detail::skew(q);
    A.template block<3, 3>(3, 3) = -m.R_z.rotation();
  }
  EdgeMeasurement<Space> out;
  out.z_p = -q;
  out.R_z = m.R_z.inverse();
  out.covariance = A * m.covariance * A.transpose();
  return out;
}

/// The graph as a stream of vertices (see the top of this file).
template <class Space>
std::vector<StreamStep<Space>> toStream(const Graph<Space>& g) {
  std::vector<StreamStep<Space>> steps(g.size());
  std::vector<char> has_odometry(g.size(), 0);
  for (std::size_t k = 0; k < g.size(); ++k) {
    steps[k].vertex = static_cast<int>(k);
    steps[k].loops.push_back(LoopEdgeDatum<Space>{static_cast<int>(k), -1, {}});
  }
  for (const auto& e : g.edges) {
    const int newer = std::max(e.i, e.j), older = std::min(e.i, e.j);
    auto& step = steps[static_cast<std::size_t>(newer)];
    const EdgeMeasurement<Space> m = e.i < e.j ? measurementOf<Space>(e) : inverted(measurementOf<Space>(e));
    if (newer == older + 1 && !has_odometry[static_cast<std::size_t>(newer)]) {
      step.odometry = m;
      has_odometry[static_cast<std::size_t>(newer)] = 1;
    } else {
      step.loops.push_back(LoopEdgeDatum<Space>{newer, older, m});
    }
  }
  for (std::size_t k = 1; k < g.size(); ++k)
    if (!has_odometry[k])
      throw std::invalid_argument("pose_graph::toStream: no odometry edge from vertex " + std::to_string(g.ids[k - 1]) +
                                  " to vertex " + std::to_string(g.ids[k]) + ": the stream needs the chain");
  return steps;
}

}  // namespace wolfpack::pose_graph
