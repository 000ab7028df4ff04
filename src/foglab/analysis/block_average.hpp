// Block averages of a recorded sweep: consecutive runs of `size` samples (the last partial run dropped), each with
// the mean time, mean applied rate, mean output and the standard error of the output mean,
//   se = s / sqrt(size),   s^2 = sum (y_{i+1} - y_i)^2 / (2 (size - 1))
// (the successive-difference variance: blind to the sweep's trend inside the block, exact for white noise).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace foglab {

struct Block {
  double time_s = 0.0;
  double applied = 0.0;
  double applied_min = 0.0;
  double applied_max = 0.0;
  double output = 0.0;
  double output_se = 0.0;
  std::size_t first = 0;  // sample index
  std::size_t count = 0;
};

std::vector<Block> block_averages(std::span<const double> time_s, std::span<const double> applied,
                                  std::span<const double> output, std::size_t size);

}  // namespace foglab
