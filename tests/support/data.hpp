// tests/support/data.hpp — where the recorded datasets are, and how a test that needs them skips.
//
// dataPath("euroc_v1_01_easy/mav0/imu0/data.csv") returns the file under WOLFPACK_DATA_DIR (the
// environment variable, else the path CMake baked in). When the file is missing the test prints why
// and exits with code 4, which ctest reports as skipped (SKIP_RETURN_CODE). CI never skips: .ci/run
// fails before the tests when ../shared/data is missing.
#pragma once

#include "../../examples/common/data_dir.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace wolfpack::test {

/// The examples' rule (examples/common/data_dir.hpp): the environment, else CMake's, else ../shared/data.
inline std::string dataDir() { return examples::dataDir(); }

inline std::string dataPath(const std::string& relative) {
  const std::string path = dataDir() + "/" + relative;
  if (!std::filesystem::exists(path)) {
    std::printf("SKIPPED: dataset file %s is missing (set WOLFPACK_DATA_DIR)\n", path.c_str());
    std::fflush(stdout);
    std::exit(4);
  }
  return path;
}

}  // namespace wolfpack::test
