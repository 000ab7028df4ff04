// Counts calls to the global operator new and delete, for the "no heap allocation per step" tests (STYLE.md point
// 10). Include it in exactly one test file of an executable: it replaces every form of the global operator new /
// delete of that executable. Counting is on only while an AllocationCount lives, so gtest's own allocations outside
// it are not counted; do not assert inside the scope (a failing assertion allocates).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace foglab::test {

inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_news{0};
inline std::atomic<long> g_deletes{0};

// Starts counting at construction (from zero), stops at destruction. Not nestable.
class AllocationCount {
 public:
  AllocationCount() {
    g_news = 0;
    g_deletes = 0;
    g_counting = true;
  }
  ~AllocationCount() { g_counting = false; }
  AllocationCount(const AllocationCount&) = delete;
  AllocationCount& operator=(const AllocationCount&) = delete;
  long news() const { return g_news.load(); }
  long deletes() const { return g_deletes.load(); }
};

inline void* counted_alloc(std::size_t n, std::size_t align) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_news;
  if (n == 0) n = 1;
  if (align <= alignof(std::max_align_t)) return std::malloc(n);
  return std::aligned_alloc(align, (n + align - 1) / align * align);
}
inline void counted_free(void* p) {
  if (p == nullptr) return;
  if (g_counting.load(std::memory_order_relaxed)) ++g_deletes;
  std::free(p);
}
inline void* counted_alloc_or_throw(std::size_t n, std::size_t align) {
  if (void* p = counted_alloc(n, align)) return p;
  throw std::bad_alloc();
}

}  // namespace foglab::test

// The replaceable global allocation functions ([new.delete]): plain, array, nothrow and aligned forms.
void* operator new(std::size_t n) { return foglab::test::counted_alloc_or_throw(n, 0); }
void* operator new[](std::size_t n) { return foglab::test::counted_alloc_or_throw(n, 0); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return foglab::test::counted_alloc(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return foglab::test::counted_alloc(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) {
  return foglab::test::counted_alloc_or_throw(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return foglab::test::counted_alloc_or_throw(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return foglab::test::counted_alloc(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return foglab::test::counted_alloc(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { foglab::test::counted_free(p); }
void operator delete[](void* p) noexcept { foglab::test::counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { foglab::test::counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { foglab::test::counted_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { foglab::test::counted_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { foglab::test::counted_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { foglab::test::counted_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { foglab::test::counted_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { foglab::test::counted_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { foglab::test::counted_free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { foglab::test::counted_free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { foglab::test::counted_free(p); }
