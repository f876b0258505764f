// wolfpack/io/g2o.hpp — pose graphs in g2o's text format, 2D (SE2) and 3D (SE3:QUAT).
//
// What: readG2o() reads `VERTEX_SE2 id x y θ`, `EDGE_SE2 i j x y θ` + the 6 upper-triangular entries
// of the 3×3 information (row by row: I11 I12 I13 I22 I23 I33), `VERTEX_SE3:QUAT id x y z qx qy qz qw`
// and `EDGE_SE3:QUAT i j x y z qx qy qz qw` + the 21 upper-triangular entries of the 6×6 information
// (translation first, then rotation). An edge is pose j measured in pose i (T_i⁻¹ T_j). writeG2o()
// writes a graph that reads back bit for bit (the shortest text of each double), so a solved graph
// can be handed to g2o, SE-Sync or Ceres' examples.
//
// Minimal use:
//   io::G2oGraph g = io::readG2o(path);                 // g.dim: 2 or 3
//   for (const io::G2oEdge& e : g.edges) use(e.from, e.to, e.measurement, e.information);
//   io::writeG2o(out_path, g);
//
// Invariants: '#' lines and empty lines are comments; every other line is one record of a known tag
// with exactly its field count of finite numbers, or io::ReadError names the file and the line.
// Vertex ids are unique; an edge joins two different ids (a vertex line is optional: manhattan.g2o
// has none); 2D and 3D records do not mix; quaternions are normalized (a norm off 1 by more than 1 %
// is an error: it is not a rotation); the information is symmetric positive definite — or, with
// G2oReadOptions::repair_information, its eigenvalues are raised to min_eigenvalue × its largest and
// the edge's line is listed in G2oGraph::repaired_lines (never silently used as read).
//
// WARNING
//  * Edges are kept in file order; they are not sorted, and i > j is allowed (MIT.g2o has 20).
//  * g2o's information is that of its own error vector ([t; θ] in 2D, [t; q_xyz] in 3D): a residual
//    with another rotation parameterization must convert it (plugins/relative_pose/pose_graph.hpp).
#pragma once

#include <wolfpack/io/detail/io_inline.hpp>
#include <wolfpack/io/detail/text_lines.hpp>
#include <wolfpack/io/error.hpp>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace wolfpack::io {

struct G2oVertex {
  long id = 0;
  Eigen::VectorXd pose;  // (x, y, θ) or (x, y, z, qx, qy, qz, qw)
  int line = 0;          // 1-based, 0 if not from a file
};

struct G2oEdge {
  long from = 0, to = 0;      // pose `to` measured in pose `from`
  Eigen::VectorXd measurement;  // as a vertex pose
  Eigen::MatrixXd information;  // 3×3 or 6×6, symmetric positive definite
  int line = 0;
};

struct G2oGraph {
  int dim = 0;  // 2 or 3; 0 for a file with no record
  std::vector<G2oVertex> vertices;
  std::vector<G2oEdge> edges;
  std::vector<int> repaired_lines;  // edges whose information was repaired (G2oReadOptions)
};

struct G2oReadOptions {
  bool repair_information = false;  // raise small or negative eigenvalues instead of refusing the file
  double min_eigenvalue = 1e-9;     // relative to the largest, when repairing
};

/// The graph in `path` (the invariants above), or io::ReadError.
WOLFPACK_IO_INLINE G2oGraph readG2o(const std::string& path, const G2oReadOptions& options = {});
/// Writes the graph's vertices, then its edges (shortest round-trip text of each double).
WOLFPACK_IO_INLINE void writeG2o(std::ostream& out, const G2oGraph& g, const std::string& name = "stream");
WOLFPACK_IO_INLINE void writeG2o(const std::string& path, const G2oGraph& g);

#if WOLFPACK_IO_DEFINITIONS  // io/detail/io_inline.hpp

