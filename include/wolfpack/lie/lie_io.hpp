// wolfpack/lie/lie_io.hpp — operator<< for every group and Map (host only: includes <ostream>).
//
// What: readable one-line printing, in the group's natural parameters:
//   SO2(θ: 0.3)   SE2(x: 1, y: 2, θ: 0.3)   SO3(q_xyzw: 0 0 0.149 0.989)
//   SE3(p: 1 2 3, q_xyzw: …)   SE23(p: …, v: …, q_xyzw: …)   R3(1 2 3)   Bundle(R3(…), SO3(…))
//
// Minimal use:
//   #include <wolfpack/lie/lie_io.hpp>
//   std::cout << T_w_b << '\n';
//
// WARNING:
//   * Not embedded-safe (it includes <ostream>); the core lie headers never include it.
#pragma once

#include <wolfpack/lie/lie.hpp>

#include <ostream>

namespace wolfpack::lie::detail {

template <class V>
void printVector(std::ostream& os, const V& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) os << (i ? " " : "") << v[i];
}

template <class D>
std::ostream& operator<<(std::ostream& os, const SO2Base<D>& R) {
  return os << "SO2(θ: " << R.angle() << ")";
}
template <class D>
std::ostream& operator<<(std::ostream& os, const SE2Base<D>& T) {
  return os << "SE2(x: " << T.x() << ", y: " << T.y() << ", θ: " << T.angle() << ")";
}
template <class D>
std::ostream& operator<<(std::ostream& os, const SO3Base<D>& R) {
  os << "SO3(q_xyzw: ";
  printVector(os, R.coeffs());
  return os << ")";
}
template <class D>
std::ostream& operator<<(std::ostream& os, const SE3Base<D>& T) {
  os << "SE3(p: ";
  printVector(os, T.translation());
  os << ", q_xyzw: ";
  printVector(os, T.quaternion().coeffs());
  return os << ")";
}
template <class D>
std::ostream& operator<<(std::ostream& os, const SE23Base<D>& X) {
  os << "SE23(p: ";
  printVector(os, X.translation());
  os << ", v: ";
  printVector(os, X.velocity());
  os << ", q_xyzw: ";
  printVector(os, X.quaternion().coeffs());
  return os << ")";
}
template <class D>
std::ostream& operator<<(std::ostream& os, const RnBase<D>& t) {
  os << "R" << RnBase<D>::kDim << "(";
  printVector(os, t.coeffs());
  return os << ")";
}
template <class D>
std::ostream& operator<<(std::ostream& os, const BundleBase<D>& b) {
  os << "Bundle(";
  forEachIndex<BundleBase<D>::kSize>([&](auto i) { os << (i ? ", " : "") << b.template element<i>(); });
  return os << ")";
}

}  // namespace wolfpack::lie::detail
