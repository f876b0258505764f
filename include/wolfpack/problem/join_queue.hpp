// wolfpack/problem/join_queue.hpp — what waits to be joined: data waiting for a keyframe, or
// keyframes waiting for data. One queue for every processor.
//
// What: JoinQueue<T, N> holds at most N (stamp, value) entries in time order, in place (no heap of
// its own). The processors' four waits are its four operations:
//   push       a datum with no keyframe near it waits (full: the oldest gives way — counted late)
//   takeNear   a keyframe was created: every datum within tolerance of it joins it
//   takeThrough the data reached a waiting keyframe (motion): every keyframe at or before it is closed
//   dropIf     a datum that can no longer be joined is dropped (counted late; dropUnjoinable: the
//              usual rule, older than the newest keyframe by more than the tolerance)
// Each taken entry is removed before fn sees it, so fn may push or take again (a join that creates
// a keyframe re-enters the processor's keyframeCreated).
//
// Minimal use (as AbsoluteProcessor does):
//   JoinQueue<Measurement, 16> waiting;
//   if (waiting.push(t, m)) ++late;                        // full: the oldest waiting datum gave way
//   joined += waiting.takeNear(t_kf, tol, [&](const auto& e) { join(kf, e.t, e.value); });
//
// Invariants: entries() is sorted by stamp (equal stamps in arrival order); size() <= N.
#pragma once

#include <wolfpack/state/time_stamp.hpp>

#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <utility>

namespace wolfpack {

template <class T, std::size_t N>
class JoinQueue {
  static_assert(N > 0, "wolfpack::JoinQueue<T, N>: N must be at least 1");
  static_assert(std::default_initializable<T> && std::movable<T>,
                "wolfpack::JoinQueue<T, N>: T must be default-constructible and movable (entries are stored in place)");

 public:
  struct Entry {
    TimeStamp t;
    T value;
  };
  static constexpr std::size_t kCapacity = N;

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == N; }
  std::span<const Entry> entries() const { return {entries_.data(), size_}; }
  void clear() { size_ = 0; }

  /// Inserts (t, value) in time order, after entries of the same stamp. When the queue is full the
  /// oldest entry gives way first: returns true then (the caller counts it late).
  bool push(TimeStamp t, T value) {
    const bool gave_way = full();
    if (gave_way) eraseAt(0);
    std::size_t i = size_;
    for (; i > 0 && t < entries_[i - 1].t; --i) entries_[i] = std::move(entries_[i - 1]);
    entries_[i] = Entry{t, std::move(value)};
    ++size_;
    return gave_way;
  }

  /// fn(entry) for every entry within `tolerance` of t, oldest first, each removed before fn sees it;
  /// returns how many.
  template <class Fn>
  std::size_t takeNear(TimeStamp t, Duration tolerance, Fn&& fn) {
    return takeIf([&](const Entry& e) { return abs(e.t - t) <= tolerance; }, fn);
  }

  /// fn(entry) for every entry stamped at or before t, oldest first, each removed before fn sees it;
  /// returns how many.
  template <class Fn>
  std::size_t takeThrough(TimeStamp t, Fn&& fn) {
    return takeIf([&](const Entry& e) { return e.t <= t; }, fn);
  }

  /// Drops the data no keyframe will join any more: older than the tree's newest keyframe by more
  /// than `tolerance`, with no keyframe within `tolerance` of them. Returns how many (late).
  template <class TreeT>
  std::size_t dropUnjoinable(const TreeT& tree, Duration tolerance) {
    const auto* newest = tree.frame(tree.lastFrame());
    if (!newest) return 0;
    return dropIf([&](const Entry& e) { return e.t + tolerance < newest->t && !tree.frameNear(e.t, tolerance); });
  }

  /// Removes every entry for which pred(entry) holds; returns how many.
  template <class Pred>
  std::size_t dropIf(Pred&& pred) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < size_; ++i)
      if (!pred(std::as_const(entries_[i]))) {
        if (kept != i) entries_[kept] = std::move(entries_[i]);
        ++kept;
      }
    const std::size_t dropped = size_ - kept;
    size_ = kept;
    return dropped;
  }

 private:
  // The scan restarts after each fn: fn may have pushed or taken entries.
  template <class Pred, class Fn>
  std::size_t takeIf(const Pred& pred, Fn& fn) {
    std::size_t taken = 0;
    for (std::size_t i = 0; i < size_;) {
      if (!pred(std::as_const(entries_[i]))) {
        ++i;
        continue;
      }
      Entry e = std::move(entries_[i]);
      eraseAt(i);
      fn(std::as_const(e));
      ++taken;
      i = 0;
    }
    return taken;
  }

  void eraseAt(std::size_t i) {
    for (; i + 1 < size_; ++i) entries_[i] = std::move(entries_[i + 1]);
    --size_;
  }

  std::array<Entry, N> entries_{};
  std::size_t size_ = 0;
};

}  // namespace wolfpack
