// tests/support/matrix_exp.hpp — the matrix exponential, the oracle of the lie laws test.
//
// Defined once in test_support.cpp (Eigen's MatrixFunctions at dynamic size): written inline as
// H.exp() on each group's fixed-size hat, it instantiated a Padé solver per matrix size (clang
// -ftime-trace of laws_test: ~2 s of templates for the 2×2 one alone), in every sanitized build.
#pragma once

#include <Eigen/Core>

namespace wolfpack::test {

/// exp(A) for a square A.
Eigen::MatrixXd matrixExp(const Eigen::MatrixXd& A);

}  // namespace wolfpack::test
