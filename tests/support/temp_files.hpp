// tests/support/temp_files.hpp — files for the reader and writer tests: write one, read one back, and
// the message of the exception a call throws.
#pragma once

#include <wolfpack/io/error.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace wolfpack::test {

/// `text` written to <temp dir>/name; returns the path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = std::filesystem::temp_directory_path().string() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

inline std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// what() of the Error that f() throws, or "no error".
template <class Error = io::ReadError, class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace wolfpack::test
