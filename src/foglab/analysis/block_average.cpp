#include "foglab/analysis/block_average.hpp"

#include <algorithm>
#include <cmath>

#include "foglab/core/error.hpp"

namespace foglab {

std::vector<Block> block_averages(std::span<const double> t, std::span<const double> a, std::span<const double> y,
                                  std::size_t size) {
  FOGLAB_CHECK(t.size() == a.size() && a.size() == y.size(), "columns of equal length");
  FOGLAB_CHECK(size >= 1, "block size >= 1");
  std::vector<Block> out;
  for (std::size_t first = 0; first + size <= y.size(); first += size) {
    Block b;
    b.first = first;
    b.count = size;
    b.applied_min = b.applied_max = a[first];
    double st = 0.0, sa = 0.0, sy = 0.0, sd = 0.0;
    for (std::size_t i = first; i < first + size; ++i) {
      st += t[i];
      sa += a[i];
      sy += y[i];
      b.applied_min = std::min(b.applied_min, a[i]);
      b.applied_max = std::max(b.applied_max, a[i]);
      if (i > first) sd += (y[i] - y[i - 1]) * (y[i] - y[i - 1]);
    }
    const double n = static_cast<double>(size);
    b.time_s = st / n;
    b.applied = sa / n;
    b.output = sy / n;
    b.output_se = size > 1 ? std::sqrt(sd / (2.0 * (n - 1.0)) / n) : 0.0;
    out.push_back(b);
  }
  return out;
}

}  // namespace foglab
