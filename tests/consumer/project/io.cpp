// wolfpack::io is a compiled library: linking it declares the readers and writers of io/ only, so
// this TU's calls must resolve in the installed archive.
#ifndef WOLFPACK_IO_PRECOMPILED
#error "linking wolfpack::io must define WOLFPACK_IO_PRECOMPILED (its INTERFACE_COMPILE_DEFINITIONS)"
#endif
#include <wolfpack/io/g2o.hpp>

#include <Eigen/Core>

#include <filesystem>
#include <string>

// A two-pose g2o graph written and read back: the same edge, bit for bit.
bool ioLibraryWorks() {
  using namespace wolfpack;
  io::G2oGraph g;
  g.dim = 2;
  g.vertices = {{0, Eigen::Vector3d(0, 0, 0), 0}, {1, Eigen::Vector3d(1, 0.5, 0.25), 0}};
  g.edges = {{0, 1, Eigen::Vector3d(1, 0.5, 0.25), Eigen::Matrix3d::Identity() * 100.0, 0}};
  const std::string path = (std::filesystem::temp_directory_path() / "wolfpack_consumer.g2o").string();
  io::writeG2o(path, g);
  const io::G2oGraph back = io::readG2o(path);
  std::filesystem::remove(path);
  return back.dim == 2 && back.vertices.size() == 2 && back.edges.size() == 1 &&
         back.edges[0].measurement == g.edges[0].measurement && back.edges[0].information == g.edges[0].information;
}
