#include "foglab/procedures/exit_lag.hpp"

#include <cmath>

namespace foglab {

double negative_k_exit_lag(double lag_scale, double span) {
  if (!(lag_scale > 0.0) || !(span > 0.0)) return 0.0;
  const double q = span / lag_scale;
  double u = std::log1p(q);
  for (int i = 0; i < 60; ++i) u = std::log1p(u + q);
  return lag_scale * u;
}

}  // namespace foglab
