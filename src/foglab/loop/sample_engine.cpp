#include "foglab/loop/sample_engine.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/engine_kind.hpp"
#include "foglab/plant/detector_noise.hpp"

namespace foglab {
namespace {

SampleEngine::Modulator make_modulator(const GyroConfig& c) {
  const int n = c.loop.ramp_bits;
  switch (effective_modulation(c.sample.modulation, c.suppression.method)) {
    case Modulation::kSquare: return SquareModulation({n});
    case Modulation::kFourState: return FourStateModulation({n});
    case Modulation::kRandomWalk: break;
  }
  return RandomWalkModulation({n, static_cast<std::uint64_t>(c.noise.seed)});
}

template <class R>
struct Architecture;
template <RampReset A>
struct Architecture<RampAccumulator<A>> {
  static constexpr RampReset value = A;
};

// dac_wrap = "total": ramp plus modulation code wrapped into the architecture's code range.
template <RampReset A>
std::int64_t wrap_total_code(std::int64_t x, int n) {
  const std::int64_t count = std::int64_t{1} << n;
  if constexpr (A == RampReset::kWrap) {
    return x & (count - 1);
  } else if constexpr (A == RampReset::kCentered) {
    return ((x + count / 2) & (count - 1)) - count / 2;
  } else {
    return x - count * (static_cast<std::int64_t>(x >= count) - static_cast<std::int64_t>(x < -count));
  }
}

int segment_length(const GyroConfig& c) {
  const bool four_state = effective_modulation(c.sample.modulation, c.suppression.method) == Modulation::kFourState;
  return four_state ? c.sample.samples_per_tau / 2 : c.sample.samples_per_tau;
}

void check_sample_config(const GyroConfig& c) {
  const auto& s = c.sample;
  const std::string& f = c.source_file;
  const SuppressionMethod m = c.suppression.method;
  if (const auto why = suppression_unsupported(EngineKind::kSample, m)) {
    throw InputError(located_message(f, c.line_of("suppression.method"), "suppression.method",
                                     "\"" + std::string(enum_to_name(m)) + "\" " + std::string(*why)));
  }
  if (effective_modulation(s.modulation, m) == Modulation::kFourState && s.samples_per_tau % 2 != 0) {
    throw InputError(located_message(f, c.line_of("sample.samples_per_tau"), "sample.samples_per_tau", "four-state modulation needs an even count"));
  }
  if (s.skip_samples >= segment_length(c)) {
    throw InputError(located_message(f, c.line_of("sample.skip_samples"), "sample.skip_samples", "must be less than the samples of a segment"));
  }
  if (s.bias_level_v >= s.adc_full_scale_v) {
    throw InputError(located_message(f, c.line_of("sample.bias_level_v"), "sample.bias_level_v", "the bias level must lie inside the ADC range"));
  }
}

}  // namespace

SampleEngine::SampleEngine(const GyroConfig& config, RateSourcePtr applied_rate, SampleEngineOptions options)
    : derived_(derive(config)),
      source_(std::move(applied_rate)),
      samples_per_tau_((check_sample_config(config), config.sample.samples_per_tau)),
      skip_(config.sample.skip_samples),
      total_wrap_(config.sample.dac_wrap == DacWrap::kTotal),
      gain_loop_on_(config.sample.gain_loop),
      crosstalk_from_drive_(config.crosstalk.source == CrosstalkSource::kDrive),
      rad_per_v_(kPi / config.sample.v_pi_v),
      noise_(static_cast<std::uint64_t>(config.noise.seed), /*stream_id=*/2),
      ramp_(make_ramp_accumulator(config.loop.ramp_reset, config.loop.ramp_bits)),
      modulation_(make_modulator(config)),
      dac_({.ramp_bits = config.loop.ramp_bits,
            .bits = config.loop.ramp_bits + 2,
            .v_pi_v = config.sample.v_pi_v,
            .gain_error = config.sample.dac_gain_error,
            .sample_period_s = derived_.tau_s / config.sample.samples_per_tau,
            .settling_time_constant_s = config.sample.dac_settling_time_constant_s,
            .glitch_v_s = config.sample.dac_glitch_v_s}),
      interferometer_({config.sample.samples_per_tau, config.sample.bias_level_v}),
      front_end_({.sample_rate_hz = config.sample.samples_per_tau / derived_.tau_s,
                  .lowpass_hz = config.sample.front_end_lowpass_hz,
                  .highpass_hz = config.sample.front_end_highpass_hz,
                  .mid_scale_v = 0.5 * config.sample.adc_full_scale_v,
                  .bias_level_v = config.sample.bias_level_v}),
      crosstalk_({.beta_per_v = config.crosstalk.model == CrosstalkModel::kCircuit ? config.crosstalk.beta_per_v : 0.0,
                  .gamma = config.crosstalk.model == CrosstalkModel::kCircuit ? config.crosstalk.gamma : 0.0,
                  .sample_period_s = derived_.tau_s / config.sample.samples_per_tau,
                  .coupling_time_constant_s = config.crosstalk.coupling_time_constant_s}),
      adc_({config.sample.adc_bits, config.sample.adc_full_scale_v}),
      pair_demodulator_({adc_.lsb_v, config.sample.bias_level_v, segment_length(config) - config.sample.skip_samples}),
      four_state_demodulator_(
          {adc_.lsb_v, config.sample.bias_level_v, segment_length(config) - config.sample.skip_samples}),
      gain_loop_({.gain_per_reset = config.sample.gain_loop_gain_per_reset,
                  .gain_per_tau = std::min(1.0, derived_.tau_s / config.sample.gain_loop_time_constant_s)}),
      first_loop_({config.loop.gain, config.sample.proportional_gain}),
      dac_step_({config.loop.ramp_bits}),
      phase_crosstalk_(std::make_shared<const CrosstalkCodeTable>(config)),
      injected_(options.injected_rate),
      injector_({.dac_bits = config.loop.ramp_bits,
                 .offset_binary = config.injector.dac_range == InjectorDacRange::kOffsetBinary}) {
  FOGLAB_CHECK(source_ != nullptr, "the sample engine needs a rate source");
  injector_gain_ = (1.0 + config.injector.gain_error) * (1.0 + config.injector.adder_mismatch);
  injector_tracks_vpi_ = config.injector.track_vpi;
  injector_untracked_v_ = dac_.v_lsb * (1.0 + config.sample.dac_gain_error) * injector_gain_;
  if (options.include_earth_rate) {
    earth_rate_rad_per_s_ = derived_.earth_rate_input_rad_per_s;
  }
  const int length = segment_length(config);
  duty_ = static_cast<double>(length - skip_) / length;
  noise_sigma_v_ = adc_noise_sigma_v(config, derived_, duty_);
  block_taus_ = std::max<std::int64_t>(1, 4096 / samples_per_tau_);
  rate_buffer_.assign(static_cast<std::size_t>(block_taus_), 0.0);
  if (noise_sigma_v_ > 0.0) noise_buffer_.assign(static_cast<std::size_t>(block_taus_ * samples_per_tau_), 0.0);
  // Warm-up: two slots with the ramp at 0 and the loops held fill the delay line and the demodulator with the
  // modulation, so slot 0 sees the steady bias instead of an empty fibre. The clock then starts at 0.
  run(2, true);
  step_ = 0;
}

double SampleEngine::ramp_phase_rad() const {
  return std::visit([](const auto& r) { return r.phase_rad(); }, ramp_);
}

double SampleEngine::unwrapped_ramp_rad() const {
  const std::int64_t r = std::visit([](const auto& a) { return a.ramp; }, ramp_);
  return units_to_phase(static_cast<int128>(r) + static_cast<int128>(net_resets_) * kTwoPiUnits);
}

// One segment of constant DAC code: `length` ADC samples, the sum of the codes after the first skip_.
std::int64_t SampleEngine::segment(int length, double sagnac_rad, const double* noise) {
  const bool front = front_end_.active();
  const bool xt = crosstalk_.active();
  const bool from_drive = crosstalk_from_drive_;
  std::int64_t sum = 0;
  for (int k = 0; k < length; ++k) {
    const double v_fb = dac_.step();
    const double v_drive = adder_.step(v_fb, injected_v_);
    double u = interferometer_.step(rad_per_v_ * v_drive, sagnac_rad);
    if (front) u = front_end_.step(u);
    if (xt) u += crosstalk_.step(from_drive ? v_drive : v_fb);
    if (noise != nullptr) u += noise[k];
    const std::int32_t code = adc_.step(u);
    if (k >= skip_) sum += code;
  }
  return sum;
}

template <class R, class M>
void SampleEngine::kernel(R& ramp, M& modulation, std::int64_t count, bool open) {
  constexpr bool kFourState = std::is_same_v<M, FourStateModulation>;
  constexpr RampReset kArch = Architecture<R>::value;
  const int n_bits = ramp.params.dac_bits;
  const std::int64_t lsb_units = std::int64_t{1} << (kPhaseBits - n_bits);
  const std::int64_t* table = phase_crosstalk_->active ? phase_crosstalk_->units.data() + phase_crosstalk_->offset
                                                       : nullptr;
  const int length = kFourState ? samples_per_tau_ / 2 : samples_per_tau_;
  const double* noise = noise_buffer_.empty() ? nullptr : noise_buffer_.data();
  for (std::int64_t i = 0; i < count; ++i) {
    const double sagnac = rate_buffer_[static_cast<std::size_t>(i)];
    if (injected_ && !open) {  // the injector steps once per tau, synchronous with the slot
      const InjectorPath::Advance a = injector_.advance();
      period_.injected_steps += a.step_lsb;
      const auto j = static_cast<double>(a.code - injector_.code_offset);  // the DAC's output level v_n
      injected_v_ = j * (injector_tracks_vpi_ ? dac_.volts_per_code * injector_gain_ : injector_untracked_v_);
    }
    const ModulationSlot m = modulation.step();
    const std::int64_t ramp_code = ramp.code();
    // J_n: the 2 pi jumps of the DAC code against the step the interferometer should see (ramp reset, modulation
    // wrap, total-code wrap); each shows as 2 pi eps J_n when the DAC's 2 pi is off by eps.
    int wraps = static_cast<int>(((ramp_code - dac_step_.previous_code) * lsb_units - dac_step_.step(ramp_code)) >>
                                 kPhaseBits) + m.wraps;
    std::int64_t sums[2] = {0, 0};
    for (int k = 0; k < (kFourState ? 2 : 1); ++k) {
      const std::int64_t ideal = ramp_code + m.code[static_cast<std::size_t>(k)];
      const std::int64_t code = total_wrap_ ? wrap_total_code<kArch>(ideal, n_bits) : ideal;
      const std::int64_t total_wraps = (code - ideal) >> n_bits;
      wraps += static_cast<int>(total_wraps - previous_total_wraps_);
      previous_total_wraps_ = total_wraps;
      dac_.set_code(code);
      sums[k] = segment(length, sagnac, noise);
      if (noise != nullptr) noise += length;
    }
    std::int64_t d = 0;
    std::int64_t g = 0;
    if constexpr (kFourState) {
      const FourStateDemodulator::Output o = four_state_demodulator_.step(sums[0], sums[1], m.state[0]);
      d = o.rate_units;
      g = o.gain_units;
    } else {
      d = pair_demodulator_.step(sums[0], m.rate_ref[0]);
    }
    if (table != nullptr) d += table[ramp_code];
    // A demodulated error that holds a slot with a 2 pi jump (w != 0) is a gain-loop sample. The first loop holds
    // for the jumps of the ramp (resets, total-code wraps), which are rare; not for the random-walk modulation's own
    // wraps, which are a quarter of its slots and carry the opposite sign of the drive's V_R Delta V_m product: their
    // rate information is what cancels the crosstalk's level-dependent error on average (PHYSICS.md section 9), and
    // the 2 pi eps they carry has zero mean (wraps up and down are equally likely) while the gain loop trims eps.
    const int w = wraps + previous_wraps_;
    const int hold = w - (m.wraps + previous_modulation_wraps_);
    previous_wraps_ = wraps;
    previous_modulation_wraps_ = m.wraps;
    if (open) {
      open_sum_error_ += d;
      open_sum_gain_ += g;
      continue;
    }
    if (gain_loop_on_) {
      if constexpr (kFourState) {
        gain_loop_.step_continuous(g);
      } else if (w != 0) {
        gain_loop_.step_reset_slot(d, w);
      }
      dac_.set_trim(gain_loop_.trim());
    }
    const std::int64_t s = first_loop_.step(hold != 0 ? 0 : d);
    const std::int64_t jump = ramp.step(s);
    const LoopUpdate u{s, jump, ramp.period(jump)};
    period_.add(u);
    total_resets_ += (u.period != 0);
    total_wraps_ += (u.jump != 0);
    net_resets_ += u.jump;
  }
}

void SampleEngine::run(std::int64_t steps, bool open) {
  const double ks = derived_.sagnac_scale_s;
  while (steps > 0) {
    const std::int64_t n = std::min(steps, block_taus_);
    const auto un = static_cast<std::size_t>(n);
    std::span<double> rates(rate_buffer_.data(), un);
    source_->sample(time_s(), derived_.tau_s, rates);
    double input_sum = 0.0;
    for (double& x : rates) {
      const double omega = x + earth_rate_rad_per_s_;
      input_sum += omega;
      x = omega * ks;  // Sagnac phase of the slot
    }
    if (!noise_buffer_.empty()) {
      noise_.fill(std::span<double>(noise_buffer_.data(), un * static_cast<std::size_t>(samples_per_tau_)),
                  noise_sigma_v_);
    }
    if (injected_ && !open) {
      injector_.set_rate(*injected_, time_s() + 0.5 * static_cast<double>(n) * derived_.tau_s,
                         derived_.lsb_rate_rad_per_s);
    }
    std::visit([&](auto& r, auto& m) { kernel(r, m, n, open); }, ramp_, modulation_);
    if (!open) {
      period_.sum_input_rad_per_s += input_sum;
      period_.steps += n;
    }
    step_ += n;
    steps -= n;
  }
}

void SampleEngine::advance(std::int64_t steps) {
  if (steps < 0) throw InputError("advance: negative step count");
  run(steps, false);
}

OutputSample SampleEngine::next_output() {
  run(period_.remaining(derived_.steps_per_output), false);
  return period_.take(step_, derived_, ramp_phase_rad());
}

OpenLoopResult SampleEngine::open_loop(double ramp_phase_rad, std::int64_t settle_taus, std::int64_t taus) {
  if (settle_taus < 0 || taus < 1) throw InputError("open loop: needs settle_taus >= 0 and taus >= 1");
  const std::int64_t saved = std::visit([](const auto& r) { return r.ramp; }, ramp_);
  std::visit([&](auto& r) { r.ramp = phase_to_units(ramp_phase_rad); }, ramp_);
  run(settle_taus, true);
  open_sum_error_ = 0;
  open_sum_gain_ = 0;
  run(taus, true);
  std::visit([&](auto& r) {
    r.ramp = saved;
    dac_step_.reset(r.code());
  }, ramp_);
  previous_wraps_ = 0;
  previous_modulation_wraps_ = 0;
  const double n = static_cast<double>(taus);
  return {units_to_phase(open_sum_error_) / n, units_to_phase(open_sum_gain_) / n};
}

}  // namespace foglab
