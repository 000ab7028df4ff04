#include "foglab/loop/phase_engine.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <type_traits>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/drive_block.hpp"
#include "foglab/loop/engine_kind.hpp"

namespace foglab {
namespace {

PhaseEngine::Ramp make_ramp(const GyroConfig& c) {
  switch (c.loop.ramp_reset) {
    case RampReset::kWrap: return RampAccumulator<RampReset::kWrap>({c.loop.ramp_bits});
    case RampReset::kCentered: return RampAccumulator<RampReset::kCentered>({c.loop.ramp_bits});
    case RampReset::kBipolar: break;
  }
  return RampAccumulator<RampReset::kBipolar>({c.loop.ramp_bits});
}

// Calls f with std::true_type or std::false_type: a run-time flag as a template argument, once per block.
template <class F>
void with_flag(bool flag, F&& f) {
  if (flag) f(std::true_type{});
  else f(std::false_type{});
}

template <class F>
void with_suppression(SuppressionKind kind, F&& f) {
  switch (kind) {
    case SuppressionKind::kNone: return f(std::integral_constant<SuppressionKind, SuppressionKind::kNone>{});
    case SuppressionKind::kJumps: return f(std::integral_constant<SuppressionKind, SuppressionKind::kJumps>{});
    case SuppressionKind::kZeroMean: return f(std::integral_constant<SuppressionKind, SuppressionKind::kZeroMean>{});
    case SuppressionKind::kDither: return f(std::integral_constant<SuppressionKind, SuppressionKind::kDither>{});
  }
}

SuppressionKind suppression_kind(const GyroConfig& c) {
  switch (c.suppression.method) {
    case SuppressionMethod::kNone: return SuppressionKind::kNone;
    case SuppressionMethod::kPhaseJumps: return SuppressionKind::kJumps;
    case SuppressionMethod::kZeroMean2Pi: return SuppressionKind::kZeroMean;
    case SuppressionMethod::kRandomDither: return SuppressionKind::kDither;
    case SuppressionMethod::kRandomWalkModulation: break;
  }
  throw InputError(located_message(c.source_file, c.line_of("suppression.method"), "suppression.method",
                                   "\"random-walk-modulation\" " +
                                       std::string(*suppression_unsupported(EngineKind::kPhase, c.suppression.method))));
}

// zero-mean-2pi evaluates e over (-2 pi, 2 pi), whatever the architecture: the bipolar code range.
CrosstalkCodeTable make_crosstalk_table(const GyroConfig& c, bool extend_for_injector) {
  if (c.suppression.method != SuppressionMethod::kZeroMean2Pi || c.loop.ramp_reset == RampReset::kBipolar) {
    return CrosstalkCodeTable(c, extend_for_injector);
  }
  GyroConfig bipolar = c;
  bipolar.loop.ramp_reset = RampReset::kBipolar;
  return CrosstalkCodeTable(bipolar, extend_for_injector);
}

std::int64_t jump_interval_steps(const GyroConfig& c, double tau_s) {
  if (c.suppression.method != SuppressionMethod::kPhaseJumps) return 1;
  const double j = std::round(c.suppression.jump_interval_s / tau_s);
  if (!(j >= 2.0) || j > 1e15) {
    throw InputError(located_message(c.source_file, c.line_of("suppression.jump_interval_s"), "suppression.jump_interval_s",
                                     "must be at least two transit times (" + std::to_string(2.0 * tau_s) + " s)"));
  }
  return static_cast<std::int64_t>(j);
}

}  // namespace

PhaseEngine::PhaseEngine(const GyroConfig& config, RateSourcePtr applied_rate, PhaseEngineOptions options)
    : derived_(derive(config)),
      source_(std::move(applied_rate)),
      noise_(static_cast<std::uint64_t>(config.noise.seed), /*stream_id=*/1),
      ramp_(make_ramp(config)),
      dac_({config.loop.ramp_bits}),
      integrator_({config.loop.gain}),
      crosstalk_(std::make_shared<const CrosstalkCodeTable>(make_crosstalk_table(
          config, options.injected_rate != nullptr && config.crosstalk.source == CrosstalkSource::kDrive))),
      injected_(options.injected_rate),
      injector_dac_(config.loop.ramp_bits),
      suppression_(suppression_kind(config)),
      jumper_({.interval_steps = jump_interval_steps(config, derived_.tau_s),
               .window_lo_units = config.loop.ramp_reset == RampReset::kWrap ? 0 : -kPiUnits,
               .dac_bits = config.loop.ramp_bits,
               .seed = static_cast<std::uint64_t>(config.noise.seed)}),
      zero_mean_({.dac_bits = config.loop.ramp_bits, .seed = static_cast<std::uint64_t>(config.noise.seed)}),
      dither_({.periodic = config.suppression.dither == DitherKind::kPeriodic,
               .amplitude_rad = config.suppression.dither_amplitude_rad,
               .frequency_hz = config.suppression.dither_frequency_hz,
               .tau_s = derived_.tau_s,
               .seed = static_cast<std::uint64_t>(config.noise.seed)}),
      dither_buffer_(suppression_ == SuppressionKind::kDither ? kBlock : 0),
      rate_buffer_(kBlock),
      drive_buffer_(kBlock),
      noise_buffer_(kBlock) {
  FOGLAB_CHECK(source_ != nullptr, "the phase engine needs a rate source");
  if (config.crosstalk.model == CrosstalkModel::kCircuit) {
    throw InputError(located_message(config.source_file, config.line_of("crosstalk.model"), "crosstalk.model",
                                     "\"circuit\" crosstalk emerges in the sample engine only (--engine sample)"));
  }
  const DriveInput in = drive_input(config, derived_, options.include_earth_rate);
  earth_rate_rad_per_s_ = in.earth_rate_rad_per_s;
  noise_sigma_units_ = in.noise_sigma_units;
  max_phase_rad_ = in.max_phase_rad;
  std::visit([&](auto& r) { dac_.reset(r.code()); }, ramp_);
  if (injected_) {
    const double g = (1.0 + config.injector.gain_error) * (1.0 + config.injector.adder_mismatch);
    injector_lsb_units_ = std::llrint(g * static_cast<double>(std::int64_t{1} << (kPhaseBits - config.loop.ramp_bits)));
    injector_crosstalk_q_ = std::llrint(config.injector.crosstalk_k * 0x1.0p32);
    drive_crosstalk_ = config.crosstalk.source == CrosstalkSource::kDrive;
  }
}

// The dithered step s + D must stay inside the interferometer's unambiguous (-pi, pi): |phi_s| + A < pi.
void PhaseEngine::check_dither(double max_phi_s_rad) const {
  if (suppression_ != SuppressionKind::kDither) return;
  if (!(max_phi_s_rad + dither_.params.amplitude_rad < kPi)) {
    throw InputError("suppression.dither_amplitude_rad: the dither (" + std::to_string(dither_.params.amplitude_rad) +
                     " rad) plus the input's Sagnac phase per transit time (" + std::to_string(max_phi_s_rad) +
                     " rad) must stay below pi");
  }
}

double PhaseEngine::ramp_phase_rad() const {
  return std::visit([](const auto& r) { return r.phase_rad(); }, ramp_);
}

double PhaseEngine::unwrapped_ramp_rad() const {
  const std::int64_t r = std::visit([](const auto& a) { return a.ramp; }, ramp_);
  return units_to_phase(static_cast<int128>(r) + static_cast<int128>(net_resets_) * kTwoPiUnits - suppression_units_);
}

template <bool kCrosstalk, bool kBuffered, bool kInject, SuppressionKind kS, class R>
void PhaseEngine::kernel(R& ramp_state, std::int64_t count) {
  // Local copies keep the loop state in registers.
  R ramp = ramp_state;
  DacStep dac = dac_;
  RateIntegrator integrator = integrator_;
  SigmaDeltaInjector injector = injector_;
  InjectorDac injector_dac = injector_dac_;
  const std::int64_t injector_lsb = injector_lsb_units_;
  const std::int64_t injector_xt = injector_crosstalk_q_;
  const bool drive_xt = drive_crosstalk_;
  std::int64_t injector_phase = injector_phase_units_;
  std::int64_t injected_steps = 0;
  const std::int64_t* table = kCrosstalk ? crosstalk_->units.data() + crosstalk_->offset : nullptr;
  const std::int64_t* drive = drive_buffer_.data();
  const std::int64_t base = affine_base_units_;
  const std::int64_t slope_q = affine_slope_q_;
  std::int64_t slope_acc = 0;
  // |s| <= pi = 2^47 (the rate register saturates), so a block's sum of at most 2^11 steps fits in 64 bits.
  std::int64_t sum_s = 0;
  std::int64_t resets = 0;
  std::int64_t net = 0;
  // Suppression state; each |move| is below 4 pi, so a block's sum fits in 64 bits.
  PhaseJumper jumper = jumper_;
  bool blank = blank_next_;
  ZeroMean2Pi zero_mean = zero_mean_;
  const std::int64_t* dither = dither_buffer_.data();
  std::int64_t dither_previous = dither_previous_units_;
  std::int64_t moved = 0;
  for (std::int64_t i = 0; i < count; ++i) {
    const std::int64_t code = ramp.code();
    std::int64_t d = dac.step(code);
    if constexpr (kS == SuppressionKind::kDither) d -= dither_previous;
    if constexpr (kBuffered) {
      d += drive[i];
    } else {
      d += base + (slope_acc >> 32);
      slope_acc += slope_q;
    }
    std::int64_t xt_code = code;
    if constexpr (kS == SuppressionKind::kZeroMean) xt_code = zero_mean.code(ramp.ramp);
    if constexpr (kInject) {
      const std::int64_t step = injector.step();
      injected_steps += step;
      const auto j = static_cast<std::int64_t>(injector_dac.step(step));
      const std::int64_t phase = j * injector_lsb;
      // The interferometer sees the drive difference modulo 2 pi: wrap into [-pi, pi).
      d += ((phase - injector_phase + kPiUnits) & (kTwoPiUnits - 1)) - kPiUnits;
      injector_phase = phase;
      d += static_cast<std::int64_t>((static_cast<int128>(phase) * injector_xt) >> 32);
      if (drive_xt) xt_code += j;
    }
    if constexpr (kCrosstalk) d += table[xt_code];
    if constexpr (kS == SuppressionKind::kJumps) {
      if (blank) d = 0;
      blank = false;
    }
    const std::int64_t s = integrator.step(d);
    std::int64_t ramp_step = s;
    if constexpr (kS == SuppressionKind::kDither) {
      dither_previous = dither[i];
      ramp_step += dither_previous;
      moved += dither_previous;
    }
    const std::int64_t jump = ramp.step(ramp_step);
    net += jump;
    resets += (jump != 0);
    sum_s += s;
    if constexpr (kS == SuppressionKind::kJumps) {
      if (jumper.due()) {
        const std::int64_t r0 = jumper.reload(ramp.ramp);
        moved += r0 - ramp.ramp;
        ramp.ramp = r0;
        blank = true;
      }
    }
  }
  if constexpr (kS == SuppressionKind::kJumps) {
    jumper_ = jumper;
    blank_next_ = blank;
  }
  if constexpr (kS == SuppressionKind::kZeroMean) zero_mean_ = zero_mean;
  if constexpr (kS == SuppressionKind::kDither) dither_previous_units_ = dither_previous;
  suppression_units_ += moved;
  ramp_state = ramp;
  dac_ = dac;
  integrator_ = integrator;
  if constexpr (kInject) {
    injector_ = injector;
    injector_dac_ = injector_dac;
    injector_phase_units_ = injector_phase;
    period_.injected_steps += injected_steps;
  }
  period_.sum_s += sum_s;
  period_.resets += resets;
  period_.net_resets += net;
  total_resets_ += resets;
  net_resets_ += net;
}

void PhaseEngine::run(std::int64_t steps) {
  const double ks_units = derived_.sagnac_scale_s * kUnitsPerRad;
  while (steps > 0) {
    const std::int64_t n = std::min(steps, kBlock);
    const auto un = static_cast<std::size_t>(n);
    const double dn = static_cast<double>(n);
    double rate0 = 0.0;
    double slope = 0.0;
    const bool affine = noise_sigma_units_ == 0.0 && source_->affine(time_s(), derived_.tau_s, rate0, slope);
    // The injected rate adds to the Sagnac phase the loop must cancel: its magnitude reduces the input range.
    double injected_rad_per_s = 0.0;
    if (injected_) {
      injected_->sample(time_s() + 0.5 * dn * derived_.tau_s, 0.0, std::span<double>(&injected_rad_per_s, 1));
      injector_.set_rate_word(injector_rate_word(injected_rad_per_s / derived_.lsb_rate_rad_per_s));
    }
    const double max_phase = max_phase_rad_ - std::abs(injected_rad_per_s) * derived_.sagnac_scale_s;
    const DriveInput in{derived_.tau_s, derived_.sagnac_scale_s, earth_rate_rad_per_s_, noise_sigma_units_, max_phase};
    if (affine) {
      rate0 += earth_rate_rad_per_s_;
      check_sagnac_phase(rate0 * derived_.sagnac_scale_s, max_phase, derived_.sagnac_scale_s);
      check_sagnac_phase((rate0 + slope * dn) * derived_.sagnac_scale_s, max_phase, derived_.sagnac_scale_s);
      check_dither(std::max(std::abs(rate0), std::abs(rate0 + slope * dn)) * derived_.sagnac_scale_s);
      affine_base_units_ = std::llrint(rate0 * ks_units);
      affine_slope_q_ = std::llrint(slope * ks_units * 0x1.0p32);
      period_.sum_input_rad_per_s += dn * rate0 + slope * 0.5 * dn * (dn - 1.0);
    } else {
      period_.sum_input_rad_per_s +=
          fill_drive_block(*source_, in, time_s(), noise_, std::span<double>(rate_buffer_.data(), un),
                           std::span<double>(noise_buffer_.data(), un), std::span<std::int64_t>(drive_buffer_.data(), un));
      if (suppression_ == SuppressionKind::kDither) {
        double max_abs = 0.0;
        for (std::size_t i = 0; i < un; ++i) max_abs = std::max(max_abs, std::abs(rate_buffer_[i]));
        check_dither(max_abs * derived_.sagnac_scale_s);
      }
    }
    if (suppression_ == SuppressionKind::kDither) {
      dither_.fill(step_, std::span<std::int64_t>(dither_buffer_.data(), un));
    }
    std::visit(
        [&](auto& r) {
          with_flag(crosstalk_->active, [&](auto xt) {
            with_flag(!affine, [&](auto buffered) {
              with_flag(injected_ != nullptr, [&](auto inj) {
                with_suppression(suppression_, [&](auto sup) { kernel<xt(), buffered(), inj(), sup()>(r, n); });
              });
            });
          });
        },
        ramp_);
    period_.steps += n;
    step_ += n;
    steps -= n;
  }
}

void PhaseEngine::advance(std::int64_t steps) {
  if (steps < 0) throw InputError("advance: negative step count");
  run(steps);
}

OutputSample PhaseEngine::next_output() {
  run(period_.remaining(derived_.steps_per_output));
  return period_.take(step_, derived_, ramp_phase_rad());
}

}  // namespace foglab
