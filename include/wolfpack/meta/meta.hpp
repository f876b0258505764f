// wolfpack/meta/meta.hpp — aggregator: includes every header of meta/ (type lists, fixed strings).
#pragma once

#include "wolfpack/meta/fixed_string.hpp"
#include "wolfpack/meta/type_list.hpp"
