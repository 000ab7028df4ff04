#include "foglab/procedures/rate_arguments.hpp"

#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/loop/drive_block.hpp"

namespace foglab {

double parse_rate_arg(const std::string& text, const std::string& option, const DerivedQuantities& derived) {
  return parse_rate(text, option).to_rad_per_s(derived.lsb_rate_rad_per_s);
}

void check_unambiguous_rate(double input_rad_per_s, const std::string& option, const std::string& text,
                            const GyroConfig& config) {
  check_input_rate(input_rad_per_s, config, option + ": " + text);
}

void parse_sweep_arguments(const SweepArguments& o, const DerivedQuantities& d, double offset,
                           const GyroConfig& config, DeadbandOptions& out) {
  if (!o.from.empty() || !o.to.empty()) {
    if (o.from.empty() || o.to.empty()) throw InputError("--from and --to go together");
    out.from_rad_per_s = parse_rate_arg(o.from, "--from", d);
    out.to_rad_per_s = parse_rate_arg(o.to, "--to", d);
    check_unambiguous_rate(offset + out.from_rad_per_s, "--from", o.from, config);
    check_unambiguous_rate(offset + out.to_rad_per_s, "--to", o.to, config);
    if (out.from_rad_per_s == out.to_rad_per_s) throw InputError("--from and --to: must differ");
  }
  if (!o.sweep_rate.empty()) {
    out.sweep_rate_rad_per_s2 = parse_rate_arg(o.sweep_rate, "--sweep-rate", d);
    if (!(out.sweep_rate_rad_per_s2 > 0.0)) throw InputError("--sweep-rate: must be positive ((deg/h)/s)");
  }
}

}  // namespace foglab
