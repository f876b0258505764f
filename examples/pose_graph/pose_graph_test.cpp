// The pose-graph solve on the benchmark sets (issue 12, item 1): SE-Sync's published optima reached
// from the chordal initialization, each cost the solver minimizes equal to the cost as its authors
// define it, the full-information objective weighted by Lᵀ, and graphs that cannot be solved refused
// with their reason.
#include "pose_graph_run.hpp"

#include "support/data.hpp"
#include "support/temp_files.hpp"

#include <wolfpack/io/g2o.hpp>
#include <wolfpack/plugins/relative_pose/pose_graph.hpp>

#include "pose_graph_instances.hpp"  // compiled in pose_graph_run.cpp

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace wolfpack;
namespace run = wolfpack::examples::pose_graph;

namespace {
std::string graphPath(const std::string& name) { return test::dataPath("posegraphs/" + name); }
// |f − f*| within half a unit of f*'s 4th significant digit.
double halfUnit4(double fstar) { return 0.5 * std::pow(10.0, std::floor(std::log10(fstar)) - 3); }
}  // namespace

TEST_CASE("pose graph: doc snippet of pose_graph.hpp, intel to SE-Sync's optimum", "[pose_graph][docs]") {
  const std::string path = graphPath("intel.g2o");
  // doc-snippet: plugins/relative_pose/include/wolfpack/plugins/relative_pose/pose_graph.hpp
  const auto graph = pose_graph::fromG2o<Space2d>(io::readG2o(path));
  auto poses = pose_graph::chordalInit(graph);
  pose_graph::Solution<Space2d> s = pose_graph::solve(graph, poses, pose_graph::Objective::kIsotropic);
  double f = pose_graph::isotropicCost(graph, s.poses);      // intel.g2o: 52.35 (SE-Sync's f*)
  // doc-snippet-end
  CHECK(s.report.solved);
  CHECK(std::abs(f - 52.35) <= halfUnit4(52.35));
  CHECK(pose_graph::isotropicCost(graph, poses) > f);  // the initialization is not already the optimum
}

TEST_CASE("pose graph: every benchmark set reaches SE-Sync's published optimum", "[pose_graph][real-data]") {
  for (const char* name : {"intel.g2o", "parking-garage.g2o", "sphere2500.g2o"}) {
    INFO(name);
    const run::RunResult r = run::run(graphPath(name));
    const double fstar = *run::publishedOptimum(name);
    REQUIRE(r.solved);
    CHECK(std::abs(r.final_isotropic - fstar) <= halfUnit4(fstar));
    // The solver minimized exactly SE-Sync's cost: Ceres' ½‖r‖² is half of it.
    CHECK(2.0 * r.solver_final_cost == Approx(r.final_isotropic).epsilon(1e-9));
  }
  // manhattan: 6431.39, 0.6 below the published 6432 (SE-Sync's cost of this solution, evaluated
  // independently of wolfpack, agrees to 7 digits; see examples/pose_graph/README.md): at or below
  // the optimum's published 4 digits, and not lower than a sign of a wrong cost would make it.
  const run::RunResult m = run::run(graphPath("manhattan.g2o"));
  REQUIRE(m.solved);
  CHECK(m.final_isotropic <= 6432.0 + halfUnit4(6432.0));
  CHECK(m.final_isotropic >= 6432.0 * (1.0 - 2e-4));
  // MIT has no published optimum; from the chordal start the same cost as from the spanning tree's.
  run::RunOptions odometry;
  odometry.init = run::Init::kOdometry;
  const run::RunResult mit = run::run(graphPath("MIT.g2o")), mit_odo = run::run(graphPath("MIT.g2o"), odometry);
  CHECK(mit.final_isotropic == Approx(mit_odo.final_isotropic).epsilon(1e-6));
  CHECK(mit.final_isotropic < mit.initial_isotropic);
}

TEST_CASE("pose graph: the full-information objective is g2o's chi2, weighted by L transposed", "[pose_graph][real-data]") {
  run::RunOptions info;
  info.isotropic = false;
  // 2D: RelativePose's error maps onto g2o's exactly, so Ceres' cost is g2o's χ² / 2 to rounding. A
  // weight of L instead of Lᵀ (Λ = L Lᵀ) gives ‖L e‖² ≠ eᵀ Λ e on these non-diagonal informations.
  for (const char* name : {"intel.g2o", "manhattan.g2o"}) {
    INFO(name);
    const run::RunResult r = run::run(graphPath(name), info), iso = run::run(graphPath(name));
    REQUIRE(r.solved);
    CHECK(2.0 * r.solver_final_cost == Approx(r.final_chi2).epsilon(1e-9));
    CHECK(r.final_chi2 < iso.final_chi2);            // each objective's optimum is its own
    CHECK(iso.final_isotropic < r.final_isotropic);
  }
  // 3D: the quaternion's vector part against half the Log: equal to second order in the errors.
  const run::RunResult g = run::run(graphPath("parking-garage.g2o"), info);
  REQUIRE(g.solved);
  CHECK(2.0 * g.solver_final_cost == Approx(g.final_chi2).epsilon(1e-3));
}

