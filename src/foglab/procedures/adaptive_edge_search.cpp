#include "foglab/procedures/adaptive_edge_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/procedures/deadband_plan.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "foglab/stimulus/held_rate.hpp"

namespace foglab {
namespace {

// T = -1 / slope of the least-squares line of ln y against t over the points added (0 with fewer than 3 or no decay).
struct LogDecayFit {
  double st = 0.0, sl = 0.0, stt = 0.0, stl = 0.0, n = 0.0;
  void add(double t, double y) {
    const double l = std::log(y);
    st += t;
    sl += l;
    stt += t * t;
    stl += t * l;
    n += 1.0;
  }
  double time_constant() const {
    if (n < 3.0) return 0.0;
    const double slope = (n * stl - st * sl) / (n * stt - st * st);
    return slope < 0.0 ? -1.0 / slope : 0.0;
  }
};

// Either engine: the injector's level drives the adder of the phase engine or the sample engine alike.
// The gyro time procedures/deadband_plan.hpp expects of the search (0 when the gyro has no closed-form band).
double expected_search_time_s(const GyroConfig& c) {
  if (!band_model(c)) return 0.0;
  try {
    return plan_deadband(c, kDefaultPlanPrecision).methods[static_cast<std::size_t>(PlanMethod::kAdaptive)].gyro_time_s;
  } catch (const InputError&) {
    return 0.0;  // a band the plan cannot serve: the progress line's total grows with the search
  }
}

template <class Engine>
class Search {
 public:
  Search(const GyroConfig& c, const DeadbandOptions& o)
      : level_(std::make_shared<double>(0.0)),
        offset_(o.true_rate_rad_per_s + deg_per_h_to_rad_per_s(derive(c).earth_rate_input_deg_per_h)),
        engine_(c, std::make_shared<ConstantRate>(o.true_rate_rad_per_s), options()),
        progress_(o.progress),
        expected_s_(expected_search_time_s(c)) {}

  // Holds the input at `input` for up to `duration` s; stops early at a reset when `stop_at_reset`.
  Dwell dwell(double input, double duration, bool stop_at_reset, const char* purpose) {
    *level_ = input - offset_;
    Dwell d{input, engine_.time_s(), 0.0, false, 0.0, purpose};
    const double period = engine_.derived().output_period_s;
    const auto n = std::max<std::int64_t>(1, std::llround(duration / period));
    tail_count_ = 0;
    if (engine_.time_s() + duration > kMaxGyroTime_s) {
      throw InputError("adaptive search: more than 1e7 s of gyro time without bracketing the edges");
    }
    for (std::int64_t i = 0; i < n; ++i) {
      // Progress every 256 outputs against the plan's estimate, stretched once the search runs past it.
      if (progress_ && (i & 255) == 0) progress_(engine_.time_s(), std::max(expected_s_, 1.25 * engine_.time_s()));
      const double previous = last_.rate_rad_per_s;
      last_ = next_output();
      tail_[tail_count_++ % kTail] = last_.rate_rad_per_s;
      if (i > 0) {
        diff2_sum_ += (last_.rate_rad_per_s - previous) * (last_.rate_rad_per_s - previous);
        diff_count_ += 1.0;
      }
      d.duration_s += period;
      if (last_.resets > 0 && !d.reset) {
        d.reset = true;
        d.reset_after_s = d.duration_s - 0.5 * period;
        if (stop_at_reset) break;
      }
    }
    result.dwells.push_back(d);
    return d;
  }
  // The engine's next output sample, into the decimated trace of the report.
  OutputSample next_output() {
    const OutputSample o = engine_.next_output();
    trace_.add(o.time_s, o.rate_rad_per_s);
    return o;
  }
  DecimatedSeries finish_trace() { return trace_.finish(); }
  const OutputSample& last() const { return last_; }
  // Mean output over the last (up to) 16 samples of the last dwell.
  double tail_mean() const {
    const int m = std::min(tail_count_, kTail);
    double sum = 0.0;
    for (int i = 0; i < m; ++i) sum += tail_[i];
    return m > 0 ? sum / m : 0.0;
  }
  double time_s() const { return engine_.time_s(); }
  const DerivedQuantities& derived() const { return engine_.derived(); }
  double output_period_s() const { return engine_.derived().output_period_s; }

