#include "foglab/procedures/suppression_evaluation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "foglab/analysis/allan_deviation.hpp"
#include "foglab/analysis/integrated_angle.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/loop/ramp.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "foglab/procedures/deadband_plan.hpp"

namespace foglab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct LevelRun {
  double output_rad_per_s = 0.0;
  std::vector<double> response;  // output samples during the settle time (when asked)
  std::vector<double> dwell;     // output samples during the dwell (when asked)
  double gyro_time_s = 0.0;
};

// The mean output over `steps` from now, in rad/s: between the first and the last reset in the window when it holds
// at least two (whole reset cycles make the mean of a sawtooth exact to a chunk), else over the whole window.
// Output samples are kept when `samples` is given.
template <class Engine>
double window_mean(Engine& e, std::int64_t steps, std::vector<double>* samples) {
  constexpr std::int64_t kChunk = 256;
  const double u0 = e.unwrapped_ramp_rad();
  const std::int64_t n0 = e.steps();
  double first_u = 0.0;
  double last_u = 0.0;
  std::int64_t first_n = -1;
  std::int64_t last_n = -1;
  std::int64_t resets = e.total_resets();
  while (e.steps() - n0 < steps) {
    if (samples != nullptr) {
      samples->push_back(e.next_output().rate_rad_per_s);
    } else {
      e.advance(std::min(kChunk, steps - (e.steps() - n0)));
    }
    if (e.total_resets() != resets) {
      resets = e.total_resets();
      last_u = e.unwrapped_ramp_rad();
      last_n = e.steps();
      if (first_n < 0) {
        first_u = last_u;
        first_n = last_n;
      }
    }
  }
  const double ks = e.derived().sagnac_scale_s;
  if (samples == nullptr && first_n >= 0 && last_n > first_n) {
    return -(last_u - first_u) / (static_cast<double>(last_n - first_n) * ks);
  }
  return -(e.unwrapped_ramp_rad() - u0) / (static_cast<double>(e.steps() - n0) * ks);
}

template <class Engine, class Options>
LevelRun run_level(const GyroConfig& config, double level_rad_per_s, double earth_rad_per_s, std::int64_t settle,
                   std::int64_t dwell, bool keep_response, bool keep_dwell) {
  Options opt;
  opt.injected_rate = std::make_shared<ConstantRate>(level_rad_per_s - earth_rad_per_s);
  Engine e(config, std::make_shared<ConstantRate>(0.0), opt);
  LevelRun run;
  if (keep_response) {
    while (e.steps() < settle) run.response.push_back(e.next_output().rate_rad_per_s);
  } else {
    e.advance(settle);
  }
  run.output_rad_per_s = window_mean(e, dwell, keep_dwell ? &run.dwell : nullptr);
  run.gyro_time_s = e.time_s();
  return run;
}

double adev_at_1s(const std::vector<double>& rates, double tau0_s) {
  const auto m = static_cast<std::int64_t>(std::llround(1.0 / tau0_s));
  if (m < 1 || static_cast<std::int64_t>(rates.size()) < 4 * m) {
    throw InputError("suppression: the noise record is too short for the Allan deviation at 1 s");
  }
  IntegratedAngle angle;
  angle.reserve(rates.size());
  for (double r : rates) angle.add(r);
  const std::array<std::int64_t, 1> sizes{m};
  return allan_deviation(angle.angle(), tau0_s, sizes, AllanKind::kOverlapping, 0.683, 1).front().deviation;
}

}  // namespace

SuppressionDesign suppression_design(const GyroConfig& config, EngineKind engine) {
  std::optional<PhaseInterval> phase = lock_interval_phase(config);
  if (!phase && engine == EngineKind::kSample && config.crosstalk.model == CrosstalkModel::kCircuit) {
    GyroConfig plain = config;
    plain.suppression.method = SuppressionMethod::kNone;
    phase = characterize(plain, EngineKind::kSample, {}).predicted_phase;
  }
  if (!phase || !(phase->upper_rad > phase->lower_rad)) {
    throw InputError(located_message(config.source_file, config.line_of("crosstalk.model"), "crosstalk.model",
                                     "the gyro has no dead band: nothing for a suppression method to remove"));
  }
  const BandModel band = band_model_from_phase(config, *phase);
  SuppressionDesign d;
  d.centre_rad_per_s = band.center_rad_per_s;
  d.half_width_rad_per_s = band.half_width_rad_per_s;
  d.time_constant_s = band.time_constant_s;
  return d;
}