namespace detail {

struct G2oTag {
  std::string_view name;
  int dim;
  bool edge;
  int numbers;  // after the tag and the ids
};
inline constexpr G2oTag kG2oTags[] = {{"VERTEX_SE2", 2, false, 3},
                                      {"EDGE_SE2", 2, true, 3 + 6},
                                      {"VERTEX_SE3:QUAT", 3, false, 7},
                                      {"EDGE_SE3:QUAT", 3, true, 7 + 21}};

inline bool parseId(std::string_view tok, long& id) {
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), id);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size() && id >= 0;
}

// A pose's rotation checked and normalized in place (3D: the quaternion); false if it is not one.
inline bool normalizePose(Eigen::VectorXd& pose, int dim) {
  if (dim == 2) return true;
  const double n = pose.tail<4>().norm();
  if (!(std::abs(n - 1.0) <= 1e-2)) return false;
  if (std::abs(n - 1.0) > 1e-12) pose.tail<4>() /= n;  // unit to the last digits stays as written (round trip)
  return true;
}

inline Eigen::MatrixXd upperToSymmetric(const double* v, int n) {
  Eigen::MatrixXd I(n, n);
  for (int r = 0, k = 0; r < n; ++r)
    for (int c = r; c < n; ++c, ++k) I(r, c) = I(c, r) = v[k];
  return I;
}

}  // namespace detail

WOLFPACK_IO_INLINE G2oGraph readG2o(const std::string& path, const G2oReadOptions& options) {
  std::ifstream in = detail::openOrThrow(path);
  const std::string file = detail::baseName(path);
  G2oGraph g;
  std::unordered_set<long> vertex_ids;
  std::string text;
  for (int line_no = 1; std::getline(in, text); ++line_no) {
    if (detail::isComment(text)) continue;
    const std::string where = file + ":" + std::to_string(line_no);
    std::vector<std::string_view> tok;
    detail::forEachField(text, detail::Separator::kWhitespace, [&](int, std::string_view t) { tok.push_back(t); });
    const detail::G2oTag* tag = nullptr;
    for (const auto& t : detail::kG2oTags)
      if (tok[0] == t.name) tag = &t;
    if (!tag)
      throw ReadError("wolfpack.io.parse", where,
                      "unknown record \"" + std::string(tok[0]) +
                          "\" (known: VERTEX_SE2, EDGE_SE2, VERTEX_SE3:QUAT, EDGE_SE3:QUAT)");
    if (g.dim != 0 && g.dim != tag->dim)
      throw ReadError("wolfpack.io.parse", where,
                      std::string(tok[0]) + " in a " + std::to_string(g.dim) + "D graph: 2D and 3D records do not mix");
    g.dim = tag->dim;
    const int ids = tag->edge ? 2 : 1;
    const int expected = 1 + ids + tag->numbers;
    if (static_cast<int>(tok.size()) != expected)
      throw ReadError("wolfpack.io.parse", where,
                      std::string(tok[0]) + ": expected " + std::to_string(expected - 1) + " fields after the tag, got " +
                          std::to_string(tok.size() - 1));
    long id[2] = {0, 0};
    for (int k = 0; k < ids; ++k)
      if (!detail::parseId(tok[static_cast<std::size_t>(1 + k)], id[k]))
        throw ReadError("wolfpack.io.parse", where,
                        "field " + std::to_string(2 + k) + " is not a vertex id (an integer >= 0): \"" +
                            std::string(tok[static_cast<std::size_t>(1 + k)]) + "\"");
    std::vector<double> v(static_cast<std::size_t>(tag->numbers));
    for (int k = 0; k < tag->numbers; ++k) {
      const std::string_view t = tok[static_cast<std::size_t>(1 + ids + k)];
      if (!detail::parseFinite(t, v[static_cast<std::size_t>(k)]))
        throw ReadError("wolfpack.io.parse", where,
                        "field " + std::to_string(2 + ids + k) + " is not a finite number: \"" + std::string(t) + "\"");
    }
    const int pose_size = g.dim == 2 ? 3 : 7;
    Eigen::VectorXd pose = Eigen::Map<const Eigen::VectorXd>(v.data(), pose_size);
    if (!detail::normalizePose(pose, g.dim))
      throw ReadError("wolfpack.io.range", where,
                      "the quaternion's norm is " + std::to_string(pose.tail<4>().norm()) + ", not 1: it is not a rotation");
    if (!tag->edge) {
      if (!vertex_ids.insert(id[0]).second)
        throw ReadError("wolfpack.io.parse", where, "vertex " + std::to_string(id[0]) + " is defined twice");
      g.vertices.push_back({id[0], std::move(pose), line_no});
      continue;
    }
    if (id[0] == id[1])
      throw ReadError("wolfpack.io.parse", where, "edge from vertex " + std::to_string(id[0]) + " to itself");
    const int n = g.dim == 2 ? 3 : 6;
    Eigen::MatrixXd I = detail::upperToSymmetric(v.data() + pose_size, n);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(I);
    if (eig.info() != Eigen::Success || !eig.eigenvalues().allFinite())  // finite entries, but too large to decompose
      throw ReadError("wolfpack.io.range", where, "the information matrix cannot be decomposed (entries too large)");
    const double largest = eig.eigenvalues().maxCoeff(), smallest = eig.eigenvalues().minCoeff();
    if (!(largest > 0) || !(smallest > 1e-12 * largest)) {
      if (!options.repair_information)
        throw ReadError("wolfpack.io.range", where,
                        "the information matrix is not positive definite (eigenvalues " + std::to_string(smallest) +
                            " … " + std::to_string(largest) + "); G2oReadOptions::repair_information raises them");
      const double floor = options.min_eigenvalue * std::max(largest, 1.0);
      const Eigen::VectorXd lambda = eig.eigenvalues().cwiseMax(floor);
      I = eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
      g.repaired_lines.push_back(line_no);
    }
    g.edges.push_back({id[0], id[1], std::move(pose), std::move(I), line_no});
  }
  return g;
}

