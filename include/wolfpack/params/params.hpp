// wolfpack/params/params.hpp — aggregator: everything of params/ (Error, rules, Reader, load/parse).
// With the `*_json.hpp` readers kept beside their types (docs/json.md), the only headers of wolfpack that
// include nlohmann-json; link wolfpack::json to use them.
#pragma once

#include "wolfpack/params/error.hpp"
#include "wolfpack/params/load.hpp"
#include "wolfpack/params/reader.hpp"
#include "wolfpack/params/rules.hpp"
