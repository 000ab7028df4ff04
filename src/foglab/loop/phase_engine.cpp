#include "foglab/loop/phase_engine.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <type_traits>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/drive_block.hpp"
#include "foglab/loop/engine_kind.hpp"

namespace foglab {
namespace {

// Calls f with std::true_type or std::false_type: a run-time flag as a template argument, once per block.
template <class F>
void with_flag(bool flag, F&& f) {
  if (flag) f(std::true_type{});
  else f(std::false_type{});
}

// Calls f with the policy type of the suppression kind (as a value), once per block.
template <class F>
void with_suppression(SuppressionKind kind, F&& f) {
  switch (kind) {
    case SuppressionKind::kNone: return f(std::type_identity<Suppression<SuppressionKind::kNone>>{});
    case SuppressionKind::kJumps: return f(std::type_identity<Suppression<SuppressionKind::kJumps>>{});
    case SuppressionKind::kZeroMean: return f(std::type_identity<Suppression<SuppressionKind::kZeroMean>>{});
    case SuppressionKind::kDither: return f(std::type_identity<Suppression<SuppressionKind::kDither>>{});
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
      loop_(make_phase_loop(config)),
      crosstalk_(std::make_shared<const CrosstalkCodeTable>(make_crosstalk_table(
          config, options.injected_rate != nullptr && config.crosstalk.source == CrosstalkSource::kDrive))),
      injected_(options.injected_rate),
      injector_({.dac_bits = config.loop.ramp_bits,
                 .gain = (1.0 + config.injector.gain_error) * (1.0 + config.injector.adder_mismatch),
                 .crosstalk_k = config.injector.crosstalk_k,
                 .offset_binary = config.injector.dac_range == InjectorDacRange::kOffsetBinary}),
      drive_crosstalk_(injected_ != nullptr && config.crosstalk.source == CrosstalkSource::kDrive),
      suppression_{
          .kind = suppression_kind(config),
          .jumper = PhaseJumper({.interval_steps = jump_interval_steps(config, derived_.tau_s),
                                 .window_lo_units = config.loop.ramp_reset == RampReset::kWrap ? 0 : -kPiUnits,
                                 .dac_bits = config.loop.ramp_bits,
                                 .seed = static_cast<std::uint64_t>(config.noise.seed)}),
          .blank_next = false,
          .zero_mean = ZeroMean2Pi({.dac_bits = config.loop.ramp_bits,
                                    .seed = static_cast<std::uint64_t>(config.noise.seed)}),
          .dither = DitherSource({.periodic = config.suppression.dither == DitherKind::kPeriodic,
                                  .amplitude_rad = config.suppression.dither_amplitude_rad,
                                  .frequency_hz = config.suppression.dither_frequency_hz,
                                  .tau_s = derived_.tau_s,
                                  .seed = static_cast<std::uint64_t>(config.noise.seed)}),
          .dither_previous_units = 0,
          .dither_units = std::vector<std::int64_t>(
              config.suppression.method == SuppressionMethod::kRandomDither ? kBlock : 0),
          .moved_units = 0},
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
}

// The dithered step s + D must stay inside the interferometer's unambiguous (-pi, pi): |phi_s| + A < pi.
void PhaseEngine::check_dither(double max_phi_s_rad) const {
  if (suppression_.kind != SuppressionKind::kDither) return;
  const double amplitude_rad = suppression_.dither.params.amplitude_rad;
  if (!(max_phi_s_rad + amplitude_rad < kPi)) {
    throw InputError("suppression.dither_amplitude_rad: the dither (" + std::to_string(amplitude_rad) +
                     " rad) plus the input's Sagnac phase per transit time (" + std::to_string(max_phi_s_rad) +
                     " rad) must stay below pi");
  }
}

double PhaseEngine::ramp_phase_rad() const {
  return std::visit([](const auto& l) { return l.ramp.phase_rad(); }, loop_);
}

double PhaseEngine::rate_register_rad() const {
  return std::visit([](const auto& l) { return units_to_phase(l.integrator.rate); }, loop_);
}

double PhaseEngine::unwrapped_ramp_rad() const {
  const std::int64_t r = std::visit([](const auto& l) { return l.ramp.ramp; }, loop_);
  return units_to_phase(static_cast<int128>(r) + static_cast<int128>(net_resets_) * kTwoPiUnits -
                        suppression_.moved_units);
}

// The order of one step: the DAC step at c_n, the drive, the injector's path, the crosstalk at the policy's code,
// the policy's error, the loop update with the policy's move, the policy's reload.
template <bool kCrosstalk, bool kInject, class Drive, class Suppress, class Loop>
void PhaseEngine::kernel(Loop& loop_state, Drive drive, std::int64_t count) noexcept {
  // Local copies keep the loop state in registers.
  Loop loop = loop_state;
  InjectorPath injector = injector_;
  Suppress suppress(suppression_);
  const bool drive_xt = drive_crosstalk_;
  std::int64_t injected_steps = 0;
  const std::int64_t* table = kCrosstalk ? crosstalk_->units.data() + crosstalk_->offset : nullptr;
  LoopTally tally;
  for (std::int64_t i = 0; i < count; ++i) {
    const std::int64_t code = loop.code();
    std::int64_t d = loop.dac_step(code) + drive.next(i);
    std::int64_t xt_code = suppress.xt_code(code, loop.ramp.ramp);
    if constexpr (kInject) {
      const InjectorPath::Step st = injector.step();
      injected_steps += st.step_lsb;
      d += st.error_units;
      if (drive_xt) xt_code += st.level;
    }
    if constexpr (kCrosstalk) d += table[xt_code];
    d = suppress.error(d);
    const std::int64_t move = suppress.move(i);
    tally.add(loop.update(d, move));
    loop.ramp.ramp = suppress.after_step(loop.ramp.ramp);
  }
  suppress.store(suppression_);
  loop_state = loop;
  if constexpr (kInject) {
    injector_ = injector;
    period_.injected_steps += injected_steps;
  }
  period_.add(tally);
  total_resets_ += tally.resets;
  total_wraps_ += tally.wraps;
  net_resets_ += tally.net_resets;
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
    const double injected_rad_per_s =
        injected_ ? injector_.set_rate(*injected_, time_s() + 0.5 * dn * derived_.tau_s, derived_.lsb_rate_rad_per_s)
                  : 0.0;
    const double max_phase = max_phase_rad_ - std::abs(injected_rad_per_s) * derived_.sagnac_scale_s;
    const DriveInput in{derived_.tau_s, derived_.sagnac_scale_s, earth_rate_rad_per_s_, noise_sigma_units_, max_phase};
    std::optional<AffineDrive> affine_drive;
    if (affine) {
      rate0 += earth_rate_rad_per_s_;
      check_sagnac_phase(rate0 * derived_.sagnac_scale_s, max_phase, derived_.sagnac_scale_s);
      check_sagnac_phase((rate0 + slope * dn) * derived_.sagnac_scale_s, max_phase, derived_.sagnac_scale_s);
      check_dither(std::max(std::abs(rate0), std::abs(rate0 + slope * dn)) * derived_.sagnac_scale_s);
      const AffineLine line(rate0 * ks_units, slope * ks_units);
      if (line.fits_accumulator(n)) {
        affine_drive.emplace(line);
      } else {
        line.fill(std::span<std::int64_t>(drive_buffer_.data(), un));
      }
      period_.sum_input_rad_per_s += dn * rate0 + slope * 0.5 * dn * (dn - 1.0);
    } else {
      period_.sum_input_rad_per_s +=
          fill_drive_block(*source_, in, time_s(), noise_, std::span<double>(rate_buffer_.data(), un),
                           std::span<double>(noise_buffer_.data(), un), std::span<std::int64_t>(drive_buffer_.data(), un));
      if (suppression_.kind == SuppressionKind::kDither) {
        double max_abs = 0.0;
        for (std::size_t i = 0; i < un; ++i) max_abs = std::max(max_abs, std::abs(rate_buffer_[i]));
        check_dither(max_abs * derived_.sagnac_scale_s);
      }
    }
    if (suppression_.kind == SuppressionKind::kDither) {
      suppression_.dither.fill(step_, std::span<std::int64_t>(suppression_.dither_units.data(), un));
    }
    std::visit(
        [&](auto& loop) {
          with_flag(crosstalk_->active, [&](auto xt) {
            with_flag(injected_ != nullptr, [&](auto inj) {
              with_suppression(suppression_.kind, [&](auto sup) {
                using Suppress = typename decltype(sup)::type;
                if (affine_drive) kernel<xt(), inj(), AffineDrive, Suppress>(loop, *affine_drive, n);
                else kernel<xt(), inj(), BufferedDrive, Suppress>(loop, BufferedDrive{drive_buffer_.data()}, n);
              });
            });
          });
        },
        loop_);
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
