// Counts global operator new calls, for the "no heap allocation per step" tests (STYLE.md point 10). Include it in
// exactly one test file of an executable: it replaces the global operator new / delete of that executable.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace foglab::test {
inline std::atomic<long> g_allocations{0};
inline long allocations() { return g_allocations.load(); }
}  // namespace foglab::test

void* operator new(std::size_t n) {
  ++foglab::test::g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