WOLFPACK_IO_INLINE void writeG2o(std::ostream& out, const G2oGraph& g, const std::string& name) {
  if (g.dim != 2 && g.dim != 3) throw WriteError("wolfpack.io.value", name, "a graph of dimension 2 or 3, got " + std::to_string(g.dim));
  const int pose_size = g.dim == 2 ? 3 : 7, n = g.dim == 2 ? 3 : 6;
  std::string text;
  auto number = [&](double v) {
    char buf[32];
    text += ' ';
    text.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
  };
  for (const G2oVertex& v : g.vertices) {
    if (v.pose.size() != pose_size || !v.pose.allFinite())
      throw WriteError("wolfpack.io.value", name, "vertex " + std::to_string(v.id) + ": not a finite pose of size " + std::to_string(pose_size));
    text += g.dim == 2 ? "VERTEX_SE2 " : "VERTEX_SE3:QUAT ";
    text += std::to_string(v.id);
    for (int k = 0; k < pose_size; ++k) number(v.pose[k]);
    text += '\n';
  }
  for (const G2oEdge& e : g.edges) {
    if (e.measurement.size() != pose_size || !e.measurement.allFinite() || e.information.rows() != n ||
        e.information.cols() != n || !e.information.allFinite())
      throw WriteError("wolfpack.io.value", name,
                       "edge " + std::to_string(e.from) + " -> " + std::to_string(e.to) + ": not a finite measurement and information");
    text += g.dim == 2 ? "EDGE_SE2 " : "EDGE_SE3:QUAT ";
    text += std::to_string(e.from) + ' ' + std::to_string(e.to);
    for (int k = 0; k < pose_size; ++k) number(e.measurement[k]);
    for (int r = 0; r < n; ++r)
      for (int c = r; c < n; ++c) number(e.information(r, c));
    text += '\n';
  }
  detail::writeAllOrThrow(out, text, name);
}

WOLFPACK_IO_INLINE void writeG2o(const std::string& path, const G2oGraph& g) {
  detail::writeFileOrThrow(path, [&](std::ostream& out, const std::string& name) { writeG2o(out, g, name); });
}

#endif  // WOLFPACK_IO_DEFINITIONS

}  // namespace wolfpack::io
