// tests/support/eigen_string.hpp — how Catch2 prints Eigen values, compiled once for the whole suite.
//
// Why: Catch2 stringifies both sides of CHECK(a == b) through operator<<, and Eigen's operator<<
// (print_matrix, IOFormat, width computations) is instantiated again for every distinct matrix and
// expression type of every test TU. Measured on tests/lie/laws_test.cpp: 95 s → 78 s of CPU (-O1)
// with stringification off. This specialization converts any real-valued dense Eigen value to a
// MatrixXd and prints it in one non-template function (support/test_support.cpp), so failure
// messages keep the values at the cost of one cast per type.
//
// It is in the tests' precompiled header (tests/CMakeLists.txt), so every test sees it before its
// first CHECK. Values of other scalars (ceres::Jet) keep Catch2's default.
#pragma once

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <string>
#include <type_traits>

namespace wolfpack::test {
/// m as Catch2 shows it, on one line at full precision: (a, b, c)^T for a column, [a, b; c, d] else.
std::string formatMatrix(const Eigen::MatrixXd& m);
}  // namespace wolfpack::test

namespace Catch {
template <class T>
struct StringMaker<T, std::enable_if_t<std::is_base_of_v<Eigen::DenseBase<T>, T> &&
                                       std::is_arithmetic_v<typename Eigen::internal::traits<T>::Scalar>>> {
  static std::string convert(const T& value) {
    return wolfpack::test::formatMatrix(value.template cast<double>().eval());
  }
};
}  // namespace Catch
