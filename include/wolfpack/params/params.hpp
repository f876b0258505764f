// wolfpack/params/params.hpp — aggregator: everything of params/ (Error, rules, Reader, load/parse).
// Link wolfpack::json to use them. Of params/, only load.hpp includes nlohmann-json (reader.hpp its
// forward declarations): a reader that needs no document of its own includes reader.hpp and rules.hpp.
#pragma once

#include "wolfpack/params/error.hpp"
#include "wolfpack/params/load.hpp"
#include "wolfpack/params/reader.hpp"
#include "wolfpack/params/rules.hpp"
