// `foglab suppression GYRO.toml [--methods none,phase-jumps,...] [--jump-interval T] [--dither-amplitude A]
//                                [--dither-frequency F] [--engine phase|sample] [--settle T --dwell T]`
// Compares dead-band suppression methods on one gyro with the injected self-test (procedures/
// suppression_evaluation.hpp): residual band and its ratio to the unsuppressed one, added noise, scale-factor error
// and settling time, each measured; closed forms beside as *_theory where they exist. A command of its own rather
// than a field of `deadband`: the comparison needs the unsuppressed run as its reference and runs every method on
// the same levels and seed, which one `deadband` call (one configuration, one sweep) cannot.
// The method parameters come from [suppression] unless overridden here; "periodic-dither" is random-dither with
// dither = "periodic". A method the chosen engine does not run is listed with the reason, not measured.
#include <iostream>
#include <memory>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/help_text.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/suppression_comparison.hpp"
#include "foglab/report/result_tables.hpp"

namespace foglab::cli {
namespace {

struct SuppressionCliOptions {
  CommonOptions common;
  SuppressionArguments arguments;
  bool allow_long = false;
};

int run_suppression_cli(const SuppressionCliOptions& o) {
  GyroConfig base = load_gyro(o.common);
  const SuppressionCompareOptions opt = suppression_options_from(o.arguments, base);
  check_run_time("suppression", "--settle, --dwell, --noise-duration",
                 suppression_gyro_time_s(base, opt) / derive(base).tau_s, opt.eval.engine, base, o.allow_long,
                 o.common.quiet);
  const SuppressionComparison r = run_suppression(base, opt);
  if (o.common.json) {
    print_json(to_json(r));
  } else {
    std::cout << suppression_text(r);
  }
  return 0;
}

}  // namespace

Command register_suppression(CLI::App& root) {
  auto o = std::make_shared<SuppressionCliOptions>();
  CLI::App* app = root.add_subcommand("suppression", "compare dead-band suppression methods by the injected self-test");
  add_gyro_options(*app, o->common);
  app->add_option("--methods", o->arguments.methods,
                  "comma-separated: none, random-walk-modulation, phase-jumps, zero-mean-2pi, random-dither, "
                  "periodic-dither (default: all the engine runs)")
      ->each([o](const std::string&) { o->arguments.methods_given = true; });
  app->add_option("--jump-interval", o->arguments.jump_interval, duration_help("phase jumps: T_j; default [suppression]"))
      ->type_name("T");
  app->add_option("--dither-amplitude", o->arguments.dither_amplitude_rad, "dither: A per transit time (rad unless suffixed: rad, mrad, deg)")
      ->type_name("A")
      ->check(angle_in(AngleUnit::kRadian));
  app->add_option("--dither-frequency", o->arguments.dither_frequency_hz, "periodic dither: f, Hz");
  app->add_option("--engine", o->arguments.engine, "phase | sample")->check(CLI::IsMember({"phase", "sample"}));
  app->add_option("--settle", o->arguments.settle, duration_help("settling time per level; default 5 tau/k"))->type_name("T");
  app->add_option("--dwell", o->arguments.dwell, duration_help("averaging time per level; default 5 tau/k"))->type_name("T");
  app->add_option("--noise-duration", o->arguments.noise_duration,
                  duration_help("output record at the largest in-band level for ADEV(1 s); default 100 s"))
      ->type_name("T");
  add_allow_long_option(*app, o->allow_long);
  return {app, [o] { return run_suppression_cli(*o); }};
}

}  // namespace foglab::cli
