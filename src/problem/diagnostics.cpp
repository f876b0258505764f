// wolfpack::diagnostics: the tree check's untyped verification and describe(Health), compiled once
// (tree/detail/diagnostics_inline.hpp). One TU: each header defines its functions wherever it is
// included here, so two TUs would define the tree's twice.
#define WOLFPACK_DIAGNOSTICS_BUILDING
#include <wolfpack/problem/health.hpp>
#include <wolfpack/tree/tree_check.hpp>
