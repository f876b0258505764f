// wolfpack/plugins/relative_pose/pose_graph.hpp — a g2o pose graph as a wolfpack tree, its
// initializations, its two costs, and its solve with the Ceres back-end (the paper's loop-closure
// back-end on the standard benchmark sets).
//
// What: Graph<Space> is a g2o file (io/g2o.hpp) in typed form: vertices by index (ids kept), edges
// (z_p, R_z, the information, SE-Sync's isotropic weights τ, κ). Initial poses: the file's vertices,
// odometryInit() (the measurements composed along a breadth-first spanning tree from vertex 0) or
// chordalInit() (rotations first: the chordal relaxation, linear in the rotation matrices' rows,
// solved sparse and projected onto SO(d); then the translations, linear given the rotations — as
// SE-Sync and Carlone et al., ICRA 2015, initialize). solve() builds the tree — one keyframe per
// vertex (stamp = index in s, blocks P and O, vertex 0 fixed: the gauge), one factor per edge — and
// solves it with CeresBackend's engine. Objective::kIsotropic minimizes SE-Sync's cost
// (ChordalRelativePose), Objective::kInformation g2o's χ² with the full information
// (RelativePose, W = Lᵀ of Λ = L Lᵀ, in g2o's error frame). isotropicCost() and g2oChi2() evaluate
// either cost on any poses, exactly as SE-Sync and g2o define them.
//
// Minimal use:
//   const auto graph = pose_graph::fromG2o<Space2d>(io::readG2o(path));
//   auto poses = pose_graph::chordalInit(graph);
//   pose_graph::Solution<Space2d> s = pose_graph::solve(graph, poses, pose_graph::Objective::kIsotropic);
//   double f = pose_graph::isotropicCost(graph, s.poses);      // intel.g2o: 52.35 (SE-Sync's f*)
//
// Invariants: the graph is connected (fromG2o refuses one that is not, naming a vertex it cannot
// reach); vertex index 0 is the file's first vertex (or the smallest id of an edges-only file).
//
// WARNING
//  * g2o's 3D rotation error is the quaternion's vector part (≈ θ/2): kInformation's Log residual
//    uses half of it, so its χ² equals g2o's to second order in the rotation error; g2oChi2() is exact.
//  * A local solver from a poor start ends in a local minimum (MIT from odometry): compare the cost
//    reached with the certified optimum, not with the start's.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/io/g2o.hpp>
#include <wolfpack/lie/se2.hpp>
#include <wolfpack/lie/se3.hpp>
#include <wolfpack/plugins/relative_pose/chordal_relative_pose.hpp>
#include <wolfpack/plugins/relative_pose/relative_pose_factor.hpp>
#include <wolfpack/problem/composition.hpp>
#include <wolfpack/solver/ceres/backend.hpp>
#include <wolfpack/state/space.hpp>
#include <wolfpack/tree/tree.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace wolfpack::pose_graph {

// The composition: one "sensor" whose factors are the two relative-pose kinds.
struct EdgeSensor {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<>;
};
template <class Space>
struct EdgeFactors {
  using FrameKeys = meta::TypeList<key::P, key::O>;
  using Factors = meta::TypeList<RelativePose<Space>, ChordalRelativePose<Space>>;
  using Landmarks = meta::TypeList<>;
};
template <class Space>
using GraphComposition = Composition<Space, Sensor<"edges", EdgeSensor, EdgeFactors<Space>>>;
template <class Space>
using Tree = tree::Tree<GraphComposition<Space>>;

enum class Objective { kIsotropic, kInformation };

template <class Space>
struct Pose {
  KeyGroup<key::P, Space> p;
  KeyGroup<key::O, Space> R;
};

