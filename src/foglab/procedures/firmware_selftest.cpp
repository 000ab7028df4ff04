#include "foglab/procedures/firmware_selftest.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <type_traits>

#include <fmt/format.h>

#include "fog_selftest.h"
#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/phase_units.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/loop/phase_engine.hpp"
#include "foglab/loop/sample_engine.hpp"
#include "foglab/procedures/deadband_procedure.hpp"
#include "foglab/stimulus/held_rate.hpp"
#include "foglab/stimulus/sigma_delta_injector.hpp"

namespace foglab {
namespace {

// One hour of gyro time at each end of the range without a reset ends the run (FST_Q_TIMEOUT).
constexpr double kMaxEndTime_s = 3600.0;
constexpr std::uint32_t kMaxReadings = 12;

std::int64_t get64(const std::uint8_t* p) {
  std::uint64_t u = 0;
  for (int i = 0; i < 8; ++i) u |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return static_cast<std::int64_t>(u);
}
void put64(std::uint8_t* p, std::int64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(static_cast<std::uint64_t>(v) >> (8 * i));
}

std::string quality_text(int q) {
  if (q == 0) return "ok";
  std::string s;
  const std::array<std::pair<int, const char*>, 4> names{{{FST_Q_NOISY, "noisy"},
                                                          {FST_Q_UNRESOLVED, "unresolved"},
                                                          {FST_Q_TIMEOUT, "timeout"},
                                                          {FST_Q_ORDER, "order"}}};
  for (const auto& [flag, name] : names) {
    if ((q & flag) == 0) continue;
    if (!s.empty()) s += ",";
    s += name;
  }
  return s;
}

// The firmware's byte interface, as a host on the gyro's serial line sees it.
class Link {
 public:
  explicit Link(fst_state& s) : s_(s) {}
  // Sends `request`; returns the reply's payload, InternalError on a NAK.
  std::span<const std::uint8_t> call(std::span<const std::uint8_t> request) {
    const std::size_t n = fst_command(&s_, request.data(), request.size(), reply_.data(), reply_.size());
    if (n < 3 || reply_[0] != (request[0] | FST_REPLY_FLAG) || reply_[1] != FST_ACK || n != 3u + reply_[2]) {
      throw InternalError("self-test firmware: command " + std::to_string(request[0]) + " refused (code " +
                          std::to_string(n >= 2 ? reply_[1] : 255) + ")");
    }
    return {reply_.data() + 3, reply_[2]};
  }

