// wolfpack/io/detail/io_inline.hpp — where the file readers' and writers' code is compiled.
//
// The readers and writers of io/ are plain functions that parse, check and build strings; g2o's also
// decomposes every edge's information (a SelfAdjointEigenSolver). Compiled in every TU that calls
// them they cost ~1 s each at -O3, readG2o + writeG2o 6.6 s. A target that links wolfpack::io gets
// WOLFPACK_IO_PRECOMPILED: the headers then only declare them and the library (src/io/io.cpp)
// holds the one definition. Without it they stay inline in the headers, as header-only use needs
// (the fuzzers, which instrument the readers in their own TU).
#pragma once

#if defined(WOLFPACK_IO_PRECOMPILED) || defined(WOLFPACK_IO_BUILDING)
#define WOLFPACK_IO_INLINE
#else
#define WOLFPACK_IO_INLINE inline
#endif

#if defined(WOLFPACK_IO_PRECOMPILED) && !defined(WOLFPACK_IO_BUILDING)
#define WOLFPACK_IO_DEFINITIONS 0
#else
#define WOLFPACK_IO_DEFINITIONS 1
#endif
