#include "foglab/procedures/crosstalk_sign.hpp"

#include <cmath>

namespace foglab {

CrosstalkSignReading read_crosstalk_sign(const SweepRecord& rec, double noise) {
  CrosstalkSignReading out;
  const auto& y = rec.output_rad_per_s;
  const std::size_t n = rec.size();
  if (rec.resets.size() != n || n < 5) return out;
  const double threshold = 3.0 * std::sqrt(2.0) * noise;
  for (std::size_t i = 2; i + 2 < n; ++i) {
    if (rec.resets[i] == 0) continue;
    bool isolated = true;
    for (std::size_t j = i - 2; j <= i + 2; ++j) isolated = isolated && (j == i || rec.resets[j] == 0);
    const double jump = y[i + 1] - y[i - 1];
    if (!isolated || !(std::abs(jump) > threshold)) continue;
    if (jump * (y[i + 1] + y[i - 1]) < 0.0) ++out.votes_negative;
    else ++out.votes_positive;
  }
  if (out.votes_negative >= 3 && out.votes_negative >= 3 * out.votes_positive) out.sign = -1;
  return out;
}

}  // namespace foglab
