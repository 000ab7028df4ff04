#include "foglab/procedures/deadband_arguments.hpp"

#include "foglab/config/derived.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/procedures/deadband_procedure.hpp"

namespace foglab {

DeadbandOptions deadband_options_from(const DeadbandArguments& o, const GyroConfig& config) {
  const DerivedQuantities d = derive(config);
  DeadbandOptions opt;
  opt.method = parse_enum<DeadbandMethod>(o.method, "--method");
  opt.true_rate_rad_per_s = parse_rate_arg(o.true_rate, "--true-rate", d);
  // The input during the sweep is true + earth + injected: at both ends inside the loop's unambiguous range.
  const double offset = opt.true_rate_rad_per_s + d.earth_rate_input_rad_per_s;
  check_unambiguous_rate(offset, "--true-rate", o.true_rate, config);
  parse_sweep_arguments(o.sweep, d, offset, config, opt);
  if (o.table_rate_deg_per_s != 0.0) check_number_in(o.table_rate_deg_per_s, "--table-rate", kTableRateRange);
  check_number_in(o.span_deg, "--span", kSpanRange);
  check_number_in(o.tilt_deg, "--tilt", kTiltRange);
  opt.table_rate_deg_per_s = o.table_rate_deg_per_s;
  opt.span_deg = o.span_deg;
  opt.tilt_deg = o.tilt_deg;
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
