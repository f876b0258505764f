// examples/common/data_dir.hpp — where the examples find ../shared/data: the WOLFPACK_DATA_DIR
// environment variable, else the folder CMake baked in (WOLFPACK_DATA_DIR), else ../shared/data.
// The tests use it too (tests/support/data.hpp, which also skips a test when the data is missing).
#pragma once

#include <cstdlib>
#include <string>

namespace wolfpack::examples {

inline std::string dataDir() {
  if (const char* env = std::getenv("WOLFPACK_DATA_DIR"); env && *env) return env;
#ifdef WOLFPACK_DATA_DIR
  return WOLFPACK_DATA_DIR;
#else
  return "../shared/data";
#endif
}

}  // namespace wolfpack::examples