  // The decay time of the output after a step of size y0: chunk means of 16 output samples (they average the DAC's
  // output quantisation) until the output falls below y0 / 4, then T = -1 / slope of ln|y| against t over the chunks
  // between 0.9 y0 and y0 / 4. 0 at a reset; `limit` when it does not decay in time.
  double decay_time(double y0, double limit, bool& reset, int chunk = 16) {
    const int kChunk = chunk;
    if (engine_.time_s() + limit > kMaxGyroTime_s) {
      throw InputError("adaptive search: more than 1e7 s of gyro time without finding the loop's time constant");
    }
    const double period = output_period_s();
    double t = 0.0;
    reset = false;
    LogDecayFit fit;
    while (t < limit) {
      double sum = 0.0;
      for (int i = 0; i < kChunk; ++i) {
        last_ = next_output();
        sum += last_.rate_rad_per_s;
        if (last_.resets > 0) {
          reset = true;
          return 0.0;
        }
      }
      const double tc = t + 0.5 * kChunk * period;
      t += kChunk * period;
      const double y = std::abs(sum / kChunk);
      if (y < 0.25 * std::abs(y0)) break;
      if (y < 0.9 * std::abs(y0)) fit.add(tc, y);
    }
    if (t < limit && fit.n < 3.0) {
      // Decayed within a few chunks: too fast to time with chunks this long (-1: the caller retries with
      // single output samples); a loop faster than the output rate itself cannot be timed.
      if (kChunk > 1) return -1.0;
      throw InputError("adaptive search: the loop settles within 3 output periods (tau/k < " +
                       std::to_string(3.0 * period) + " s): raise [loop] output_rate_hz");
    }
    const double t_lock = t < limit ? fit.time_constant() : 0.0;
    return t_lock > 0.0 ? t_lock : limit;
  }
  void set_level(double input) { *level_ = input - offset_; }

  // The output's noise per sample over the dwells so far: successive differences, sigma^2 = <d^2> / 2.
  double output_noise() const { return diff_count_ > 0.0 ? std::sqrt(diff2_sum_ / (2.0 * diff_count_)) : 0.0; }

  // A square wave of the level, centre -+ a, each half held half_s, over `cycles` cycles: the mean over the half
  // cycles of the output's response u(t) = sign (y(t) - y(end of the half before)) / 2 at each sample t after the
  // switch, which a locked linear loop makes a exp(-t / T) (the ramp's move to the new fixed point). Stops with
  // reset = true when the ramp resets (a level outside the band).
  std::vector<double> square_wave_response(double center, double a, double half_s, int cycles, bool& reset) {
    const double period = output_period_s();
    const auto m = static_cast<std::size_t>(std::max(4.0, std::round(half_s / period)));
    std::vector<double> sum(m, 0.0);
    if (engine_.time_s() + 2.0 * cycles * half_s > kMaxGyroTime_s) {
      throw InputError("adaptive search: more than 1e7 s of gyro time without timing the loop");
    }
    reset = false;
    double before = last_.rate_rad_per_s;
    int halves = 0;
    for (int h = 0; h < 2 * cycles; ++h) {
      const double sign = h % 2 == 0 ? 1.0 : -1.0;
      set_level(center + sign * a);
      std::vector<double> y(m);
      for (std::size_t i = 0; i < m; ++i) {
        last_ = next_output();
        y[i] = last_.rate_rad_per_s;
        if (last_.resets > 0) reset = true;
      }
      const double length_s = static_cast<double>(m) * period;
      result.dwells.push_back({center + sign * a, engine_.time_s() - length_s, length_s, reset, 0.0, "time constant"});
      if (reset) return {};
      // The first half starts from the centre (a step of a, not 2 a): only the later halves count.
      if (h > 0) {
        for (std::size_t i = 0; i < m; ++i) sum[i] += sign * (y[i] - before) / 2.0;
        ++halves;
      }
      // The half's settled value: the mean of its last eighth (at least its last sample).
      const std::size_t n_tail = std::max<std::size_t>(1, m / 8);
      double tail = 0.0;
      for (std::size_t i = m - n_tail; i < m; ++i) tail += y[i];
      before = tail / static_cast<double>(n_tail);
    }
    for (double& x : sum) x /= std::max(halves, 1);
    return sum;
  }