template <class Space>
struct Graph {
  static constexpr int kDim = Space::kDim;
  static constexpr int kInfo = kDim == 2 ? 3 : 6;
  using Vec = Eigen::Matrix<double, kDim, 1>;
  using Rot = KeyGroup<key::O, Space>;
  struct Edge {
    static constexpr int kDim = Space::kDim, kInfo = Graph::kInfo;
    int i = 0, j = 0;  // vertex indices: j measured in i
    Vec z_p = Vec::Zero();
    Rot R_z = Rot::identity();
    Eigen::Matrix<double, kInfo, kInfo> information = Eigen::Matrix<double, kInfo, kInfo>::Identity();  // g2o's
    double tau = 1.0, kappa = 1.0;  // SE-Sync's isotropic weights
    int line = 0;
  };
  std::vector<long> ids;                 // index → g2o id
  std::vector<Pose<Space>> file_poses;   // the file's vertex poses (identity for a vertex it does not list)
  std::vector<Edge> edges;
  std::size_t size() const { return ids.size(); }
};

namespace detail {

template <class Space>
Pose<Space> poseOf(const Eigen::VectorXd& v) {
  if constexpr (Space::kDim == 2) {
    return {lie::R2d(Eigen::Vector2d(v[0], v[1])), lie::SO2d(v[2])};
  } else {
    return {lie::R3d(Eigen::Vector3d(v[0], v[1], v[2])), lie::SO3d(Eigen::Quaterniond(v[6], v[3], v[4], v[5]))};
  }
}

// The pose as lie's SE(d), for its ∘ and ⁻¹.
template <class Space>
auto asSE(const Pose<Space>& x) {
  if constexpr (Space::kDim == 2) return lie::SE2d(x.p.coeffs(), x.R);
  else return lie::SE3d(x.p.coeffs(), x.R);
}
template <class Space, class SE>
Pose<Space> fromSE(const SE& T) {
  if constexpr (Space::kDim == 2) return {KeyGroup<key::P, Space>(T.translation()), T.so2()};
  else return {KeyGroup<key::P, Space>(T.translation()), T.so3()};
}
template <class Space>
Pose<Space> compose(const Pose<Space>& a, const Pose<Space>& b) {
  return fromSE<Space>(asSE(a).compose(asSE(b)));
}
template <class Space>
Pose<Space> inverse(const Pose<Space>& a) {
  return fromSE<Space>(asSE(a).inverse());
}

// Breadth-first order from vertex 0 over the undirected edges: (vertex, edge that reached it).
template <class Space>
std::vector<std::pair<int, int>> spanningTree(const Graph<Space>& g) {
  std::vector<std::vector<int>> incident(g.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    incident[static_cast<std::size_t>(g.edges[e].i)].push_back(static_cast<int>(e));
    incident[static_cast<std::size_t>(g.edges[e].j)].push_back(static_cast<int>(e));
  }
  std::vector<char> seen(g.size(), 0);
  std::vector<std::pair<int, int>> order{{0, -1}};
  seen[0] = 1;
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int e : incident[static_cast<std::size_t>(order[k].first)]) {
      const auto& ed = g.edges[static_cast<std::size_t>(e)];
      const int other = ed.i == order[k].first ? ed.j : ed.i;
      if (!seen[static_cast<std::size_t>(other)]) seen[static_cast<std::size_t>(other)] = 1, order.emplace_back(other, e);
    }
  return order;
}

// Solves H x = b for every column of b with vertex 0's rows and columns removed (its value given,
// folded into b by the caller); H sparse symmetric positive definite. A template, so that only a TU
// that initializes a graph compiles the sparse factorization (not every one that includes this).
template <class S>
Eigen::Matrix<S, -1, -1> solveReduced(const std::vector<Eigen::Triplet<S>>& H_entries, int n,
                                      const Eigen::Matrix<S, -1, -1>& b) {
  Eigen::SparseMatrix<S> H(n, n);
  H.setFromTriplets(H_entries.begin(), H_entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<S>> ldlt(H);
  if (ldlt.info() != Eigen::Success) throw std::runtime_error("pose_graph::chordalInit: the linear system is singular");
  return ldlt.solve(b);
}

}  // namespace detail

/// SE-Sync's isotropic weights of an edge from g2o's information (the inverses of its blocks):
/// 2D τ = 2 / tr(I_tt⁻¹), κ = I_θθ; 3D τ = 3 / tr(I_tt⁻¹), κ = 3 / (2 tr(I_RR⁻¹)).
template <int kInfo>
std::pair<double, double> isotropicWeights(const Eigen::Matrix<double, kInfo, kInfo>& I) {
  constexpr int d = kInfo == 3 ? 2 : 3;
  const Eigen::Matrix<double, d, d> Itt = I.template topLeftCorner<d, d>();
  const double tau = d / Itt.inverse().trace();
  if constexpr (kInfo == 3) return {tau, I(2, 2)};
  else {
    const Eigen::Matrix3d Irr = I.template bottomRightCorner<3, 3>();
    return {tau, 3.0 / (2.0 * Irr.inverse().trace())};
  }
}

