// wolfpack/problem/profiler.hpp — per-section timing, as WOLF's profiler reports per-processor times.
//
// What: Profiler holds named sections registered up front; add(name) returns a Section handle, so
// the hot path never looks a string up. Each section keeps count, total and max of every duration
// recorded and stores the first `capacity` durations (steady_clock, ns) in storage reserved by
// add(). summary() gives count, total, mean, median, p99 and max per section; print(os) writes
// them as a table in µs. ScopedTimer records the time from its construction to its destruction.
// Median and p99 are nearest-rank percentiles (the ⌈p·n⌉-th smallest stored duration), found by
// nth_element on a copy.
//
// Minimal use:
//   Profiler prof(10000);                               // durations stored per section
//   const Profiler::Section imu = prof.add("imu");      // at set-up: allocates
//   { ScopedTimer timer(prof, imu); est.process<"imu">(t, u); }   // per sample: no allocation
//   prof.print(std::cout);
//
// Invariants: record() and ScopedTimer never allocate (storage is reserved by add()); count, total,
// mean and max cover every recorded duration; stored = min(count, capacity).
//
// WARNING
//  * Beyond capacity durations are counted but no longer stored: median and p99 then describe the
//    first `capacity` durations only (Stats::stored says how many; print() marks the row with '*').
//  * Not thread-safe: one profiler per thread, or time only the thread that owns it.
//  * A Section is only meaningful for the Profiler that returned it.
#pragma once

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace wolfpack {

class Profiler {
 public:
  using Clock = std::chrono::steady_clock;
  using ns = std::chrono::nanoseconds;

  /// A registered section: its index, in registration order.
  struct Section {
    std::uint32_t index = 0;
  };

  struct Stats {
    std::string name;
    std::size_t count = 0;   // durations recorded
    std::size_t stored = 0;  // of which stored (what median and p99 are taken over)
    ns total{0}, mean{0}, median{0}, p99{0}, max{0};
  };

  /// `capacity`: durations stored per section.
  explicit Profiler(std::size_t capacity) : capacity_(capacity) {}

  /// Registers a section and reserves its storage; the only call that allocates, besides summary/print.
  Section add(std::string name) {
    sections_.emplace_back(std::move(name));
    sections_.back().samples.reserve(capacity_);
    return Section{static_cast<std::uint32_t>(sections_.size() - 1)};
  }

  void record(Section s, ns d) noexcept {
    assert(s.index < sections_.size());
    Data& x = sections_[s.index];
    ++x.count;
    x.total += d;
    x.max = std::max(x.max, d);
    if (x.samples.size() < capacity_) x.samples.push_back(d);  // within the reserved storage
  }

  std::size_t capacity() const { return capacity_; }
  std::size_t sections() const { return sections_.size(); }

  /// One Stats per section, in registration order.
  std::vector<Stats> summary() const {
    std::vector<Stats> out;
    out.reserve(sections_.size());
    std::vector<ns> copy;
    for (const Data& x : sections_) {
      Stats s{x.name, x.count, x.samples.size(), x.total, ns{0}, ns{0}, ns{0}, x.max};
      if (x.count > 0) s.mean = x.total / static_cast<ns::rep>(x.count);
      copy.assign(x.samples.begin(), x.samples.end());
      s.median = percentile(copy, 50);
      s.p99 = percentile(copy, 99);
      out.push_back(std::move(s));
    }
    return out;
  }

  /// The summary as a table in µs; '*' after the count: median and p99 over the first `capacity` only.
  void print(std::ostream& os) const {
    const std::vector<Stats> stats = summary();
    std::size_t width = 7;  // "section"
    for (const Stats& s : stats) width = std::max(width, s.name.size());
    const auto flags = os.flags();
    const auto precision = os.precision();
    os << std::left << std::setw(static_cast<int>(width)) << "section" << std::right << std::setw(11) << "count";
    for (const char* column : {"total µs", "mean µs", "median µs", "p99 µs", "max µs"})
      os << std::setw(13 + 1) << column;  // µ is two bytes: one more column of width
    os << '\n' << std::fixed << std::setprecision(1);
    for (const Stats& s : stats) {
      os << std::left << std::setw(static_cast<int>(width)) << s.name << std::right << std::setw(10) << s.count
         << (s.stored < s.count ? '*' : ' ');
      for (ns d : {s.total, s.mean, s.median, s.p99, s.max}) os << std::setw(13) << std::chrono::duration<double, std::micro>(d).count();
      os << '\n';
    }
    os.flags(flags);
    os.precision(precision);
  }

 private:
  struct Data {
    std::string name;
    std::vector<ns> samples;
    std::size_t count = 0;
    ns total{0}, max{0};
    explicit Data(std::string n) : name(std::move(n)) {}
  };

  // Nearest rank: the ⌈percent·n/100⌉-th smallest; reorders v.
  static ns percentile(std::vector<ns>& v, std::size_t percent) {
    if (v.empty()) return ns{0};
    const std::size_t rank = std::max<std::size_t>(1, (percent * v.size() + 99) / 100);
    const auto nth = v.begin() + static_cast<std::ptrdiff_t>(rank - 1);
    std::nth_element(v.begin(), nth, v.end());
    return *nth;
  }

  std::size_t capacity_;
  std::vector<Data> sections_;
};

/// Records into `section` the time from construction to destruction.
class ScopedTimer {
 public:
  ScopedTimer(Profiler& profiler, Profiler::Section section) noexcept
      : profiler_(profiler), section_(section), start_(Profiler::Clock::now()) {}
  ~ScopedTimer() { profiler_.record(section_, std::chrono::duration_cast<Profiler::ns>(Profiler::Clock::now() - start_)); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  Profiler& profiler_;
  Profiler::Section section_;
  Profiler::Clock::time_point start_;
};

}  // namespace wolfpack
