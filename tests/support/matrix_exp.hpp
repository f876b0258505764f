// tests/support/matrix_exp.hpp — the matrix exponential, the oracle of the lie laws test.
//
// Defined once in test_support.cpp (scaling and squaring of a Taylor series, dynamic size): Eigen's
// MatrixFunctions H.exp() on each group's fixed-size hat instantiated a Padé solver per matrix size
// (clang -ftime-trace of laws_test: ~2 s of templates for the 2×2 one alone).
#pragma once

#include <Eigen/Core>

namespace wolfpack::test {

/// exp(A) for a square A.
Eigen::MatrixXd matrixExp(const Eigen::MatrixXd& A);

}  // namespace wolfpack::test