  AdaptiveSearchResult result;

 private:
  auto options() {
    if constexpr (std::is_same_v<Engine, SampleEngine>) {
      SampleEngineOptions o;
      o.injected_rate = std::make_shared<HeldRate>(level_);
      return o;
    } else {
      PhaseEngineOptions o;
      o.injected_rate = std::make_shared<HeldRate>(level_);
      return o;
    }
  }
  static constexpr int kTail = 16;
  static constexpr double kMaxGyroTime_s = 1e7;
  std::shared_ptr<double> level_;
  double offset_;
  Engine engine_;
  std::function<void(double, double)> progress_;
  double expected_s_;
  OutputSample last_;
  std::array<double, kTail> tail_{};
  int tail_count_ = 0;
  double diff2_sum_ = 0.0;
  double diff_count_ = 0.0;
  EnvelopeDecimator trace_ = EnvelopeDecimator::growing(kAdaptiveTracePoints);
};

// The loop's time constant (after the dwell at the centre that starts the search): step a fifth of the range (up
// to `hi_end`) and time the output's decay to 1/e; a smaller step after a reset. Returns {time constant, the step
// that locked}.
template <class Engine>
std::pair<double, double> measure_time_constant(Search<Engine>& s, double center, double hi_end) {
  double step = 0.2 * (hi_end - center);
  double t_lock = 0.0;
  double limit = 1e4 * s.output_period_s();
  int chunk = 16;
  for (int tries = 0; tries < 8 && t_lock == 0.0; ++tries) {
    s.set_level(center + step);
    bool reset = false;
    const double t0 = s.time_s();
    const double t = s.decay_time(step, limit, reset, chunk);
    s.result.dwells.push_back({center + step, t0, s.time_s() - t0, reset, reset ? s.time_s() - t0 : 0.0, "time constant"});
    if (t < 0.0) {  // faster than the chunks: again from the centre, sample by sample
      chunk = 1;
      s.dwell(center, 50.0 * s.output_period_s(), false, "back to the centre");
    } else if (reset || t >= limit) {  // outside the band, or a band too slow to see: a smaller step, a longer wait
      step *= 0.5;
      if (!reset) limit *= 4.0;
      s.dwell(center, 3.0 * std::max(t, 50.0 * s.output_period_s()), false, "back to the centre");
    } else {
      t_lock = t;
    }
  }
  if (t_lock == 0.0) throw InputError("adaptive search: no lock found near the centre of the search range");
  return {t_lock, step};
}

// T = -1 / slope of ln u against t over the samples of the mean response u where it lies between 0.9 a and
// `floor`; 0 when fewer than 3 samples do or u does not decay.
double decay_fit(const std::vector<double>& u, double a, double floor, double period) {
  LogDecayFit fit;
  for (std::size_t i = 0; i < u.size() && u[i] >= floor; ++i) {
    if (u[i] <= 0.9 * a) fit.add((static_cast<double>(i) + 0.5) * period, u[i]);
  }
  return fit.time_constant();
}

// Under noise: the time constant from the ensemble mean of a square wave's step responses (Search::
// square_wave_response): u(t) = a exp(-t / T) + noise of sd sigma_y / sqrt(2 n - 1) per sample over n cycles, fitted
// between 0.9 a and max(a / 8, 4 sd) (decay_fit). n makes that floor at most a / 3 (n = (12 sigma_y / a)^2 / 2),
// and the half period doubles from 64 output samples until T is below a sixth of it. The gyro time is bounded by
// `budget_s` (10 linear sweeps of deadband's default, 250 tau/k each, from the closed form's T = expected_t_s, which
// also foresees the doubling's cost): a timing that would pass it is refused in one line before it runs, as is a
// noise that needs more than 4096 cycles.
template <class Engine>
std::pair<double, double> measure_time_constant_noisy(Search<Engine>& s, double center, double hi_end,
                                                      double sigma_y, double expected_t_s, double budget_s) {
  const double period = s.output_period_s();
  double a = 0.2 * (hi_end - center);
  double half_s = 64.0 * period;
  const double start_s = s.time_s();
  const auto refuse = [&](const std::string& why) {
    return InputError(fmt::format("adaptive search: the output's noise ({:.3g} deg/h per sample) hides the loop's step "
                                  "response ({}): a linear sweep (--strategy linear) reads this gyro",
                                  rad_per_s_to_deg_per_h(sigma_y), why));
  };
  for (int tries = 0; tries < 24; ++tries) {
    const double ratio = 12.0 * sigma_y / a;
    const double cycles = std::max(2.0, std::ceil(0.5 * (ratio * ratio + 1.0)));
    if (cycles > 4096.0) throw refuse(fmt::format("{:.0f} square-wave cycles would be needed", cycles));
    // The doubling's whole cost, foreseen from the closed form's T: the half period reaches 6 T, and the tries before
    // it sum to about as much again.
    double final_half_s = half_s;
    while (final_half_s < 6.0 * expected_t_s) final_half_s *= 2.0;
    const double foreseen_s = s.time_s() - start_s + 2.0 * cycles * (2.0 * final_half_s - half_s);
    if (foreseen_s > budget_s) {
      throw refuse(fmt::format("about {:.3g} s of gyro time to time it, more than {:.3g} s, 10 linear sweeps",
                               foreseen_s, budget_s));
    }
    bool reset = false;
    const std::vector<double> u = s.square_wave_response(center, a, half_s, static_cast<int>(cycles), reset);
    if (reset) {  // a level outside the band: a smaller square wave
      a *= 0.5;
      s.dwell(center, 0.5 * half_s, false, "back to the centre");
      continue;
    }
    const double floor = std::max(a / 8.0, 4.0 * sigma_y / std::sqrt(2.0 * cycles - 1.0));
    const double t = decay_fit(u, a, floor, period);
    if (t > 0.0 && t <= half_s / 6.0) return {t, a};
    if (t == 0.0 && half_s <= 64.0 * period && u.size() > 2 && u[2] < floor) {
      throw InputError("adaptive search: the loop settles within 3 output periods (tau/k < " +
                       std::to_string(3.0 * period) + " s): raise [loop] output_rate_hz");
    }
    half_s *= 2.0;
  }
  throw InputError("adaptive search: no lock found near the centre of the search range");
}

// The closed form's T = tau / k_eff, which bounds what the noisy timing may cost (4e3 s without a closed form: a
// budget of 1e7 s).
double expected_time_constant_s(const GyroConfig& c) {
  const std::optional<BandModel> band = band_model(c);
  return band ? band->time_constant_s : 4e3;
}

template <class Engine>
AdaptiveSearchResult search_edges(const GyroConfig& c, const DeadbandOptions& o) {
  const DerivedQuantities d = derive(c);
  const double offset = o.true_rate_rad_per_s + deg_per_h_to_rad_per_s(d.earth_rate_input_deg_per_h);
  // The search range in input rates; its centre is taken to lie inside the band.
  const double lo_end = std::min(o.from_rad_per_s, o.to_rad_per_s) + offset;
  const double hi_end = std::max(o.from_rad_per_s, o.to_rad_per_s) + offset;
  const double center = 0.5 * (lo_end + hi_end);
  Search<Engine> s(c, o);

  // 1. The time constant.
  // (Plain variables, not structured bindings: the lambdas below capture them, which clang 14 refuses for bindings.)
  // Under noise that the 16-sample chunks of the step timing cannot average (their sd above 5 % of the step: the
  // noise from the successive differences of the first dwell, whose smooth start adds little to them), the ensemble
  // of a square wave's responses times the loop instead.
  s.dwell(center, 50.0 * s.output_period_s(), false, "start at the centre");
  const double sigma_y = s.output_noise();
  const bool noisy = sigma_y / 4.0 > 0.05 * 0.2 * (hi_end - center);
  const std::pair<double, double> time_constant =
      noisy ? measure_time_constant_noisy(s, center, hi_end, sigma_y, expected_time_constant_s(c),
                                          10.0 * 250.0 * expected_time_constant_s(c))
            : measure_time_constant(s, center, hi_end);
  const double t_lock = time_constant.first;
  const double step = time_constant.second;
  s.result.time_constant_s = t_lock;
  // Under noise an edge moves by the locked ramp's spread: k sigma_R / K_s = sqrt(D tau k) / K_s = N / sqrt(2 T)
  // (D = K_s^2 N^2 / (2 tau^2) for an ARW N), with N = sigma_y sqrt(t_o) from the output's noise per sample.
  const double scatter = sigma_y * std::sqrt(s.output_period_s() / (2.0 * t_lock));
  s.dwell(center + step, 16.0 * s.output_period_s(), false, "read");

  // 2. Each edge, outwards from the centre (u = +1 upper, -1 lower); rates below are in u * (input - centre).
  // In signed input rates. Where the ramp is, the output tells: y = (level + b) + k R / K_s, so the ramp sits at the
  // fixed point of the level in_eff = level - y. A probe at m from there resets after T ln((m - in_eff)/(m - edge)).
  double level = center + step;
  auto effective_in = [&] { return level - s.tail_mean(); };
  auto probe_time = [&](double m, double in_eff) {
    const double ratio = std::abs(m - in_eff) / (0.01 * std::abs(m - center));
    return std::max(1.5 * t_lock, t_lock * (std::log(std::max(ratio, 1.0)) + 0.5));
  };
  // Holds m; on a reset returns the edge estimate and goes back to `inner` for one read of the output.
  auto probe = [&](double m, double inner, const char* purpose, double& estimate) {
    const double in_eff = effective_in();
    const Dwell dw = s.dwell(m, probe_time(m, in_eff), true, purpose);
    level = m;
    if (dw.reset) {
      estimate = m - (m - in_eff) * std::exp(-dw.reset_after_s / t_lock);
      s.dwell(inner, 16.0 * s.output_period_s(), false, "read after reset");
      level = inner;
    }
    return dw.reset;
  };
  auto search_edge = [&](int u, double out_end) {
    double inner = u * (level - center) > 0.0 ? level : center;  // the farthest level along u known inside
    double outer = out_end;
    double estimate = outer;
    const auto note = [&] { s.result.brackets.push_back({s.time_s(), u, inner, outer}); };
    note();
    if (!probe(outer, inner, "probe", estimate)) {
      throw InputError("adaptive search: the band reaches past the search range; widen --from/--to");
    }
    note();
    auto done = [&] { return u * (outer - inner) <= 0.04 * u * (inner - center); };
    for (int round = 0; round < 12 && !done(); ++round) {
      // Just inside the estimate: if it holds, the loop locks next to the edge and the next probe is short.
      const double m_in = center + 0.99 * (estimate - center);
      if (u * (m_in - inner) > 0.0 && u * (outer - m_in) > 0.0) {
        if (probe(m_in, inner, "probe inside", estimate)) {
          outer = m_in;
          note();
          continue;
        }
        inner = m_in;
        note();
        if (done()) break;
      }
      // 3.5 % beyond the level known inside (less than the 4 % bracket, so a reset there ends the search).
      const double m_out = center + u * std::min(1.035 * u * (inner - center), u * (outer - center));
      if (probe(m_out, inner, "probe outside", estimate)) {
        outer = m_out;
      } else {
        inner = m_out;
        estimate = center + 1.03 * (inner - center);
      }
      note();
    }
    // A dwell at m resets within its probe time unless m lies less than about 1 % of |m - centre| past the edge
    // (probe_time: T (ln(|m - in| / (1 % |m - centre|)) + 0.5)): a level that held may lie that far outside, so
    // the edge lies in [inner - delta, outer] (along u), read at its middle, sd its width / sqrt 12.
    // Under noise the ramp, locked a few of its spreads from the reset boundary, crosses it within the dwell
    // (the largest excursion over a few T is about 2 spreads): a level that reset may lie up to 2 scatter inside,
    // so the edge lies up to that beyond `outer`.
    const double delta = 0.01 * u * (inner - center);
    const double past = 2.0 * scatter;
    const double width = std::abs(outer - inner) + delta + past;
    return std::array<double, 4>{0.5 * (inner - u * delta + outer + u * past), inner, outer, width / std::sqrt(12.0)};
  };
  const auto upper = search_edge(+1, hi_end);
  const auto lower = search_edge(-1, lo_end);
  s.set_level(center);
  AdaptiveSearchResult r = s.result;
  r.output_trace = s.finish_trace();
  r.upper_rad_per_s = upper[0];
  r.upper_bracket_rad_per_s[0] = upper[1];
  r.upper_bracket_rad_per_s[1] = upper[2];
  r.lower_rad_per_s = lower[0];
  r.lower_bracket_rad_per_s[0] = lower[2];
  r.lower_bracket_rad_per_s[1] = lower[1];
  r.lower_sd_rad_per_s = std::hypot(lower[3], scatter);
  r.upper_sd_rad_per_s = std::hypot(upper[3], scatter);
  r.half_width_sd_rad_per_s = r.center_sd_rad_per_s = 0.5 * std::hypot(r.lower_sd_rad_per_s, r.upper_sd_rad_per_s);
  r.resolved = r.half_width_sd_rad_per_s <= kResolvedSdFraction * 0.5 * (r.upper_rad_per_s - r.lower_rad_per_s);

  r.gyro_time_s = s.time_s();
  return r;
}

}  // namespace

AdaptiveSearchResult run_adaptive_search(const GyroConfig& c, const DeadbandOptions& options) {
  const DeadbandOptions o = with_defaults(c, options);
  check_deadband_options(c, o);
  // The edge estimate from a reset's time and the dwell lengths are the linear model's exponential approach
  // (T = tau / k at every level); a sine or tabulated e(R) approaches its edges as a saddle-node, ever slower, so a
  // dwell of a few T reads a level past the edge as inside. Circuit crosstalk takes its linear equivalent.
  if (c.crosstalk.model == CrosstalkModel::kSine || c.crosstalk.model == CrosstalkModel::kTable) {
    throw InputError(fmt::format("--strategy adaptive: it times the linear model's exponential approach to the edges "
                                 "(e = k R); crosstalk.model = {} approaches them ever slower: use the linear sweep "
                                 "(--strategy linear)", enum_to_name(c.crosstalk.model)));
  }
  AdaptiveSearchResult r =
      o.engine == EngineKind::kSample ? search_edges<SampleEngine>(c, o) : search_edges<PhaseEngine>(c, o);
  r.engine = o.engine;
  r.k_estimate = derive(c).tau_s / r.time_constant_s;
  const double half = 0.5 * (r.upper_rad_per_s - r.lower_rad_per_s);
  r.linear_sweep_gyro_time_s = std::abs(o.to_rad_per_s - o.from_rad_per_s) / (0.02 * half / r.time_constant_s);
  return r;
}

}  // namespace foglab
