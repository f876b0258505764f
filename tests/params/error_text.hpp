#pragma once

#include <string>

#include "wolfpack/params/error.hpp"

namespace wolfpack_test {

// The full message of the params::Error thrown by f, or a marker when f throws nothing (or
// something else), so that CHECK(errorText(...) == "...") compares complete texts.
template <class F>
std::string errorText(F&& f) {
  try {
    f();
  } catch (const wolfpack::params::Error& e) {
    return e.what();
  } catch (...) {
    return "<an exception that is not params::Error>";
  }
  return "<no error>";
}

}  // namespace wolfpack_test