/// Λ⁻¹, g2o's covariance of an edge, by Cholesky (Λ is positive definite: io::readG2o checks it).
template <class Edge>
auto informationInverse(const Edge& e) {
  using Mat = Eigen::Matrix<double, Edge::kInfo, Edge::kInfo>;
  return Mat(Eigen::LLT<Mat>(e.information).solve(Mat::Identity()));
}

namespace detail {
// g2o's error in RelativePose's error frame: e_g = B e_w, B = blockdiag(R_zᵀ, c I), c = 1 in 2D, ½ in
// 3D (g2o's quaternion vector, to second order); with `inverse`, B⁻¹ = blockdiag(R_z, I / c).
template <class Edge>
Eigen::Matrix<double, Edge::kInfo, Edge::kInfo> errorFrame(const Edge& e, bool inverse) {
  constexpr int n = Edge::kInfo, d = Edge::kDim;
  Eigen::Matrix<double, n, n> B = Eigen::Matrix<double, n, n>::Zero();
  B.template topLeftCorner<d, d>() = inverse ? e.R_z.rotation() : e.R_z.rotation().transpose();
  B.template bottomRightCorner<n - d, n - d>().setIdentity();
  if constexpr (d == 3) B.template bottomRightCorner<3, 3>() *= inverse ? 2.0 : 0.5;
  return B;
}
}  // namespace detail

/// W with ‖W e_w‖² = g2o's e_gᵀ Λ e_g for RelativePose's error e_w: W = Lᵀ B (Λ = L Lᵀ, B =
/// detail::errorFrame).
template <class Edge>
auto residualSqrtInformation(const Edge& e) {
  using Mat = Eigen::Matrix<double, Edge::kInfo, Edge::kInfo>;
  const Mat Lt = Eigen::LLT<Mat>(e.information).matrixU();
  return Mat(Lt * detail::errorFrame(e, false));
}

/// (WᵀW)⁻¹ for residualSqrtInformation's W: B⁻¹ Λ⁻¹ B⁻ᵀ, Λ⁻¹ by Cholesky (a general 6×6 inverse
/// instantiates an LU: ~2 s of each 3D TU's compile).
template <class Edge>
auto residualCovariance(const Edge& e) {
  using Mat = Eigen::Matrix<double, Edge::kInfo, Edge::kInfo>;
  const Mat B_inv = detail::errorFrame(e, true);
  return Mat(B_inv * informationInverse(e) * B_inv.transpose());
}

/// The typed graph of a g2o file of Space's dimension; std::invalid_argument if it is the other
/// dimension, has no edge, or is not connected (the message names an unreachable vertex).
template <class Space>
Graph<Space> fromG2o(const io::G2oGraph& file) {
  using G = Graph<Space>;
  if (file.dim != Space::kDim)
    throw std::invalid_argument("pose_graph::fromG2o: a " + std::to_string(file.dim) + "D graph for a " +
                                std::to_string(Space::kDim) + "D problem");
  if (file.edges.empty()) throw std::invalid_argument("pose_graph::fromG2o: the graph has no edge");
  G g;
  std::unordered_map<long, int> index;
  auto indexOf = [&](long id) {
    auto [it, added] = index.emplace(id, static_cast<int>(g.ids.size()));
    if (added) g.ids.push_back(id), g.file_poses.push_back({KeyGroup<key::P, Space>::identity(), G::Rot::identity()});
    return it->second;
  };
  if (file.vertices.empty()) {  // edges only: vertex 0 is the smallest id
    long smallest = file.edges.front().from;
    for (const auto& e : file.edges) smallest = std::min({smallest, e.from, e.to});
    indexOf(smallest);
  }
  for (const auto& v : file.vertices) g.file_poses[static_cast<std::size_t>(indexOf(v.id))] = detail::poseOf<Space>(v.pose);
  for (const auto& e : file.edges) {
    typename G::Edge ed;
    ed.i = indexOf(e.from);
    ed.j = indexOf(e.to);
    const Pose<Space> z = detail::poseOf<Space>(e.measurement);
    ed.z_p = z.p.coeffs();
    ed.R_z = z.R;
    ed.information = e.information;
    std::tie(ed.tau, ed.kappa) = isotropicWeights<G::kInfo>(ed.information);
    ed.line = e.line;
    g.edges.push_back(ed);
  }
  const auto order = detail::spanningTree(g);
  if (order.size() != g.size()) {
    std::vector<char> seen(g.size(), 0);
    for (const auto& [v, e] : order) seen[static_cast<std::size_t>(v)] = 1;
    std::size_t lost = 0;
    while (seen[lost]) ++lost;
    throw std::invalid_argument("pose_graph::fromG2o: the graph is not connected: no path from vertex " +
                                std::to_string(g.ids[0]) + " to vertex " + std::to_string(g.ids[lost]) + " (" +
                                std::to_string(g.size() - order.size()) + " unreachable)");
  }
  return g;
}