namespace {

void check_eval_options(const SuppressionEvalOptions& o) {
  if (o.inner_fractions.empty()) throw InputError("suppression: at least one in-band level is needed");
  for (double f : o.inner_fractions) {
    if (!(std::abs(f) < 1.0) || f == 0.0) throw InputError("suppression: in-band levels need 0 < |f| < 1");
  }
  for (double f : o.outer_fractions) {
    if (!(std::abs(f) > 1.0) || std::abs(f) > 1e4) throw InputError("suppression: outer levels need 1 < |f| <= 1e4");
  }
  if (!(o.response_rate_hz > 0.0)) throw InputError("suppression: the response rate must be positive");
}

// The settling time of the response at the in-band level `run` (input step `step` = f h from the centre, final
// gain `gain`): when the group-mean response first comes within 1/e of the first group's distance to the gain.
double settling_time_s(const LevelRun& run, const LevelRun& centre, double gain, double step,
                       const DerivedQuantities& der) {
  // Mean over groups of g output samples spanning at least 50 injector steps (one LSB every
  // tau Omega_LSB / |f h|), so that the staircase's lumps do not pass for the response.
  const double group_s = std::max(der.output_period_s, 50.0 * der.tau_s * der.lsb_rate_rad_per_s / std::abs(step));
  const auto g = static_cast<std::size_t>(std::ceil(group_s / der.output_period_s - 1e-9));
  const std::size_t n = std::min(run.response.size(), centre.response.size()) / g;
  auto response = [&](std::size_t i) {
    double sum = 0.0;
    for (std::size_t q = i * g; q < (i + 1) * g; ++q) sum += run.response[q] - centre.response[q];
    return sum / static_cast<double>(g) / step;
  };
  const double first = response(0);
  const double limit = std::abs(first - gain) / std::exp(1.0);
  // The groups' scatter over the second half of the settling record: a first group within 3 of it of the
  // final value has settled already (a crossing found in the scatter would time the noise).
  double sum = 0.0;
  double sum2 = 0.0;
  for (std::size_t q = n / 2; q < n; ++q) {
    sum += response(q);
    sum2 += response(q) * response(q);
  }
  const double half = static_cast<double>(n - n / 2);
  const double scatter = n >= 4 ? std::sqrt(std::max(sum2 / half - (sum / half) * (sum / half), 0.0)) : 0.0;
  std::size_t i = 0;
  if (std::abs(first - gain) > 3.0 * scatter) {
    while (i + 1 < n && std::abs(response(i) - gain) > limit) ++i;
  }
  return (static_cast<double>(i) + 0.5) * static_cast<double>(g) * der.output_period_s;
}

// The closed forms of the linear model, where they exist (NaN elsewhere): the in-band gain and the added ARW of
// phase jumps (x = k T_j / tau: gain (1 - e^-x) / x), of the zero-mean 2 pi modulation (gain 1) and of none (gain 0).
void linear_theory(const GyroConfig& config, const DerivedQuantities& der, SuppressionCost& cost) {
  cost.gain_theory = kNaN;
  cost.arw_theory_rad_per_sqrt_s = kNaN;
  if (config.crosstalk.model == CrosstalkModel::kLinear) {
    const double k = config.crosstalk.k;
    if (config.suppression.method == SuppressionMethod::kPhaseJumps) {
      const double jump_s = std::round(config.suppression.jump_interval_s / der.tau_s) * der.tau_s;
      const double x = k * jump_s / der.tau_s;
      cost.gain_theory = -std::expm1(-x) / x;
      cost.arw_theory_rad_per_sqrt_s =
          kTwoPi / std::sqrt(12.0) * -std::expm1(-x) * der.tau_s / der.sagnac_scale_s / std::sqrt(jump_s);
    } else if (config.suppression.method == SuppressionMethod::kZeroMean2Pi) {
      cost.gain_theory = 1.0;
      cost.arw_theory_rad_per_sqrt_s = kTwoPi * k * std::sqrt(1.0 / 6.0) * std::sqrt(der.tau_s) / der.sagnac_scale_s;
    } else if (config.suppression.method == SuppressionMethod::kNone) {
      cost.gain_theory = 0.0;
      cost.arw_theory_rad_per_sqrt_s = 0.0;
    }
  }
}

}  // namespace