 private:
  fst_state& s_;
  std::array<std::uint8_t, 3 + FST_RESULT_SIZE> reply_{};
};

template <class Engine>
auto engine_options(std::shared_ptr<const double> level) {
  if constexpr (std::is_same_v<Engine, SampleEngine>) {
    SampleEngineOptions o;
    o.injected_rate = std::make_shared<HeldRate>(std::move(level));
    return o;
  } else {
    PhaseEngineOptions o;
    o.injected_rate = std::make_shared<HeldRate>(std::move(level));
    return o;
  }
}

template <class Engine>
FirmwareSelftestResult run_with(const GyroConfig& c, const DeadbandOptions& o) {
  const DerivedQuantities d = derive(c);
  const double lsb = d.lsb_rate_rad_per_s;
  // A word W injects W 2^-32 Omega_LSB; the engine's injector turns that rate back into W exactly (|W| < 2^50: the
  // round trip's relative error of a few 2^-53 stays below half a unit).
  const auto word_rate = [lsb](std::int64_t w) { return std::ldexp(static_cast<double>(w), -32) * lsb; };
  auto level = std::make_shared<double>(0.0);
  Engine engine(c, std::make_shared<ConstantRate>(o.true_rate_rad_per_s), engine_options<Engine>(level));

  fst_state state;
  const double period_s = d.output_period_s;
  const fst_config config{
      .taus_per_output = static_cast<std::int32_t>(d.steps_per_output),
      .sum_shift = c.loop.ramp_bits + SigmaDeltaInjector::kFractionBits - kPhaseBits,
      .max_periods = static_cast<std::uint32_t>(std::min(4.0e9, std::ceil(kMaxEndTime_s / period_s))),
      .max_readings = kMaxReadings};
  fst_init(&state, &config);
  Link link(state);
  std::array<std::uint8_t, 17> start{FST_CMD_START};
  const std::int64_t lo = injector_rate_word(std::min(o.from_rad_per_s, o.to_rad_per_s) / lsb);
  const std::int64_t hi = injector_rate_word(std::max(o.from_rad_per_s, o.to_rad_per_s) / lsb);
  put64(start.data() + 1, lo);
  put64(start.data() + 9, hi);
  link.call(start);
  const std::array<std::uint8_t, 1> status{FST_CMD_STATUS};
  const std::array<std::uint8_t, 1> result{FST_CMD_RESULT};
  std::int64_t periods = 0;
  std::int64_t word = 0;
  for (;;) {
    const std::span<const std::uint8_t> st = link.call(status);
    if (st[0] != FST_RUNNING) break;
    *level = word_rate(word);
    const OutputSample out = engine.next_output();
    word = fst_output_period(&state, out.sum_units, static_cast<std::uint32_t>(out.resets));
    ++periods;
  }
  const std::span<const std::uint8_t> p = link.call(result);
  FirmwareSelftestResult r;
  const double offset = o.true_rate_rad_per_s + d.earth_rate_input_rad_per_s;
  r.lower_word = get64(p.data());
  r.upper_word = get64(p.data() + 8);
  r.lower_rad_per_s = offset + word_rate(r.lower_word);
  r.upper_rad_per_s = offset + word_rate(r.upper_word);
  r.lower_uncertainty_rad_per_s = word_rate(get64(p.data() + 24));
  r.upper_uncertainty_rad_per_s = word_rate(get64(p.data() + 32));
  r.time_constant_s = std::ldexp(static_cast<double>(get64(p.data() + 40)), -8) * period_s;
  r.k_estimate = r.time_constant_s > 0.0 ? d.tau_s / r.time_constant_s : 0.0;
  r.quality = p[48];
  r.quality_text = quality_text(r.quality);
  r.lower_readings = p[49];
  r.upper_readings = p[50];
  r.state = p[51] == FST_DONE ? "done" : "failed";
  r.output_periods = periods;
  r.gyro_time_s = engine.time_s();
  r.state_size_bytes = FST_STATE_SIZE;
  if (const auto band = lock_interval_rate_rad_per_s(c)) {
    r.theory_lower_rad_per_s = band->lower_rad;
    r.theory_upper_rad_per_s = band->upper_rad;
    const double half = 0.5 * (band->upper_rad - band->lower_rad);
    if (half > 0.0) {
      r.lower_error_percent = 100.0 * (r.lower_rad_per_s - band->lower_rad) / half;
      r.upper_error_percent = 100.0 * (r.upper_rad_per_s - band->upper_rad) / half;
    }
  }
  r.from_rad_per_s = o.from_rad_per_s;
  r.to_rad_per_s = o.to_rad_per_s;
  return r;
}

// A noiseless sample engine locks wherever the demodulated error is below one ADC code, a dead zone of
// LSB_ADC / (2 U0) of phase (PHYSICS.md section 6) on top of the crosstalk's band. Where that zone is a tenth of the
// band or more, the search would read the ADC, not the crosstalk (the paper's gyro: 3.5 deg/h against 0.058).
void check_adc_zone(const GyroConfig& c, const DeadbandOptions& o) {
  if (o.engine != EngineKind::kSample || c.noise.arw_deg_per_sqrt_h > 0.0 || c.sample.detector_power_w > 0.0) return;
  const auto band = lock_interval_rate_rad_per_s(c);
  if (!band) return;
  const double zone = c.sample.adc_full_scale_v / std::ldexp(1.0, c.sample.adc_bits) /
                      (2.0 * c.sample.bias_level_v) / derive(c).sagnac_scale_s;
  const double half = 0.5 * (band->upper_rad - band->lower_rad);
  if (zone >= 0.1 * half) {
    throw InputError(fmt::format("--strategy firmware: the noiseless {}-bit ADC's dead zone ({:.3g} deg/h) is not "
                                 "small against the band's half width ({:.3g} deg/h); add [noise], raise "
                                 "sample.adc_bits or use --engine phase",
                                 c.sample.adc_bits, rad_per_s_to_deg_per_h(zone), rad_per_s_to_deg_per_h(half)));
  }
}

}  // namespace

FirmwareSelftestResult run_firmware_selftest(const GyroConfig& config, const DeadbandOptions& options) {
  const DeadbandOptions o = with_defaults(config, options);
  check_deadband_options(config, o);
  if (o.method != DeadbandMethod::kInjected) throw InputError("--strategy firmware: needs --method injected");
  check_adc_zone(config, o);
  FirmwareSelftestResult r =
      o.engine == EngineKind::kSample ? run_with<SampleEngine>(config, o) : run_with<PhaseEngine>(config, o);
  r.engine = o.engine;
  return r;
}

}  // namespace foglab