/// The measurements composed along a breadth-first spanning tree from vertex 0 (at the identity).
template <class Space>
std::vector<Pose<Space>> odometryInit(const Graph<Space>& g) {
  std::vector<Pose<Space>> x(g.size(), Pose<Space>{KeyGroup<key::P, Space>::identity(), KeyGroup<key::O, Space>::identity()});
  for (const auto& [v, e] : detail::spanningTree(g)) {
    if (e < 0) continue;
    const auto& ed = g.edges[static_cast<std::size_t>(e)];
    const Pose<Space> z{KeyGroup<key::P, Space>(ed.z_p), ed.R_z};
    x[static_cast<std::size_t>(v)] = v == ed.j ? detail::compose(x[static_cast<std::size_t>(ed.i)], z)
                                               : detail::compose(x[static_cast<std::size_t>(ed.j)], detail::inverse(z));
  }
  return x;
}

/// Rotations from the chordal relaxation (min Σ κ‖R_j − R_i R_z‖²_F over d×d matrices, R_0 = I,
/// each projected onto SO(d)), then translations given them (min Σ τ‖t_j − t_i − R_i z_p‖², t_0 = 0).
template <class Space>
std::vector<Pose<Space>> chordalInit(const Graph<Space>& g) {
  constexpr int d = Space::kDim;
  const int n = static_cast<int>(g.size()) - 1;  // unknowns: vertices 1…n (vertex 0 is the gauge)
  using Mat = Eigen::Matrix<double, d, d>;
  // Rotations: the rows of R_k as column vectors y_k (y_k^r = R_kᵀ e_r), y_j − R_zᵀ y_i = 0 for every
  // row r: one system, d right-hand sides. In 2D a rotation's first row is enough ((c, −s) gives R).
  constexpr int rows = d == 2 ? 1 : 3;
  std::vector<Eigen::Triplet<double>> H;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(d * n, rows);
  auto addBlock = [&](int a, int c, const Mat& M) {  // H(a, c) += M, vertex indices (0 dropped)
    if (a == 0 || c == 0) return;
    for (int r = 0; r < d; ++r)
      for (int s = 0; s < d; ++s) H.emplace_back(d * (a - 1) + r, d * (c - 1) + s, M(r, s));
  };
  for (const auto& e : g.edges) {
    const Mat A = e.R_z.rotation().transpose();  // residual y_j − A y_i
    addBlock(e.i, e.i, e.kappa * A.transpose() * A);
    addBlock(e.j, e.j, e.kappa * Mat::Identity());
    addBlock(e.i, e.j, -e.kappa * A.transpose());
    addBlock(e.j, e.i, -e.kappa * A);
    for (int r = 0; r < rows; ++r) {  // y_0^r = e_r moves to the right-hand side
      const Eigen::Matrix<double, d, 1> y0 = Mat::Identity().col(r);
      if (e.i == 0 && e.j != 0) b.block(d * (e.j - 1), r, d, 1) += e.kappa * A * y0;
      if (e.j == 0 && e.i != 0) b.block(d * (e.i - 1), r, d, 1) += e.kappa * A.transpose() * y0;
    }
  }
  const Eigen::MatrixXd y = detail::solveReduced(H, d * n, b);
  std::vector<Pose<Space>> x(g.size(), Pose<Space>{KeyGroup<key::P, Space>::identity(), KeyGroup<key::O, Space>::identity()});
  for (int k = 1; k <= n; ++k) {
    if constexpr (d == 2) {
      const Eigen::Vector2d row0 = y.block(2 * (k - 1), 0, 2, 1);  // (cos θ, −sin θ)
      x[static_cast<std::size_t>(k)].R = lie::SO2d(std::atan2(-row0[1], row0[0]));
    } else {
      Mat M;
      for (int r = 0; r < 3; ++r) M.row(r) = y.block(3 * (k - 1), r, 3, 1).transpose();
      Eigen::JacobiSVD<Mat> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Mat S = Mat::Identity();
      S(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
      x[static_cast<std::size_t>(k)].R = lie::SO3d(Eigen::Quaterniond(Mat(svd.matrixU() * S * svd.matrixV().transpose())));
    }
  }
  // Translations: the graph Laplacian weighted by τ, d right-hand sides.
  std::vector<Eigen::Triplet<double>> L;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, d);
  for (const auto& e : g.edges) {
    const Eigen::Matrix<double, d, 1> m = x[static_cast<std::size_t>(e.i)].R.act(e.z_p);  // t_j − t_i ≈ m
    if (e.i != 0) L.emplace_back(e.i - 1, e.i - 1, e.tau), c.row(e.i - 1) -= e.tau * m.transpose();
    if (e.j != 0) L.emplace_back(e.j - 1, e.j - 1, e.tau), c.row(e.j - 1) += e.tau * m.transpose();
    if (e.i != 0 && e.j != 0) L.emplace_back(e.i - 1, e.j - 1, -e.tau), L.emplace_back(e.j - 1, e.i - 1, -e.tau);
  }
  const Eigen::MatrixXd t = detail::solveReduced(L, n, c);
  for (int k = 1; k <= n; ++k) x[static_cast<std::size_t>(k)].p = KeyGroup<key::P, Space>(Eigen::Matrix<double, d, 1>(t.row(k - 1).transpose()));
  return x;
}