SuppressionCost evaluate_suppression(const GyroConfig& config_in, const SuppressionEvalOptions& o) {
  check_eval_options(o);
  const SuppressionDesign design = suppression_design(config_in, o.engine);
  const bool sample = o.engine == EngineKind::kSample;
  auto level = [&](const GyroConfig& cfg, double rate, double earth_rate, std::int64_t settle_steps,
                   std::int64_t dwell_steps, bool keep_response, bool keep_dwell) {
    return sample ? run_level<SampleEngine, SampleEngineOptions>(cfg, rate, earth_rate, settle_steps, dwell_steps,
                                                                 keep_response, keep_dwell)
                  : run_level<PhaseEngine, PhaseEngineOptions>(cfg, rate, earth_rate, settle_steps, dwell_steps,
                                                               keep_response, keep_dwell);
  };
  GyroConfig config = config_in;
  config.loop.output_rate_hz = o.response_rate_hz;
  const DerivedQuantities der = derive(config);
  const double settle_s = o.settle_s > 0.0 ? o.settle_s : 5.0 * design.time_constant_s;
  const double dwell_s = o.dwell_s > 0.0 ? o.dwell_s : 5.0 * design.time_constant_s;
  // Whole output periods, so that every level's dwell starts on the same step (common random numbers).
  const std::int64_t settle =
      static_cast<std::int64_t>(std::ceil(settle_s / der.output_period_s)) * der.steps_per_output;
  const auto dwell = static_cast<std::int64_t>(std::ceil(dwell_s / der.tau_s));
  const auto noise_dwell =
      std::max(dwell, static_cast<std::int64_t>(std::ceil(o.noise_duration_s / der.tau_s)));
  const double earth = der.earth_rate_input_rad_per_s;
  const double c = design.centre_rad_per_s;
  const double h = design.half_width_rad_per_s;

  SuppressionCost cost;
  cost.params = config.suppression;
  cost.centre_input_rad_per_s = c;
  const LevelRun centre = level(config, c, earth, settle, dwell, true, false);
  cost.centre_output_rad_per_s = centre.output_rad_per_s;
  cost.gyro_time_s += centre.gyro_time_s;

  auto reading = [&](double f, const LevelRun& run) {
    LevelReading r;
    r.fraction = f;
    r.input_rad_per_s = c + f * h;
    r.output_rad_per_s = run.output_rad_per_s;
    r.gain = (run.output_rad_per_s - centre.output_rad_per_s) / (f * h);
    return r;
  };
  bool response_done = false;
  for (double f : o.inner_fractions) {
    const bool keep = !response_done && f == *std::max_element(o.inner_fractions.begin(), o.inner_fractions.end());
    const LevelRun run = level(config, c + f * h, earth, settle, keep ? noise_dwell : dwell, keep, keep);
    cost.gyro_time_s += run.gyro_time_s;
    const LevelReading r = reading(f, run);
    cost.inner.push_back(r);
    cost.residual_half_width_rad_per_s = std::max(cost.residual_half_width_rad_per_s, h * std::abs(1.0 - r.gain));
    if (keep) {
      response_done = true;
      cost.adev_1s_rad_per_s = adev_at_1s(run.dwell, der.output_period_s);
      cost.arw_rad_per_sqrt_s = cost.adev_1s_rad_per_s;  // x sqrt(1 s)
      cost.settling_time_s = settling_time_s(run, centre, r.gain, f * h, der);
    }
  }
  for (double f : o.outer_fractions) {
    const LevelRun run = level(config, c + f * h, earth, settle, dwell, false, false);
    cost.gyro_time_s += run.gyro_time_s;
    cost.outer.push_back(reading(f, run));
  }

  linear_theory(config, der, cost);
  return cost;
}

}  // namespace foglab