TEST_CASE("pose graph: a graph that cannot be solved is refused with its reason", "[pose_graph][bad-input]") {
  const std::string v = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nVERTEX_SE2 2 2 0 0\nVERTEX_SE2 3 3 0 0\n";
  const std::string disconnected = test::writeTemp("wp_pg_split.g2o", v + "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\nEDGE_SE2 2 3 1 0 0 1 0 0 1 0 1\n");
  CHECK(test::errorOf<std::invalid_argument>([&] { run::run(disconnected); }) ==
        "pose_graph::fromG2o: the graph is not connected: no path from vertex 0 to vertex 2 (2 unreachable)");
  const std::string no_edge = test::writeTemp("wp_pg_noedge.g2o", v);
  CHECK(test::errorOf<std::invalid_argument>([&] { run::run(no_edge); }) == "pose_graph::fromG2o: the graph has no edge");
  CHECK(test::errorOf<std::invalid_argument>([&] {
          (void)pose_graph::fromG2o<Space3d>(io::readG2o(graphPath("intel.g2o")));
        }) == "pose_graph::fromG2o: a 2D graph for a 3D problem");
  // A file's non-positive-definite information fails the read, or is repaired and counted.
  const std::string bad = test::writeTemp("wp_pg_bad.g2o", v + "EDGE_SE2 0 1 1 0 0 1 2 0 1 0 1\nEDGE_SE2 1 2 1 0 0 1 0 0 1 0 1\n"
                                                            "EDGE_SE2 2 3 1 0 0 1 0 0 1 0 1\n");
  CHECK(test::errorOf([&] { run::run(bad); }).find("wp_pg_bad.g2o:5: the information matrix is not positive definite") !=
        std::string::npos);
  run::RunOptions repair;
  repair.repair_information = true;
  const run::RunResult r = run::run(bad, repair);
  CHECK(r.repaired == 1);
  CHECK(r.solved);
  CHECK(r.final_isotropic < 1e-12);  // a chain: every measurement met
}

TEST_CASE("pose graph: the solved graph is written as g2o and reads back at the same cost", "[pose_graph][real-data]") {
  run::RunOptions o;
  o.out = test::writeTemp("wp_pg_intel_solved.g2o", "");
  const run::RunResult r = run::run(graphPath("intel.g2o"), o);
  run::RunOptions from_file;
  from_file.init = run::Init::kFile;
  const run::RunResult again = run::run(o.out, from_file);
  CHECK(again.initial_isotropic == Approx(r.final_isotropic).epsilon(1e-12));
  CHECK(again.final_isotropic <= again.initial_isotropic * (1 + 1e-12));
}

TEST_CASE("pose graph online: intel and garage streamed, loop closures at their time, end at the batch optimum",
          "[pose_graph][real-data][online]") {
  // Issue 12, item 5: within 1 % of the batch optimum's g2o χ². Measured: both to ~1e-13 (README).
  for (const auto& [name, every] : {std::pair{"intel.g2o", std::size_t{10}}, std::pair{"parking-garage.g2o", std::size_t{50}}}) {
    INFO(name);
    run::OnlineOptions o;
    o.solve_every = every;
    const run::OnlineResult r = run::runOnline(graphPath(name), o);
    REQUIRE(r.solved);
    CHECK(r.keyframes == r.vertices);
    CHECK(r.loop_data == r.edges - (r.vertices - 1));  // every edge that is not the chain came as loop data
    CHECK(r.closures == r.loop_data);                  // and closed a loop
    CHECK(r.solves == (r.vertices - 1) / every + ((r.vertices - 1) % every != 0));
    CHECK(r.final_chi2 <= 1.01 * r.batch_chi2);
    CHECK(r.final_chi2 >= r.batch_chi2 * (1 - 1e-6));  // not below the optimum: the same cost
  }
  CHECK_THROWS_WITH(run::runOnline(graphPath("intel.g2o"), run::OnlineOptions{.solve_every = 0}),
                    "pose_graph online: solve_every must be at least 1");
}
