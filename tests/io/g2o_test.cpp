// g2o pose graphs: the benchmark files read whole, what is written reads back bit for bit, and every
// malformed line is reported with its file and line, word for word (issue 12).
#include "support/data.hpp"
#include "support/temp_files.hpp"

#include <wolfpack/io/g2o.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <string>

using namespace wolfpack;
using test::errorOf;
using test::writeTemp;

TEST_CASE("io: g2o, the benchmark files read whole", "[io][g2o]") {
  struct Expect {
    const char* file;
    int dim;
    std::size_t vertices, edges;
  };
  for (const Expect& x : {Expect{"intel.g2o", 2, 1728, 2512}, Expect{"MIT.g2o", 2, 808, 827},
                          Expect{"manhattan.g2o", 2, 0, 5453}, Expect{"parking-garage.g2o", 3, 1661, 6275},
                          Expect{"sphere2500.g2o", 3, 2500, 4949}}) {
    INFO(x.file);
    const io::G2oGraph g = io::readG2o(test::dataPath(std::string("posegraphs/") + x.file));
    CHECK(g.dim == x.dim);
    CHECK(g.vertices.size() == x.vertices);
    CHECK(g.edges.size() == x.edges);
    CHECK(g.repaired_lines.empty());
    for (const auto& e : g.edges) {
      REQUIRE(e.information.rows() == (x.dim == 2 ? 3 : 6));
      REQUIRE(e.information.isApprox(e.information.transpose()));
      REQUIRE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(e.information).eigenvalues().minCoeff() > 0);
    }
  }
  // intel's first edge, field by field (I11 I12 I13 I22 I23 I33 → the symmetric matrix).
  const io::G2oGraph intel = io::readG2o(test::dataPath("posegraphs/intel.g2o"));
  const io::G2oEdge& e = intel.edges.front();
  CHECK(e.from == 0);
  CHECK(e.to == 1);
  CHECK(e.measurement == Eigen::Vector3d(0.144012, -0.004462, -0.017453));
  CHECK(e.information(0, 1) == -9.86523);
  CHECK(e.information(2, 1) == 185.36);
  CHECK(e.information(2, 2) == 224.616);
  CHECK(e.line == 1729);  // after the 1728 vertex lines
}

TEST_CASE("io: g2o round-trips bit for bit", "[io][g2o]") {
  for (const char* name : {"MIT.g2o", "parking-garage.g2o"}) {
    INFO(name);
    const io::G2oGraph g = io::readG2o(test::dataPath(std::string("posegraphs/") + name));
    const std::string path = writeTemp("wp_roundtrip.g2o", "");
    io::writeG2o(path, g);
    const io::G2oGraph back = io::readG2o(path);
    REQUIRE(back.dim == g.dim);
    REQUIRE(back.vertices.size() == g.vertices.size());
    REQUIRE(back.edges.size() == g.edges.size());
    for (std::size_t k = 0; k < g.vertices.size(); ++k) {
      REQUIRE(back.vertices[k].id == g.vertices[k].id);
      REQUIRE(back.vertices[k].pose == g.vertices[k].pose);
    }
    for (std::size_t k = 0; k < g.edges.size(); ++k) {
      REQUIRE(back.edges[k].from == g.edges[k].from);
      REQUIRE(back.edges[k].to == g.edges[k].to);
      REQUIRE(back.edges[k].measurement == g.edges[k].measurement);
      REQUIRE(back.edges[k].information == g.edges[k].information);
    }
  }
}

TEST_CASE("io: malformed g2o names the file and the line", "[io][g2o][bad-input]") {
  const std::string v = "# a pose graph\nVERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n";
  const std::string info2 = " 1 0 0 1 0 1\n";
  auto err = [](const std::string& name, const std::string& text) {
    return errorOf([&] { io::readG2o(writeTemp(name, text)); });
  };
  CHECK(err("wp_g1.g2o", v + "EDGE_SE2 0 1 1 0 0 1 0 0 1 0\n") ==
        "[wolfpack.io.parse] wp_g1.g2o:4: EDGE_SE2: expected 11 fields after the tag, got 10");
  CHECK(err("wp_g2.g2o", v + "EDGE_SE2 0 1 1 nan 0" + info2) ==
        "[wolfpack.io.parse] wp_g2.g2o:4: field 5 is not a finite number: \"nan\"");
  CHECK(err("wp_g3.g2o", v + "EDGE_SE2 0 -1 1 0 0" + info2) ==
        "[wolfpack.io.parse] wp_g3.g2o:4: field 3 is not a vertex id (an integer >= 0): \"-1\"");
  CHECK(err("wp_g4.g2o", v + "EDGE_SE2 1 1 1 0 0" + info2) ==
        "[wolfpack.io.parse] wp_g4.g2o:4: edge from vertex 1 to itself");
  CHECK(err("wp_g5.g2o", v + "VERTEX_SE2 1 2 0 0\n") == "[wolfpack.io.parse] wp_g5.g2o:4: vertex 1 is defined twice");
  CHECK(err("wp_g6.g2o", v + "VERTEX_XY 2 1 1\n") ==
        "[wolfpack.io.parse] wp_g6.g2o:4: unknown record \"VERTEX_XY\" (known: VERTEX_SE2, EDGE_SE2, VERTEX_SE3:QUAT, "
        "EDGE_SE3:QUAT)");
  CHECK(err("wp_g7.g2o", v + "VERTEX_SE3:QUAT 2 0 0 0 0 0 0 1\n") ==
        "[wolfpack.io.parse] wp_g7.g2o:4: VERTEX_SE3:QUAT in a 2D graph: 2D and 3D records do not mix");
  CHECK(err("wp_g8.g2o", "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 0.5\n") ==
        "[wolfpack.io.range] wp_g8.g2o:1: the quaternion's norm is 0.500000, not 1: it is not a rotation");
  // An information that is not positive definite: refused by default, repaired and listed on request.
  const std::string indefinite = v + "EDGE_SE2 0 1 1 0 0 1 2 0 1 0 1\n";
  CHECK(err("wp_g9.g2o", indefinite) ==
        "[wolfpack.io.range] wp_g9.g2o:4: the information matrix is not positive definite (eigenvalues -1.000000 … "
        "3.000000); G2oReadOptions::repair_information raises them");
  io::G2oReadOptions repair;
  repair.repair_information = true;
  const io::G2oGraph g = io::readG2o(writeTemp("wp_g10.g2o", indefinite), repair);
  REQUIRE(g.repaired_lines == std::vector<int>{4});
  CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(g.edges[0].information).eigenvalues().minCoeff() > 0);
  // Found by fuzzing: finite entries whose eigen-decomposition overflows.
  CHECK(err("wp_g13.g2o", v + "EDGE_SE2 0 1 1 0 0 1e308 1e308 0 1e308 0 1\n") ==
        "[wolfpack.io.range] wp_g13.g2o:4: the information matrix cannot be decomposed (entries too large)");
  // Writing refuses what it could not read back.
  io::G2oGraph bad = g;
  bad.vertices[0].pose[0] = std::nan("");
  CHECK(errorOf<io::WriteError>([&] { io::writeG2o(writeTemp("wp_g11.g2o", ""), bad); }) ==
        "[wolfpack.io.value] wp_g11.g2o: vertex 0: not a finite pose of size 3");
  CHECK(io::readG2o(writeTemp("wp_g12.g2o", "# nothing\n")).dim == 0);
}
