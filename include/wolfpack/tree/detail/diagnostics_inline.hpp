// wolfpack/tree/detail/diagnostics_inline.hpp — where the diagnostics' non-template code is compiled.
//
// The tree check's verification (tree_check.hpp) and the health summary's text (problem/health.hpp)
// are plain functions that build many strings: compiled in every TU that calls them, they cost
// hello_wolfpack.cpp ~2.5 s at -O2. A target that links wolfpack::diagnostics gets
// WOLFPACK_DIAGNOSTICS_PRECOMPILED: the headers then only declare them and the library
// (src/problem/diagnostics.cpp) holds the one definition. Without it they stay
// inline in the headers, as header-only use needs.
#pragma once

#if defined(WOLFPACK_DIAGNOSTICS_PRECOMPILED) || defined(WOLFPACK_DIAGNOSTICS_BUILDING)
#define WOLFPACK_DIAGNOSTICS_INLINE
#else
#define WOLFPACK_DIAGNOSTICS_INLINE inline
#endif
