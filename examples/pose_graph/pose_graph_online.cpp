// The online replay of a pose graph (pose_graph_run.hpp, runOnline): a Problem of one motion
// processor (odometry edges with their covariance) and the core's loop closer (the other edges),
// 2D and 3D, instantiated in this TU only.
#include "pose_graph_run.hpp"

#include "pose_graph_instances.hpp"  // fromG2o, g2oChi2: compiled in pose_graph_run.cpp

#include <wolfpack/io/g2o.hpp>
#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/plugins/relative_pose/edge_stream.hpp>
#include <wolfpack/plugins/relative_pose/pose_graph.hpp>
#include <wolfpack/problem/health.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/solver/ceres/backend.hpp>
#include <wolfpack/tree/estimates.hpp>

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace wolfpack::examples::pose_graph {
namespace pg = wolfpack::pose_graph;

namespace {

template <class Space>
using OdometryEdges = std::conditional_t<Space::kDim == 2, Odom2dCovProcessor, Odom3dCovProcessor>;
template <class Space>
using Online = Problem<Space, Sensor<"odom", Odom2dSensor, OdometryEdges<Space>>,
                       Sensor<"loops", pg::EdgeSensor, pg::LoopEdgeCloser<Space>>, CeresBackend>;

template <class Space>
OnlineResult runAs(const io::G2oGraph& file, const OnlineOptions& o) {
  using Clock = std::chrono::steady_clock;
  using Est = Online<Space>;
  using Model = typename OdometryEdges<Space>::Model;
  OnlineResult r;
  r.dim = Space::kDim;
  const auto graph = pg::fromG2o<Space>(file);
  r.vertices = graph.size();
  r.edges = graph.edges.size();
  const auto stream = pg::toStream(graph);

  typename Est::Params p;
  p.first_frame.mode = PriorMode::kFix;  // vertex 0 at the identity: the gauge
  p.first_frame.blocks[0].value = Eigen::VectorXd::Zero(Space::kDim);
  p.first_frame.blocks[1].value = Eigen::VectorXd::Zero(Space::kDim == 2 ? 1 : 3);
  auto& odom = std::get<0>(p.processors);
  odom.vote.max_time_span = 0.5;  // vertices 1 s apart: a keyframe per odometry edge
  odom.preintegrator.max_gap = Duration::fromSeconds(2.0);
  odom.time_tolerance = 0.01;
  auto& loops = std::get<1>(p.processors);
  loops.time_tolerance = 0.01;
  loops.min_keyframes_apart = 1;  // an edge to the previous vertex (a second one) is a loop datum too
  p.backend = o.backend;
  Est est(p);

  const auto t0 = Clock::now();
  SolveReport last;
  for (const auto& step : stream) {
    const TimeStamp t = TimeStamp::fromSeconds(static_cast<double>(step.vertex));
    const auto u = Model::sample(step.vertex == 0 ? decltype(step.odometry.vector())::Zero() : step.odometry.vector(),
                                 step.odometry.covariance);
    if (est.template process<"odom">(t, u) != motion::Status::kOk)
      throw std::runtime_error("pose_graph online: the odometry edge into vertex " + std::to_string(graph.ids[static_cast<std::size_t>(step.vertex)]) +
                               " was refused");
    for (const auto& d : step.loops) {
      if (d.target >= 0) ++r.loop_data;
      static_cast<void>(est.template process<"loops">(t, d));  // every status is in the health summary
    }
    const bool last_step = step.vertex + 1 == static_cast<int>(stream.size());
    if (last_step) est.backend().setParams(o.final_backend);
    if (last_step || (step.vertex > 0 && static_cast<std::size_t>(step.vertex) % o.solve_every == 0)) {
      const auto s0 = Clock::now();
      last = est.solve();
      ++r.solves;
      r.last_solve_seconds = std::chrono::duration<double>(Clock::now() - s0).count();
    }
  }
  r.stream_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.solved = last.solved;
  r.keyframes = est.tree().numFrames();
  r.closures = est.template processorOf<"loops">().closureStats().closures;
  std::ostringstream health;
  health << describe(est.health());
  r.health = health.str();
  if (r.keyframes != graph.size())
    throw std::runtime_error("pose_graph online: " + std::to_string(r.keyframes) + " keyframes for " +
                             std::to_string(graph.size()) + " vertices");
  std::vector<pg::Pose<Space>> poses;
  poses.reserve(graph.size());
  for (const auto& k : tree::keyframeEstimates(est.tree()))
    poses.push_back({k.state.template get<key::P>(), k.state.template get<key::O>()});
  r.final_chi2 = pg::g2oChi2(graph, poses);

  return r;
}

}  // namespace

OnlineResult runOnline(const std::string& g2o_path, const OnlineOptions& options) {
  if (options.solve_every == 0) throw std::invalid_argument("pose_graph online: solve_every must be at least 1");
  const io::G2oGraph file = io::readG2o(g2o_path);
  OnlineResult r = file.dim == 3 ? runAs<Space3d>(file, options) : runAs<Space2d>(file, options);
  // The batch optimum to compare with: run()'s solve (pose_graph_run.cpp instantiates it; not again here).
  RunOptions batch;
  batch.init = Init::kChordal;
  batch.isotropic = false;  // g2o's χ², the objective the online estimate minimizes
  batch.backend = options.final_backend;
  const RunResult b = run(g2o_path, batch);
  r.batch_chi2 = b.final_chi2;
  r.batch_seconds = b.init_seconds + b.total_seconds;
  return r;
}

}  // namespace wolfpack::examples::pose_graph
