#include "foglab/procedures/fit_starts.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "foglab/procedures/exit_lag.hpp"

namespace foglab {

namespace {

struct Scored {
  FitStart start;
  double cost = -1.0;  // sum of squared residuals; < 0: not evaluated
};

// The best of the points `at(i, u)` over i in [-count, count] and u in `ramps`, starting from `best`.
template <class At>
void keep_best(const SweptLoopModel& model, const SweepRecord& rec, const FitWindow& w, int count,
               std::initializer_list<double> ramps, At at, Scored& best) {
  for (int i = -count; i <= count; ++i) {
    for (double u : ramps) {
      const FitStart s = at(i, u);
      const auto pred = model.predict(rec, s.params, w.first, w.last, s.initial_ramp_rad);
      double cost = 0.0;
      for (std::size_t j = 0; j < pred.size(); ++j) cost += std::pow(rec.output_rad_per_s[w.first + j] - pred[j], 2);
      if (best.cost < 0.0 || cost < best.cost) best = {s, cost};
    }
  }
}

// The bias that puts the exit edge of p's band where the record's exit is (see the header); half: p's half width.
double bias_from_exit(const SweptLoopModel& model, const SweepRecord& rec, const ZeroOutputReading& raw,
                      SweptModelParams p, double& half) {
  double lo = 0.0;
  double hi = 0.0;
  model.lock_interval({p.scale, 0.0, p.ks_factor}, lo, hi);
  half = 0.5 * (hi - lo);
  double center = 0.5 * (raw.lower_rad_per_s + raw.upper_rad_per_s);
  std::size_t exit = raw.core_last;
  while (exit < rec.size() && rec.resets[exit] == 0) ++exit;
  if (raw.from_resets && exit < rec.size()) {
    const double up = raw.sweep_rate_rad_per_s2 > 0.0 ? 1.0 : -1.0;
    const double lag_scale = std::abs(raw.sweep_rate_rad_per_s2) * model.lock_time_constant_s(p.scale);
    const double lag = p.scale > 0.0 ? raw.plateau_rad_per_s : up * negative_k_exit_lag(lag_scale, 2.0 * half);
    center = rec.input_rad_per_s[exit] - lag - up * half;
  }
  return 0.5 * (lo + hi) - center;
}

// The grid's base points (see the header): the start p, its scales for a non-linear shape, or for a k < 0 stand-in
// its spans and T, each with the bias its exit gives.
std::vector<SweptModelParams> grid_bases(const SweptLoopModel& model, const SweepRecord& rec,
                                        const ZeroOutputReading& raw, SweptModelParams p, bool linear,
                                        bool fit_ks_factor) {
  std::vector<SweptModelParams> bases;
  if (!linear) {
    for (double f : {0.8, 0.9, 1.0, 1.1, 1.25}) bases.push_back({p.scale * f, p.bias_rad_per_s});
  } else if (p.scale < 0.0 && fit_ks_factor) {
    for (double f : {0.92, 0.96, 1.0, 1.04, 1.08})
    for (double t : {0.98, 1.0, 1.02}) {
      SweptModelParams q{p.scale / t, 0.0, 1.0 / (f * t)};  // span s / g times f, T = tau / s times t
      double half = 0.0;
      q.bias_rad_per_s = bias_from_exit(model, rec, raw, q, half);
      bases.push_back(q);
    }
  } else {
    bases.push_back(p);
  }
  return bases;
}

}  // namespace

std::vector<FitStart> fit_starts(const SweptLoopModel& model, const SweepRecord& rec, const ZeroOutputReading& raw,
                                 double k_plateau, const FitWindow& w, bool fit_ks_factor) {
  SweptModelParams p{model.configured_scale(), 0.0};
  if (p.scale == 0.0) p.scale = k_plateau;  // nothing configured: the plateau's k
  double lo = 0.0;
  double hi = 0.0;
  if (!raw.found || p.scale == 0.0) return {};
  if (!model.lock_interval(p, lo, hi) || !(hi > lo)) return {FitStart{p, w.initial_ramp_rad}};
  const double raw_half = 0.5 * (raw.upper_rad_per_s - raw.lower_rad_per_s);
  if (p.scale > 0.0) p.scale = p.scale * raw_half / (0.5 * (hi - lo));
  const bool linear = model.shape(1.0) == 1.0 && model.shape(2.0) == 2.0;
  if (k_plateau > 0.0 && linear) p.scale = k_plateau;
  double half = 0.0;
  p.bias_rad_per_s = bias_from_exit(model, rec, raw, p, half);
  const std::vector<SweptModelParams> bases = grid_bases(model, rec, raw, p, linear, fit_ks_factor);
  const int steps = linear ? 8 : 20;
  const double travel = (w.first > 0 && rec.output_rad_per_s[w.first - 1] > 0.0 ? -0.5 : 0.5) *
                        w.initial_ramp_span_rad;  // output > 0: a falling ramp
  const double post_reset = w.initial_ramp_rad;
  // Per scale the best with the post-reset ramp and the best of all ramps.
  std::vector<Scored> at_reset;
  std::vector<Scored> coarse;
  for (const SweptModelParams& base : bases) {
    const auto at = [&](int i, double u) {
      SweptModelParams q = base;
      q.bias_rad_per_s += 0.02 * i * half;
      return FitStart{q, post_reset + u * travel};
    };
    Scored best;
    keep_best(model, rec, w, steps, {0.0}, at, best);
    at_reset.push_back(best);
    keep_best(model, rec, w, steps, {0.5, 1.0}, at, best);
    coarse.push_back(best);
  }
  const auto by_cost = [](const Scored& a, const Scored& b) { return a.cost < b.cost; };
  std::sort(coarse.begin(), coarse.end(), by_cost);
  std::vector<FitStart> starts{std::min_element(at_reset.begin(), at_reset.end(), by_cost)->start};
  const double block_sweep = std::max(std::abs(raw.sweep_rate_rad_per_s2) * rec.block_s, 1e-4 * half);
  const int medium = std::min(16, static_cast<int>(std::ceil(0.02 * half / block_sweep)));
  for (std::size_t c = 0; c < std::min<std::size_t>(2, coarse.size()); ++c) {
    Scored best = coarse[c];
    if (best.start != starts.front()) starts.push_back(best.start);
    for (const auto& [count, step] : {std::pair{medium, block_sweep}, std::pair{8, block_sweep / 8.0}}) {
      const FitStart around = best.start;
      keep_best(model, rec, w, count, {-0.25, 0.0, 0.25}, [&](int i, double u) {
        SweptModelParams q = around.params;
        q.bias_rad_per_s += step * i;
        return FitStart{q, around.initial_ramp_rad + u * travel};
      }, best);
    }
    if (best.cost < coarse[c].cost) starts.push_back(best.start);
  }
  return starts;
}

SweptFit fit_from_starts(const SweptLoopModel& model, const SweepRecord& rec, const std::vector<FitStart>& starts,
                         const FitWindow& window, double noise_rad_per_s, int max_iterations,
                         const std::function<void(int iterations)>& on_iteration, bool fit_ks_factor) {
  SweptFit best;
  bool have = false;
  int done = 0;
  for (const FitStart& s : starts) {
    FitWindow w = window;
    w.initial_ramp_rad = s.initial_ramp_rad;
    std::function<void(int)> counted;
    if (on_iteration) counted = [&](int i) { on_iteration(done + i); };
    SweptFit f = fit_swept_model(model, rec, s.params, w, noise_rad_per_s, max_iterations, counted, fit_ks_factor);
    done += f.iterations + 1;
    const bool better = !have || (best.degenerate && !f.degenerate) ||
                        (f.degenerate == best.degenerate && std::isfinite(f.loss) && f.loss < best.loss);
    if (better) best = std::move(f);
    have = true;
  }
  return best;
}

}  // namespace foglab
