// wolfpack/problem/health.hpp — what happened to the data: per processor, every datum by the status
// it got, and what was accepted but not used (late, factors not made, chains restarted).
//
// What: Problem::health() returns a Health (one ProcessorHealth per processor, in composition
// order); describe(health) is its text, one line per processor, for a program's output:
//   odom/odom2d: 16 data, 14 ok, 2 refused (1 non-finite, 1 out of order); late 0, factors not made 0, restarts 0
// A counter nobody prints is how a dropped factor went unnoticed (an odometry chain cut 18 times
// on MRCLAM was found by printing the tree): the examples print this at their end.
//
// Minimal use:
//   std::cout << describe(est.health());
//   if (!est.health().clean()) std::cerr << "something was refused, dropped or not made\n";
//
// After a solve it also holds each factor kind's χ²/dim at the estimate (consistency.hpp), and
// describe() names a kind that disagrees with the rest of the model (χ²/dim > 9: a frame mix-up).
//
// Invariants: statuses[s] counts the calls of process<>() on that processor that returned s (the
// Problem counts them, so every processor is covered); stats are the processor's own
// (processor.hpp), zero for a processor that keeps none.
#pragma once

#include <wolfpack/motion/status.hpp>
#include <wolfpack/problem/consistency.hpp>
#include <wolfpack/problem/processor.hpp>
#include <wolfpack/tree/detail/diagnostics_inline.hpp>

#include <array>
#include <cstddef>
#include <numeric>
#include <string>
#include <vector>

namespace wolfpack {

struct ProcessorHealth {
  std::string sensor;     // the sensor's name in the composition
  std::string processor;  // the processor's kName
  std::array<std::size_t, motion::kStatusCount> statuses{};  // data handed to it, by returned status
  ProcessorStats stats;

  std::size_t data() const { return std::accumulate(statuses.begin(), statuses.end(), std::size_t{0}); }
  std::size_t refused() const { return data() - statuses[0]; }
  /// Data or factors that were given but do not constrain anything.
  std::size_t unused() const { return refused() + stats.late + stats.invalid_factors; }
};

struct Health {
  std::vector<ProcessorHealth> processors;
  /// After a solve: each factor kind's χ²/dim at the estimate (consistency.hpp); empty before one.
  std::vector<FactorConsistency> factors;
  std::size_t unused() const {
    std::size_t n = 0;
    for (const ProcessorHealth& p : processors) n += p.unused();
    return n;
  }
  bool clean() const { return unused() == 0; }
};

/// One line per processor: data, refused by status, late, factors not made, restarts
/// (problem/detail/health_text.hpp).
WOLFPACK_DIAGNOSTICS_INLINE std::string describe(const Health& h);

}  // namespace wolfpack

#ifndef WOLFPACK_DIAGNOSTICS_PRECOMPILED
#include <wolfpack/problem/detail/health_text.hpp>  // header-only use: the definition, inline
#endif
