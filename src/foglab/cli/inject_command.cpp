// `foglab inject GYRO.toml --rate R --taus M [--format csv|hex|c] [--out FILE]`: the injector's step sequence for an
// FPGA or a test bench (stimulus/sigma_delta_injector.hpp). Over the M taus, m steps are q + 1 LSB and the others
// q LSB; the achieved rate (q M + m) / M Omega_LSB lies within Omega_LSB / M of the request.
//   csv  tau,step_lsb,dac_code          hex  one DAC code per line ($readmemh)          c  a header with the steps
//   npy  the csv's columns as a structured array of int64 (io/trace_writer.hpp)
// With --out the format follows the file's extension (.csv, .npy, .hex/.mem, .h/.c); a --format that differs is an
// error, so a .npy never holds text.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/io/atomic_file.hpp"
#include "foglab/io/trace_writer.hpp"
#include "foglab/stimulus/sigma_delta_injector.hpp"

namespace foglab::cli {
namespace {

struct InjectOptions {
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
std::string chosen_format(const InjectOptions& o) {
  const std::string by_name = o.out.empty() ? "" : format_of_extension(o.out);
  if (!by_name.empty() && o.format_given && o.format != by_name) {
    throw InputError("--format " + o.format + ": --out " + o.out + " names the " + by_name + " format");
  }
  const std::string format = by_name.empty() ? o.format : by_name;
  if (format == "npy" && by_name != "npy") throw InputError("--format npy: needs --out FILE.npy");
  return format;
}

int run_inject(const InjectOptions& o) {
  const std::string format = chosen_format(o);
  const GyroConfig config = load_gyro(o.common);
  const DerivedQuantities d = derive(config);
  const double rate = parse_rate_arg(o.rate, "--rate", d);
  const double lsb_per_tau = rate / d.lsb_rate_rad_per_s;
  const double half_range = std::ldexp(1.0, config.loop.ramp_bits - 1);
  if (std::abs(lsb_per_tau) >= half_range) {
    throw InputError(fmt::format("--rate: {} is {:.6g} LSB per tau, beyond the DAC's +-{:.0f}", o.rate, lsb_per_tau,
                                 half_range));
  }
  const std::int64_t word = injector_rate_word(lsb_per_tau);
  SigmaDeltaInjector injector(word);
  InjectorDac dac(config.loop.ramp_bits);
  const std::int64_t q = word >> SigmaDeltaInjector::kFractionBits;
  const int hex_digits = (config.loop.ramp_bits + 3) / 4;

  // The text streams out in pieces of about 1 MiB (1e8 taus of csv are ~2 GB): to the atomic file, to stdout, or
  // nowhere (--json without --out prints only the JSON object).
  std::unique_ptr<AtomicFile> file;
  std::unique_ptr<TraceWriter> npy;
  if (format == "npy") {
    npy = make_trace_writer(o.out, {{"tau", true}, {"step_lsb", true}, {"dac_code", true}});
  } else if (!o.out.empty()) {
    file = std::make_unique<AtomicFile>(o.out);
  }
  std::string body;
  auto flush = [&] {
    if (file) file->write(body);
    else if (!o.common.json) std::cout << body;
    body.clear();
  };
  std::int64_t m = 0;
  std::int64_t sum = 0;
  if (format == "c") {
    body += fmt::format(
        "/* foglab inject: {} at {} ({:.9g} LSB per tau), {} taus. Generated; do not edit. */\n"
        "#include <stdint.h>\n#define FOGLAB_INJECT_RATE_WORD INT64_C({})  /* LSB per tau, {} fraction bits */\n"
        "#define FOGLAB_INJECT_TAUS {}\nstatic const int32_t foglab_inject_steps_lsb[FOGLAB_INJECT_TAUS] = {{\n",
        config.name, o.rate, lsb_per_tau, o.taus, word, SigmaDeltaInjector::kFractionBits, o.taus);
  } else if (format == "csv") {
    body += "tau,step_lsb,dac_code\n";
  }
  for (std::int64_t i = 0; i < o.taus; ++i) {
    const std::int64_t step = injector.step();
    const std::uint64_t code = dac.step(step);
    m += (step == q + 1);
    sum += step;
    if (format == "npy") {
      const double row[] = {static_cast<double>(i), static_cast<double>(step), static_cast<double>(code)};
      npy->write_row(row);
      continue;
    }
    if (format == "csv") body += fmt::format("{},{},{}\n", i, step, code);
    else if (format == "hex") body += fmt::format("{:0{}x}\n", code, hex_digits);
    else body += fmt::format("{}{}", step, i + 1 < o.taus ? ((i + 1) % 32 ? "," : ",\n") : "\n};\n");
    if (body.size() >= (1u << 20)) flush();
  }
  flush();
  if (file) file->commit();
  if (npy) npy->close();
  const double achieved = static_cast<double>(sum) / static_cast<double>(o.taus) * d.lsb_rate_rad_per_s;

  if (o.common.json) {
    nlohmann::ordered_json j;
    j["m"] = m;
    j["n"] = o.taus;
    j["q"] = q;
    j["rate_deg_per_h"] = rad_per_s_to_deg_per_h(rate);
    j["achieved_rate_deg_per_h"] = rad_per_s_to_deg_per_h(achieved);
    j["rate_word"] = word;
    j["rate_word_fraction_bits"] = SigmaDeltaInjector::kFractionBits;
    j["long_run_rate_deg_per_h"] = rad_per_s_to_deg_per_h(
        static_cast<double>(word) / static_cast<double>(SigmaDeltaInjector::kOne) * d.lsb_rate_rad_per_s);
    j["format"] = format;
    if (!o.out.empty()) j["out"] = o.out;
    print_json(j);
  } else if (!o.out.empty()) {
    std::cout << fmt::format("foglab inject: {} taus, {} of them {} LSB and the rest {} LSB; achieved {:.9g} deg/h "
                             "for {:.9g} deg/h; written to {}\n",
                             o.taus, m, q + 1, q, rad_per_s_to_deg_per_h(achieved), rad_per_s_to_deg_per_h(rate), o.out);
  }
  return 0;
}

}  // namespace

Command register_inject(CLI::App& root) {
  auto o = std::make_shared<InjectOptions>();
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
  return {app, [o] { return run_inject(*o); }};
}

}  // namespace foglab::cli
