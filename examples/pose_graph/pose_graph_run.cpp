// The one TU that instantiates the pose-graph solve (2D and 3D): see pose_graph_run.hpp, and
// pose_graph_instances.hpp for the functions the tests and the benchmark call from here.
#include "pose_graph_run.hpp"

#include "pose_graph_instances.hpp"

#include <wolfpack/io/g2o.hpp>
#include <wolfpack/plugins/relative_pose/pose_graph.hpp>

#include <chrono>
#include <filesystem>

namespace wolfpack::pose_graph {
WOLFPACK_POSE_GRAPH_INSTANCES(, Space2d)
WOLFPACK_POSE_GRAPH_INSTANCES(, Space3d)
}  // namespace wolfpack::pose_graph

namespace wolfpack::examples::pose_graph {
namespace pg = wolfpack::pose_graph;

namespace {

template <class Space>
RunResult solveAs(const io::G2oGraph& file, const RunOptions& o) {
  using Clock = std::chrono::steady_clock;
  RunResult r;
  r.dim = Space::kDim;
  r.repaired = file.repaired_lines.size();
  const auto graph = pg::fromG2o<Space>(file);
  r.vertices = graph.size();
  r.edges = graph.edges.size();
  const auto t0 = Clock::now();
  const auto initial = o.init == Init::kChordal ? pg::chordalInit(graph)
                       : o.init == Init::kOdometry ? pg::odometryInit(graph)
                                                   : graph.file_poses;
  r.init_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.initial_isotropic = pg::isotropicCost(graph, initial);
  r.initial_chi2 = pg::g2oChi2(graph, initial);
  const auto s = pg::solve(graph, initial, o.isotropic ? pg::Objective::kIsotropic : pg::Objective::kInformation, o.backend);
  r.final_isotropic = pg::isotropicCost(graph, s.poses);
  r.final_chi2 = pg::g2oChi2(graph, s.poses);
  r.solver_final_cost = s.report.final_cost;
  r.iterations = s.report.iterations;
  r.solved = s.report.solved;
  r.build_seconds = s.build_seconds;
  r.total_seconds = s.total_seconds;
  r.ceres_seconds = s.report.seconds;
  r.brief = s.report.brief;
  if (!o.out.empty()) io::writeG2o(o.out, pg::toG2o(graph, s.poses));
  return r;
}

}  // namespace

RunResult run(const std::string& g2o_path, const RunOptions& options) {
  io::G2oReadOptions read;
  read.repair_information = options.repair_information;
  const io::G2oGraph file = io::readG2o(g2o_path, read);
  if (file.dim == 3) return solveAs<Space3d>(file, options);
  return solveAs<Space2d>(file, options);  // fromG2o refuses a file of no record
}

std::optional<double> publishedOptimum(const std::string& g2o_path) {
  const std::string name = std::filesystem::path(g2o_path).filename().string();
  if (name == "intel.g2o") return 52.35;
  if (name == "manhattan.g2o") return 6432.0;
  if (name == "parking-garage.g2o") return 1.263;
  if (name == "sphere2500.g2o") return 1687.0;
  return std::nullopt;
}

}  // namespace wolfpack::examples::pose_graph
