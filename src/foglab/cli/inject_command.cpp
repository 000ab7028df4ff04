// `foglab inject GYRO.toml --rate R --taus M [--format csv|hex|c] [--out FILE]`: the injector's step sequence for an
// FPGA or a test bench (stimulus/sigma_delta_injector.hpp). Over the M taus, m steps are q + 1 LSB and the others
// q LSB; the achieved rate (q M + m) / M Omega_LSB lies within Omega_LSB / M of the request.
//   csv  tau,step_lsb,dac_code          hex  one DAC code per line ($readmemh)          c  a header with the steps
//   npy  the csv's columns as a structured array of int64 (io/trace_writer.hpp)
// With --out the format follows the file's extension (.csv, .npy, .hex/.mem, .h/.c); a --format that differs is an
// error, so a .npy never holds text.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/error.hpp"
#include "foglab/io/result_json.hpp"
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
};

// The format an --out extension names (.csv, .npy; .hex and .mem for $readmemh; .h and .c), or "" for another.
std::string format_of_extension(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".csv" || ext == ".npy" || ext == ".c") return ext.substr(1);
  if (ext == ".hex" || ext == ".mem") return "hex";
  if (ext == ".h") return "c";
  return "";
}

// The format to write: --out's extension decides when it names one, and a different --format is refused;
// another extension (or stdout) takes --format. npy is binary: only into an .npy file.
std::string chosen_format(const InjectCliOptions& o) {
  const std::string by_name = o.out.empty() ? "" : format_of_extension(o.out);
  if (!by_name.empty() && o.format_given && o.format != by_name) {
    throw InputError("--format " + o.format + ": --out " + o.out + " names the " + by_name + " format");
  }
  const std::string format = by_name.empty() ? o.format : by_name;
  if (format == "npy" && by_name != "npy") throw InputError("--format npy: needs --out FILE.npy");
  return format;
}

int run_inject_cli(const InjectCliOptions& o) {
  const std::string format = chosen_format(o);
  const GyroConfig config = load_gyro(o.common);
  InjectOptions opt;
  opt.rate_rad_per_s = parse_rate_arg(o.rate, "--rate", derive(config));
  opt.taus = o.taus;
  opt.format = *enum_from_name<InjectFormat>(format);  // chosen_format gives one of the table's names
  opt.out_path = o.out;
  opt.rate_label = o.rate;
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
  app->add_option("--rate", o->rate, "simulated rate (deg/h unless suffixed: deg/s, rad/s, lsb)")->required();
  // 1e8 transit times (~18 min of a 10 us gyro, ~2 GB of csv) bound the file an FPGA test bench would load.
  app->add_option("--taus", o->taus, "number of transit times")->required()->check(whole_number_in(1, 100'000'000));
  app->add_option("--format", o->format, "csv | hex | c | npy (default: from --out's extension, else csv)")
      ->check(CLI::IsMember({"csv", "hex", "c", "npy"}))
      ->each([o](const std::string&) { o->format_given = true; });
  app->add_option("--out", o->out,
                  "write the sequence to FILE (atomically) instead of stdout; .csv, .npy, .hex/.mem, .h/.c pick the "
                  "format")
      ->check(non_empty_file_name());
  return {app, [o] { return run_inject_cli(*o); }};
}

}  // namespace foglab::cli
