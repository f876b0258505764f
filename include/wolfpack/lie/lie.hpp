// wolfpack/lie/lie.hpp — every Lie group of wolfpack (includes only). Printing: lie/lie_io.hpp.
#pragma once

#include <wolfpack/lie/bundle.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/se2.hpp>
#include <wolfpack/lie/se23.hpp>
#include <wolfpack/lie/se3.hpp>
#include <wolfpack/lie/so2.hpp>
#include <wolfpack/lie/so3.hpp>