/// SE-Sync's cost Σ κ‖R_j − R_i R_z‖²_F + τ‖t_j − t_i − R_i z_p‖² (its published optima are of this).
template <class Space>
double isotropicCost(const Graph<Space>& g, const std::vector<Pose<Space>>& x) {
  double f = 0;
  for (const auto& e : g.edges) {
    const auto& a = x[static_cast<std::size_t>(e.i)];
    const auto& b = x[static_cast<std::size_t>(e.j)];
    f += e.kappa * (b.R.rotation() - a.R.rotation() * e.R_z.rotation()).squaredNorm() +
         e.tau * (b.p.coeffs() - a.p.coeffs() - a.R.act(e.z_p)).squaredNorm();
  }
  return f;
}

/// g2o's χ² = Σ eᵀ Λ e with its error e = toVector(Z⁻¹ T_i⁻¹ T_j): [t; θ] (2D), [t; q_xyz, q_w ≥ 0] (3D).
template <class Space>
double g2oChi2(const Graph<Space>& g, const std::vector<Pose<Space>>& x) {
  double chi2 = 0;
  for (const auto& e : g.edges) {
    const Pose<Space> delta = detail::compose(detail::inverse(Pose<Space>{KeyGroup<key::P, Space>(e.z_p), e.R_z}),
                                              detail::compose(detail::inverse(x[static_cast<std::size_t>(e.i)]),
                                                              x[static_cast<std::size_t>(e.j)]));
    Eigen::Matrix<double, Graph<Space>::kInfo, 1> err;
    if constexpr (Space::kDim == 2) {
      err << delta.p.coeffs(), delta.R.angle();
    } else {
      Eigen::Vector4d q = delta.R.coeffs();  // (x, y, z, w)
      if (q[3] < 0) q = -q;
      err << delta.p.coeffs(), q.head<3>();
    }
    chi2 += err.dot(e.information * err);
  }
  return chi2;
}

