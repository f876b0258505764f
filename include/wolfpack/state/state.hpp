// wolfpack/state/state.hpp — aggregator: every embedded-safe header of state/ (not the *_io.hpp).
#pragma once

#include "wolfpack/state/space.hpp"
#include "wolfpack/state/state_block.hpp"
#include "wolfpack/state/state_composite.hpp"
#include "wolfpack/state/state_key.hpp"
#include "wolfpack/state/time_stamp.hpp"
