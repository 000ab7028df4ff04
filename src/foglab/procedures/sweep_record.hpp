// A recorded sweep at block resolution: what a dead-band procedure measures and what the model is fitted to.
// Block i covers [time_s[i] - block_s / 2, time_s[i] + block_s / 2); input is the rate the gyro should read (true
// rate plus nominal injected rate), output what it read, both block means in rad/s.
#pragma once

#include <cstdint>
#include <vector>

namespace foglab {

struct SweepRecord {
  double block_s = 0.0;
  std::vector<double> time_s;
  std::vector<double> input_rad_per_s;
  std::vector<double> output_rad_per_s;
  std::vector<std::int64_t> resets;
  std::size_t size() const { return time_s.size(); }
};

}  // namespace foglab
