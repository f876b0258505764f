// wolfpack/io/player.hpp — several recorded streams replayed as one, in time order.
//
// What: play(f, streams…) calls f(record) for every record of every stream (each a range of records
// with a TimeStamp member `t`, sorted by it), merged by stamp; records with the same stamp come in
// the order the streams are given, then in their stream's order. A stream of groups (several records
// of one instant: MRCLAM's sightings of one image) is replayed with playGroups(), which hands f a
// std::span of the records that share a stamp.
//
// f may return bool: false stops the replay there (e.g. at the end of a time span).
//
// Minimal use:
//   io::play([&](const auto& x) {
//     if constexpr (std::is_same_v<std::decay_t<decltype(x)>, io::MrclamOdometry>) odometry(x);
//     else image(x);                                   // std::span<const io::MrclamSighting>
//   }, robot.odometry, io::groups(robot.sightings));
//
// Invariants: nothing is copied or dropped; a stream that is not sorted is replayed as given (its
// order is the reader's to check: every reader here refuses stamps that go back).
#pragma once

#include <wolfpack/state/time_stamp.hpp>

#include <cstddef>
#include <span>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace wolfpack::io {

/// A sorted stream viewed as groups of records that share a stamp (see play()).
template <class Record>
struct Groups {
  std::span<const Record> records;
};
template <class Record>
Groups<Record> groups(const std::vector<Record>& records) {
  return {std::span<const Record>(records)};
}

namespace detail {
template <class F, class X>
bool call(F& f, const X& x) {  // f(x), and whether to go on
  if constexpr (std::is_same_v<decltype(f(x)), bool>) return f(x);
  else {
    f(x);
    return true;
  }
}
template <class S>
struct Cursor {  // a plain stream: one record at a time
  const S& s;
  std::size_t i = 0;
  bool done() const { return i >= s.size(); }
  TimeStamp t() const { return s[i].t; }
  template <class F>
  bool emit(F& f) {
    return call(f, s[i++]);
  }
};
template <class Record>
struct Cursor<Groups<Record>> {  // a stream of groups: every record of one stamp at once
  const Groups<Record>& s;
  std::size_t i = 0;
  bool done() const { return i >= s.records.size(); }
  TimeStamp t() const { return s.records[i].t; }
  template <class F>
  bool emit(F& f) {
    std::size_t j = i;
    while (j < s.records.size() && s.records[j].t == s.records[i].t) ++j;
    const std::span<const Record> group = s.records.subspan(i, j - i);
    i = j;
    return call(f, group);
  }
};
}  // namespace detail

template <class F, class... Streams>
void play(F&& f, const Streams&... streams) {
  std::tuple<detail::Cursor<Streams>...> cursors{detail::Cursor<Streams>{streams}...};
  for (;;) {
    // The stream whose next record is the earliest; the first given on a tie.
    std::size_t best = sizeof...(Streams);
    TimeStamp best_t;
    [&]<std::size_t... k>(std::index_sequence<k...>) {
      ((!std::get<k>(cursors).done() && (best == sizeof...(Streams) || std::get<k>(cursors).t() < best_t)
            ? (best = k, best_t = std::get<k>(cursors).t(), 0)
            : 0),
       ...);
    }(std::index_sequence_for<Streams...>{});
    if (best == sizeof...(Streams)) return;
    bool go_on = true;
    [&]<std::size_t... k>(std::index_sequence<k...>) {
      ((k == best ? (go_on = std::get<k>(cursors).emit(f), 0) : 0), ...);
    }(std::index_sequence_for<Streams...>{});
    if (!go_on) return;
  }
}

}  // namespace wolfpack::io
