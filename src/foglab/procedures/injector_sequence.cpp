#include "foglab/procedures/injector_sequence.hpp"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/io/atomic_file.hpp"
#include "foglab/io/trace_writer.hpp"
#include "foglab/stimulus/sigma_delta_injector.hpp"

namespace foglab {
namespace {

// The format an extension names, if any.
std::optional<InjectFormat> format_of_extension(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".csv") return InjectFormat::kCsv;
  if (ext == ".npy") return InjectFormat::kNpy;
  if (ext == ".c" || ext == ".h") return InjectFormat::kC;
  if (ext == ".hex" || ext == ".mem") return InjectFormat::kHex;
  return std::nullopt;
}

}  // namespace

InjectFormat inject_format_for(const std::string& out_path, std::optional<InjectFormat> asked) {
  const std::optional<InjectFormat> by_name = out_path.empty() ? std::nullopt : format_of_extension(out_path);
  if (by_name && asked && *asked != *by_name) {
    throw InputError(fmt::format("--format {}: --out {} names the {} format", enum_to_name(*asked), out_path,
                                 enum_to_name(*by_name)));
  }
  const InjectFormat format = by_name.value_or(asked.value_or(InjectFormat::kCsv));
  if (format == InjectFormat::kNpy && by_name != InjectFormat::kNpy) {
    throw InputError("--format npy: needs --out FILE.npy");
  }
  return format;
}

InjectResult run_inject(const GyroConfig& config, const InjectOptions& o) {
  const DerivedQuantities d = derive(config);
  const double lsb_per_tau = o.rate_rad_per_s / d.lsb_rate_rad_per_s;
  const double half_range = std::ldexp(1.0, config.loop.ramp_bits - 1);
  const std::string label =
      o.rate_label.empty() ? fmt::format("{:.9g}deg/h", rad_per_s_to_deg_per_h(o.rate_rad_per_s)) : o.rate_label;
  if (!(std::abs(lsb_per_tau) < half_range)) {
    throw InputError(fmt::format("--rate: {} is {:.6g} LSB per tau, beyond the DAC's +-{:.0f}", label, lsb_per_tau,
                                 half_range));
  }
  // 1e8 transit times (~18 min of a 10 us gyro, ~2 GB of csv) bound the file an FPGA test bench would load.
  if (o.taus < 1 || o.taus > 100'000'000) throw InputError("--taus: must lie in [1, 1e8]");
  if (o.format == InjectFormat::kNpy && o.out_path.empty()) throw InputError("--format npy: needs --out FILE.npy");
  InjectResult r;
  r.rate_word = injector_rate_word(lsb_per_tau);
  SigmaDeltaInjector injector(r.rate_word);
  InjectorDac dac(config.loop.ramp_bits);
  r.q = r.rate_word >> SigmaDeltaInjector::kFractionBits;
  const int hex_digits = (config.loop.ramp_bits + 3) / 4;

  // The text streams out in pieces of about 1 MiB (1e8 taus of csv are ~2 GB): to the atomic file or the sink.
  std::unique_ptr<AtomicFile> file;
  std::unique_ptr<TraceWriter> npy;
  if (o.format == InjectFormat::kNpy) {
    npy = make_trace_writer(o.out_path, {{"tau", true}, {"step_lsb", true}, {"dac_code", true}});
  } else if (!o.out_path.empty()) {
    file = std::make_unique<AtomicFile>(o.out_path);
  }
  std::string body;
  auto flush = [&] {
    if (file) file->write(body);
    else if (o.text) o.text(body);
    body.clear();
  };
  std::int64_t sum = 0;
  if (o.format == InjectFormat::kC) {
    body += fmt::format(
        "/* foglab inject: {} at {} ({:.9g} LSB per tau), {} taus. Generated; do not edit. */\n"
        "#include <stdint.h>\n#define FOGLAB_INJECT_RATE_WORD INT64_C({})  /* LSB per tau, {} fraction bits */\n"
        "#define FOGLAB_INJECT_TAUS {}\nstatic const int32_t foglab_inject_steps_lsb[FOGLAB_INJECT_TAUS] = {{\n",
        config.name, label, lsb_per_tau, o.taus, r.rate_word, SigmaDeltaInjector::kFractionBits, o.taus);
  } else if (o.format == InjectFormat::kCsv) {
    body += "tau,step_lsb,dac_code\n";
  }
  for (std::int64_t i = 0; i < o.taus; ++i) {
    const std::int64_t step = injector.step();
    const std::uint64_t code = dac.step(step);
    r.m += (step == r.q + 1);
    sum += step;
    switch (o.format) {
      case InjectFormat::kNpy: {
        const double row[] = {static_cast<double>(i), static_cast<double>(step), static_cast<double>(code)};
        npy->write_row(row);
        continue;
      }
      case InjectFormat::kCsv: body += fmt::format("{},{},{}\n", i, step, code); break;
      case InjectFormat::kHex: body += fmt::format("{:0{}x}\n", code, hex_digits); break;
      case InjectFormat::kC: body += fmt::format("{}{}", step, i + 1 < o.taus ? ((i + 1) % 32 ? "," : ",\n") : "\n};\n");
    }
    if (body.size() >= (1u << 20)) flush();
  }
  flush();
  if (file) file->commit();
  if (npy) npy->close();
  r.n = o.taus;
  r.rate_rad_per_s = o.rate_rad_per_s;
  r.achieved_rate_rad_per_s = static_cast<double>(sum) / static_cast<double>(o.taus) * d.lsb_rate_rad_per_s;
  r.rate_word_fraction_bits = SigmaDeltaInjector::kFractionBits;
  r.long_run_rate_rad_per_s =
      static_cast<double>(r.rate_word) / static_cast<double>(SigmaDeltaInjector::kOne) * d.lsb_rate_rad_per_s;
  r.format = o.format;
  r.out_path = o.out_path;
  return r;
}

}  // namespace foglab
