// wolfpack/tree/pool.hpp — stable storage and stable handles for the nodes of the tree.
//
// What: Pool<T> stores objects of one node type in fixed-size chunks, so an object never moves once
// constructed (state blocks are neither copyable nor movable, and a solver keeps their addresses).
// emplace() returns a Handle<T> {index, generation}; erase() destroys the object and bumps the slot's
// generation, so a handle kept after the erase no longer resolves (get() returns nullptr) instead of
// reaching whatever reuses the slot. Freed slots are reused first: a tree that adds and removes nodes
// at a steady rate (a sliding window) keeps a flat memory footprint.
//
// Minimal use:
//   tree::Pool<Item> items;
//   tree::Handle<Item> h = items.emplace(1.5, "a");   // constructs Item(1.5, "a") in place
//   if (Item* it = items.get(h)) it->value = 2.0;     // nullptr once erased
//   items.forEach([](tree::Handle<Item>, Item& it) { it.seen = true; });   // in slot order
//   items.erase(h);                                   // h and its copies are stale now
//
// Invariants: get(h) != nullptr ⇔ h was returned by emplace() and not erased since; the address of
// a live object never changes; size() is the number of live objects.
//
// WARNING
//  * Not thread-safe: the tree serializes access (the solver thread works on its own copy).
//  * forEach visits slots in index order, which is not insertion order once slots are reused.
//  * Erasing the object being visited inside forEach is allowed; erasing others is too (they are
//    skipped if not yet visited), inserting is not (it may add a chunk).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace wolfpack::tree {

/// A stable reference to a node of type T in its Pool. Default: the null handle.
template <class T>
struct Handle {
  static constexpr std::uint32_t kNull = 0xffffffffu;
  std::uint32_t index = kNull;
  std::uint32_t generation = 0;

  bool null() const { return index == kNull; }
  explicit operator bool() const { return !null(); }
  friend bool operator==(Handle, Handle) = default;
};

template <class T, std::size_t ChunkSize = 64>
class Pool {
  static_assert(ChunkSize > 0, "wolfpack::tree::Pool<T, ChunkSize>: ChunkSize must be > 0");

 public:
  using value_type = T;

  Pool() = default;
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;
  ~Pool() { clear(); }

  template <class... Args>
  Handle<T> emplace(Args&&... args) {
    std::uint32_t index;
    if (!free_.empty()) {
      index = free_.back();
      free_.pop_back();
    } else {
      index = static_cast<std::uint32_t>(capacity_);
      if (capacity_ % ChunkSize == 0) chunks_.push_back(std::make_unique<Slot[]>(ChunkSize));
      ++capacity_;
    }
    Slot& s = slot(index);
    ::new (static_cast<void*>(s.storage)) T(std::forward<Args>(args)...);  // may throw: slot stays free
    s.alive = true;
    ++size_;
    return Handle<T>{index, s.generation};
  }

  /// Destroys the object; false (and nothing happens) for a stale or null handle.
  bool erase(Handle<T> h) {
    T* p = get(h);
    if (!p) return false;
    Slot& s = slot(h.index);
    p->~T();
    s.alive = false;
    ++s.generation;
    free_.push_back(h.index);
    --size_;
    return true;
  }

  T* get(Handle<T> h) {
    if (h.index >= capacity_) return nullptr;
    Slot& s = slot(h.index);
    return s.alive && s.generation == h.generation ? object(s) : nullptr;
  }
  const T* get(Handle<T> h) const { return const_cast<Pool*>(this)->get(h); }
  bool contains(Handle<T> h) const { return get(h) != nullptr; }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  /// Slots ever created (live + free): what the memory footprint is made of.
  std::size_t capacity() const { return capacity_; }

  /// f(Handle<T>, T&) for every live object, in slot order.
  template <class F>
  void forEach(F&& f) {
    for (std::uint32_t i = 0; i < capacity_; ++i) {
      Slot& s = slot(i);
      if (s.alive) f(Handle<T>{i, s.generation}, *object(s));
    }
  }
  template <class F>
  void forEach(F&& f) const {
    for (std::uint32_t i = 0; i < capacity_; ++i) {
      const Slot& s = const_cast<Pool*>(this)->slot(i);
      if (s.alive) f(Handle<T>{i, s.generation}, static_cast<const T&>(*object(const_cast<Slot&>(s))));
    }
  }

  void clear() {
    for (std::uint32_t i = 0; i < capacity_; ++i) {
      Slot& s = slot(i);
      if (s.alive) {
        object(s)->~T();
        s.alive = false;
        ++s.generation;
        free_.push_back(i);
      }
    }
    size_ = 0;
  }

 private:
  struct Slot {
    alignas(T) unsigned char storage[sizeof(T)];
    std::uint32_t generation = 0;
    bool alive = false;
  };

  Slot& slot(std::uint32_t index) { return chunks_[index / ChunkSize][index % ChunkSize]; }
  static T* object(Slot& s) { return std::launder(reinterpret_cast<T*>(s.storage)); }

  std::vector<std::unique_ptr<Slot[]>> chunks_;
  std::vector<std::uint32_t> free_;
  std::size_t capacity_ = 0;
  std::size_t size_ = 0;
};

}  // namespace wolfpack::tree
