#include "foglab/analysis/integrated_angle.hpp"

#include <cstdint>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace foglab {

void IntegratedAngle::reserve(std::size_t samples) {
  if (samples + 1 > capacity_) reallocate(samples + 1);
}

void IntegratedAngle::reallocate(std::size_t capacity) {
  std::unique_ptr<double[]> bigger(new double[capacity]);  // default-initialised: no zero fill
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto begin = reinterpret_cast<std::uintptr_t>(bigger.get());
  const auto end = begin + capacity * sizeof(double);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = end & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // a hint; errors ignored
#endif
  if (size_ > 0) std::memcpy(bigger.get(), x_.get(), size_ * sizeof(double));
  x_ = std::move(bigger);
  capacity_ = capacity;
}

}  // namespace foglab
