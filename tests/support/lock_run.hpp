// Runs an engine (phase or sample: the same interface) for `steps` transit times and gives the lock detector's
// verdict over the second half.
#pragma once

#include <cstdint>

#include "foglab/loop/lock_detector.hpp"

namespace foglab::test {

template <class Engine>
bool locked_in_second_half(Engine engine, std::int64_t steps) {
  engine.advance(steps / 2);
  LockDetector lock;
  lock.start(engine.unwrapped_ramp_rad(), engine.total_resets());
  engine.advance(steps - steps / 2);
  return lock.locked(engine.unwrapped_ramp_rad(), engine.total_resets());
}

}  // namespace foglab::test
