// tests/support/counting_allocator.hpp — a counting global operator new/delete, for the tests
// and benchmarks that assert or report heap traffic (allocations per sample, bytes per keyframe,
// bytes live on the heap).
//
// What: replaces every replaceable form of operator new and operator delete for the whole
// executable. Each new counts one allocation and its usable size (malloc_usable_size) and
// allocates with malloc (aligned_alloc for over-aligned types); each delete counts one free and
// its usable size. One allocator for all forms, so a sanitizer sees matching pairs whichever form
// the standard library, Catch2 or Ceres picks. Memory taken with malloc directly is not counted.
//
// Minimal use (in exactly one translation unit of the executable):
//   #include "support/counting_allocator.hpp"
//   const auto before = wolfpack::test::heap::snapshot();
//   …;
//   const auto d = wolfpack::test::heap::snapshot() - before;   // d.allocations, d.bytes, d.live()
//
// WARNING
//  * Include it in ONE translation unit per executable: replacement functions may not be inline,
//    so a second inclusion is a duplicate definition at link time.
//  * It counts every thread (relaxed atomics): keep threaded back-ends out of a counted region.
#pragma once

#include <malloc.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace wolfpack::test::heap {

inline std::atomic<std::int64_t> g_allocations{0};
inline std::atomic<std::int64_t> g_frees{0};
inline std::atomic<std::int64_t> g_bytes_allocated{0};
inline std::atomic<std::int64_t> g_bytes_freed{0};

/// The counters at one moment; subtract two snapshots for what happened in between.
struct Snapshot {
  std::int64_t allocations = 0, frees = 0;
  std::int64_t bytes_allocated = 0, bytes_freed = 0;
  /// Bytes live on the heap (allocated − freed): since the start, or the change between two snapshots.
  std::int64_t live() const { return bytes_allocated - bytes_freed; }
  friend Snapshot operator-(const Snapshot& a, const Snapshot& b) {
    return {a.allocations - b.allocations, a.frees - b.frees, a.bytes_allocated - b.bytes_allocated,
            a.bytes_freed - b.bytes_freed};
  }
  friend Snapshot operator+(const Snapshot& a, const Snapshot& b) {
    return {a.allocations + b.allocations, a.frees + b.frees, a.bytes_allocated + b.bytes_allocated,
            a.bytes_freed + b.bytes_freed};
  }
};

inline Snapshot snapshot() {
  return {g_allocations.load(std::memory_order_relaxed), g_frees.load(std::memory_order_relaxed),
          g_bytes_allocated.load(std::memory_order_relaxed), g_bytes_freed.load(std::memory_order_relaxed)};
}

namespace detail {
inline void* counted(std::size_t n, std::size_t align = 0) noexcept {
  if (n == 0) n = 1;
  void* p = align > alignof(std::max_align_t) ? std::aligned_alloc(align, (n + align - 1) / align * align) : std::malloc(n);
  if (p) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    g_bytes_allocated.fetch_add(static_cast<std::int64_t>(malloc_usable_size(p)), std::memory_order_relaxed);
  }
  return p;
}
inline void* countedOrThrow(std::size_t n, std::size_t align = 0) {
  if (void* p = counted(n, align)) return p;
  throw std::bad_alloc();
}
inline void release(void* p) noexcept {
  if (!p) return;
  g_frees.fetch_add(1, std::memory_order_relaxed);
  g_bytes_freed.fetch_add(static_cast<std::int64_t>(malloc_usable_size(p)), std::memory_order_relaxed);
  std::free(p);
}
}  // namespace detail
}  // namespace wolfpack::test::heap

void* operator new(std::size_t n) { return wolfpack::test::heap::detail::countedOrThrow(n); }
void* operator new[](std::size_t n) { return wolfpack::test::heap::detail::countedOrThrow(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  return wolfpack::test::heap::detail::countedOrThrow(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return wolfpack::test::heap::detail::countedOrThrow(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return wolfpack::test::heap::detail::counted(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return wolfpack::test::heap::detail::counted(n); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return wolfpack::test::heap::detail::counted(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return wolfpack::test::heap::detail::counted(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete[](void* p) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete(void* p, std::size_t) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete[](void* p, std::size_t) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete(void* p, std::align_val_t) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { wolfpack::test::heap::detail::release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { wolfpack::test::heap::detail::release(p); }
