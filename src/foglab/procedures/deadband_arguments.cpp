#include "foglab/procedures/deadband_arguments.hpp"

#include <initializer_list>
#include <utility>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/procedures/deadband_procedure.hpp"

namespace foglab {
namespace {

// InputError for the first option given that `user` (the method or strategy) does not use.
void refuse_unused(const std::string& user, std::initializer_list<std::pair<const char*, const std::string*>> options,
                   const std::string& what_it_takes) {
  for (const auto& [name, text] : options) {
    if (!text->empty()) throw InputError(std::string(name) + ": " + user + " does not use it (" + what_it_takes + ")");
  }
}

void refuse_unused_options(const DeadbandArguments& o) {
  if (o.method == "turntable") {
    refuse_unused("--method turntable", {{"--from", &o.sweep.from}, {"--to", &o.sweep.to},
                                         {"--sweep-rate", &o.sweep.sweep_rate}},
                  "it takes --table-rate, --span and --tilt");
  } else {
    refuse_unused("--method " + o.method, {{"--table-rate", &o.table_rate}, {"--span", &o.span}, {"--tilt", &o.tilt}},
                  "it takes --from, --to and --sweep-rate");
  }
  if (o.strategy == "adaptive" || o.strategy == "firmware") {
    refuse_unused("--strategy " + o.strategy, {{"--sweep-rate", &o.sweep.sweep_rate}, {"--block", &o.block},
                                                {"--out", &o.out}},
                  "it searches dwell levels between --from and --to");
  }
}

// A turntable option's text in its unit, range-checked with the CLI parser's words ("" leaves `value` as it is).
// zero_is_default: a 0 asks for the default as "" does (--table-rate 0: from the gyro).
template <class Parse>
void parse_table_option(const std::string& text, const char* option, NumberRange range, Parse parse, double& value,
                        bool zero_is_default = false) {
  if (text.empty()) return;
  const double v = parse(text, option);
  if (zero_is_default && v == 0.0) return;
  if (!number_in_range(v, range)) {
    throw InputError(std::string(option) + ": " + number_range_text(range) + " (got '" + text + "')");
  }
  value = v;
}

}  // namespace

DeadbandOptions deadband_options_from(const DeadbandArguments& o, const GyroConfig& config) {
  const DerivedQuantities d = derive(config);
  DeadbandOptions opt;
  opt.method = parse_enum<DeadbandMethod>(o.method, "--method");
  refuse_unused_options(o);
  opt.true_rate_rad_per_s = parse_rate_arg(o.true_rate, "--true-rate", d);
  // The input during the sweep is true + earth + injected: at both ends inside the loop's unambiguous range.
  const double offset = opt.true_rate_rad_per_s + d.earth_rate_input_rad_per_s;
  check_unambiguous_rate(offset, "--true-rate", o.true_rate, config);
  parse_sweep_arguments(o.sweep, d, offset, config, opt);
  // deg/s as given stays bit for bit what was typed; other units convert through rad/s.
  const auto table_rate_deg_per_s = [&d](const std::string& text, const char* option) {
    const RateQuantity q = parse_rate(text, option, RateUnit::kDegPerSecond);
    return q.unit == RateUnit::kDegPerSecond ? q.value : q.to_rad_per_s(d.lsb_rate_rad_per_s) * kDegPerRad;
  };
  parse_table_option(o.table_rate, "--table-rate", kTableRateRange, table_rate_deg_per_s, opt.table_rate_deg_per_s,
                     /*zero_is_default=*/true);
  parse_table_option(o.span, "--span", kSpanRange, parse_angle_deg, opt.span_deg);
  parse_table_option(o.tilt, "--tilt", kTiltRange, parse_angle_deg, opt.tilt_deg);
  if (!o.block.empty()) opt.block_s = parse_duration_s(o.block, "--block");
  opt.trace_path = o.out;
  if (o.strategy != "linear" && o.strategy != "adaptive" && o.strategy != "firmware") {
    throw InputError("--strategy: '" + o.strategy + "' is not one of linear, adaptive, firmware");
  }
  opt.engine = o.engine.empty() ? (o.strategy == "firmware" ? EngineKind::kSample : EngineKind::kPhase)
                                : parse_enum<EngineKind>(o.engine, "--engine");
  if (o.strategy != "linear" && opt.method != DeadbandMethod::kInjected) {
    throw InputError("--strategy " + o.strategy + ": needs --method injected");
  }
  opt = with_defaults(config, opt);
  check_deadband_options(config, opt);
  return opt;
}

}  // namespace foglab