template <class Space>
struct Solution {
  std::vector<Pose<Space>> poses;
  SolveReport report;
  double build_seconds = 0;  // the tree and its factors
  double total_seconds = 0;  // build + the back-end's whole solve (mirror, Ceres, write-back)
};

/// Solves the graph from `initial` (one pose per vertex) with vertex 0 fixed.
template <class Space>
Solution<Space> solve(const Graph<Space>& g, const std::vector<Pose<Space>>& initial, Objective objective,
                      ceres_backend::BackendParams params = {}) {
  using Clock = std::chrono::steady_clock;
  using T = Tree<Space>;
  constexpr int d = Space::kDim;
  if (initial.size() != g.size()) throw std::invalid_argument("pose_graph::solve: one initial pose per vertex");
  const auto t0 = Clock::now();
  T tree;
  std::vector<tree::Handle<typename T::FrameT>> kf;
  kf.reserve(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    kf.push_back(tree.addFrame(TimeStamp::fromSeconds(static_cast<double>(k))));
    auto& s = tree.frame(kf.back())->blocks.state;
    s.template get<key::P>().setValue(initial[k].p);
    s.template get<key::O>().setValue(initial[k].R);
  }
  tree.frame(kf[0])->blocks.state.template get<key::P>().fix();
  tree.frame(kf[0])->blocks.state.template get<key::O>().fix();
  for (const auto& e : g.edges) {
    const auto fi = kf[static_cast<std::size_t>(e.i)], fj = kf[static_cast<std::size_t>(e.j)];
    auto cap = tree.template addCapture<0>(fj, tree.frame(fj)->t);
    Eigen::VectorXd z(d + KeyGroup<key::O, Space>::kTangentDim);
    z << e.z_p, e.R_z.log();
    auto feat = tree.addFeature(tree.ref(cap), z, Eigen::MatrixXd(informationInverse(e)));
    if (objective == Objective::kIsotropic) {
      tree.template addFactor<0>(feat, ChordalRelativePose<Space>(e.z_p, e.R_z, std::sqrt(e.tau), std::sqrt(e.kappa)),
                                 {.frames = {fi, fj}});
    } else {
      tree.template addFactor<0>(feat, RelativePose<Space>(e.z_p, e.R_z, residualSqrtInformation(e)), {.frames = {fi, fj}});
    }
  }
  const auto t1 = Clock::now();
  CeresBackend::Engine<T> engine(params);
  Solution<Space> out;
  out.report = engine.solve(tree);
  out.poses.resize(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    const auto& s = tree.frame(kf[k])->blocks.state;
    out.poses[k] = {s.template get<key::P>().value(), s.template get<key::O>().value()};
  }
  const auto t2 = Clock::now();
  out.build_seconds = std::chrono::duration<double>(t1 - t0).count();
  out.total_seconds = std::chrono::duration<double>(t2 - t0).count();
  return out;
}

/// The solved graph as g2o (the file's edges, the poses as vertices).
template <class Space>
io::G2oGraph toG2o(const Graph<Space>& g, const std::vector<Pose<Space>>& x) {
  io::G2oGraph out;
  out.dim = Space::kDim;
  for (std::size_t k = 0; k < g.size(); ++k) {
    Eigen::VectorXd v(Space::kDim == 2 ? 3 : 7);
    if constexpr (Space::kDim == 2) v << x[k].p.coeffs(), x[k].R.angle();
    else v << x[k].p.coeffs(), x[k].R.coeffs();  // g2o's order: qx qy qz qw
    out.vertices.push_back({g.ids[k], v, 0});
  }
  for (const auto& e : g.edges) {
    Eigen::VectorXd z(Space::kDim == 2 ? 3 : 7);
    if constexpr (Space::kDim == 2) z << e.z_p, e.R_z.angle();
    else z << e.z_p, e.R_z.coeffs();
    out.edges.push_back({g.ids[static_cast<std::size_t>(e.i)], g.ids[static_cast<std::size_t>(e.j)], z, e.information, e.line});
  }
  return out;
}

}  // namespace wolfpack::pose_graph
