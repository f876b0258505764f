// examples/pose_graph/pose_graph_instances.hpp — the pose-graph functions pose_graph_run.cpp compiles
// for both dimensions (explicit instantiations), declared extern: a TU of the program that includes
// this after pose_graph.hpp and links pose_graph_run calls them without compiling them again (the
// tests compile pose_graph.hpp's snippet, the benchmark starts from chordalInit: ~10 s of CPU each).
// The one list serves both sides: WOLFPACK_POSE_GRAPH_INSTANCES(extern, Space) declares,
// WOLFPACK_POSE_GRAPH_INSTANCES(, Space) defines.
#pragma once

#include <wolfpack/io/g2o.hpp>
#include <wolfpack/plugins/relative_pose/pose_graph.hpp>
#include <wolfpack/solver/ceres/backend_params.hpp>
#include <wolfpack/state/space.hpp>

#include <vector>

#define WOLFPACK_POSE_GRAPH_INSTANCES(EXTERN, Space)                                                            \
  EXTERN template Graph<Space> fromG2o<Space>(const io::G2oGraph&);                                              \
  EXTERN template std::vector<Pose<Space>> odometryInit<Space>(const Graph<Space>&);                           \
  EXTERN template std::vector<Pose<Space>> chordalInit<Space>(const Graph<Space>&);                            \
  EXTERN template double isotropicCost<Space>(const Graph<Space>&, const std::vector<Pose<Space>>&);           \
  EXTERN template double g2oChi2<Space>(const Graph<Space>&, const std::vector<Pose<Space>>&);                 \
  EXTERN template Solution<Space> solve<Space>(const Graph<Space>&, const std::vector<Pose<Space>>&, Objective, \
                                               ceres_backend::BackendParams);                                   \
  EXTERN template io::G2oGraph toG2o<Space>(const Graph<Space>&, const std::vector<Pose<Space>>&);

namespace wolfpack::pose_graph {
WOLFPACK_POSE_GRAPH_INSTANCES(extern, Space2d)
WOLFPACK_POSE_GRAPH_INSTANCES(extern, Space3d)
}  // namespace wolfpack::pose_graph
