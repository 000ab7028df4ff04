// `foglab inject GYRO.toml --rate R --taus M [--format csv|hex|mem|c|vhdl|sv|npy] [--out FILE]`: the injector's
// step sequence for an FPGA or a test bench (stimulus/sigma_delta_injector.hpp). Over the M taus, m steps are q + 1
// LSB and the others q LSB; the achieved rate (q M + m) / M Omega_LSB lies within Omega_LSB / M of the request.
// What each format holds: procedures/inject_formats.hpp. With --out the format follows the file's extension (.csv,
// .npy, .hex, .mem, .h/.c, .vhd/.vhdl, .sv); a --format that differs is an error, so a .npy never holds text.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/help_text.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/command_arguments.hpp"
#include "foglab/procedures/injector_sequence.hpp"

namespace foglab::cli {
namespace {

struct InjectCliOptions {
  CommonOptions common;
  std::string rate;
  std::int64_t taus = 0;
  std::string format = "csv";
  bool format_given = false;
  std::string out;
  std::string accumulator_start = "zero";
  bool force = false;
};

int run_inject_cli(const InjectCliOptions& o) {
  // A --format that --out contradicts fails before the config is read.
  inject_format_for(o.out, o.format_given ? enum_from_name<InjectFormat>(o.format)
                                                                      : std::optional<InjectFormat>());
  const GyroConfig config = load_gyro(o.common);
  InjectOptions opt = inject_options_from({o.rate, o.taus, o.format_given ? o.format : "", o.out, o.accumulator_start, o.force}, config);
  // Without --out the sequence goes to stdout, unless --json (then stdout holds only the JSON object).
  if (o.out.empty() && !o.common.json) opt.text = [](std::string_view text) { std::cout << text; };
  const InjectResult r = run_inject(config, opt);
  if (o.common.json || !o.out.empty()) {
    print_result(o.common, to_json(r), fmt::format("foglab inject: {}", config.name), r);
  }
  return 0;
}

}  // namespace

Command register_inject(CLI::App& root) {
  auto o = std::make_shared<InjectCliOptions>();
  CLI::App* app = root.add_subcommand("inject", "the simulated-rate injector's step sequence");
  add_gyro_options(*app, o->common);
  app->add_option("--rate", o->rate, rate_help("simulated rate"))->required()->type_name("R");
  // 1e8 transit times (~18 min of a 10 us gyro, ~2 GB of csv) bound the file an FPGA test bench would load.
  app->add_option("--taus", o->taus,
                  fmt::format("number of transit times; more than {:g} need --force", double(kInjectTausWithoutForce)))
      ->required()
      ->check(whole_number_in(1, kMaxInjectTaus));
  app->add_flag("--force", o->force, "write more than 1e6 taus (up to 1e8)");
  app->add_option("--format", o->format,
                  "csv: tau,step_lsb,dac_code | hex: the DAC code per tau, bare ($readmemh) | mem: the same with a // "
                  "header | c: the steps, an int32_t array | vhdl, sv: the DAC codes, a package's constant array | "
                  "npy: the csv's columns. Default: from --out's extension, else csv")
      ->check(CLI::IsMember({"csv", "hex", "mem", "c", "vhdl", "sv", "npy"}))
      ->each([o](const std::string&) { o->format_given = true; });
  app->add_option("--out", o->out,
                  "write the sequence to FILE (atomically) instead of stdout; .csv, .npy, .hex, .mem, .h/.c, "
                  ".vhd/.vhdl, .sv pick the format")
      ->check(non_empty_file_name());
  app->add_option("--accumulator-start", o->accumulator_start,
                  "zero: the RTL's reset (a positive rate's first step comes late, a negative one's at tau 0) | half: "
                  "half scale, a pattern symmetric in the rate's sign")
      ->check(CLI::IsMember({"zero", "half"}));
  return {app, [o] { return run_inject_cli(*o); }};
}

}  // namespace foglab::cli
