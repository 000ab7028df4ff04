#include "foglab/procedures/injector_sequence.hpp"

#include <bit>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/io/atomic_file.hpp"
#include "foglab/io/trace_writer.hpp"
#include "foglab/procedures/inject_formats.hpp"
#include "foglab/stimulus/sigma_delta_injector.hpp"

namespace foglab {
namespace {

// The format an extension names, if any.
std::optional<InjectFormat> format_of_extension(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".csv") return InjectFormat::kCsv;
  if (ext == ".npy") return InjectFormat::kNpy;
  if (ext == ".c" || ext == ".h") return InjectFormat::kC;
  if (ext == ".hex") return InjectFormat::kHex;
  if (ext == ".mem") return InjectFormat::kMem;
  if (ext == ".vhd" || ext == ".vhdl") return InjectFormat::kVhdl;
  if (ext == ".sv" || ext == ".svh") return InjectFormat::kSv;
  return std::nullopt;
}

// The exact period of the step sequence of a rate word: 2^F / 2^ctz(fraction), 1 when the fraction is 0.
std::int64_t sequence_period_taus(std::int64_t rate_word) {
  const auto fraction = static_cast<std::uint64_t>(rate_word) & static_cast<std::uint64_t>(SigmaDeltaInjector::kOne - 1);
  if (fraction == 0) return 1;
  return std::int64_t{1} << (SigmaDeltaInjector::kFractionBits - std::countr_zero(fraction));
}

void check_inject_options(const InjectOptions& o, double lsb_per_tau, double half_range, const std::string& label) {
  if (!(std::abs(lsb_per_tau) < half_range)) {
    throw InputError(fmt::format("--rate: {} is {:.6g} LSB per tau, beyond the DAC's +-{:.0f}", label, lsb_per_tau,
                                 half_range));
  }
  // 1e8 transit times (~18 min of a 10 us gyro, ~2 GB of csv) bound the file an FPGA test bench would load.
  if (o.taus < 1 || o.taus > kMaxInjectTaus) throw InputError("--taus: must lie in [1, 1e8]");
  if (o.taus > kInjectTausWithoutForce && !o.force) {
    throw InputError(fmt::format("--taus: {} taus make a file of about {:.0f} MB; --force writes it (up to 1e8)",
                                 o.taus, static_cast<double>(o.taus) * 2e-5));
  }
  if (o.format == InjectFormat::kNpy && o.out_path.empty()) throw InputError("--format npy: needs --out FILE.npy");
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
  // The request as typed, with its unit: a bare number is deg/h.
  double typed = 0.0;
  const std::string label = o.rate_label.empty() ? fmt::format("{:.9g} deg/h", rad_per_s_to_deg_per_h(o.rate_rad_per_s))
                            : parse_decimal(o.rate_label, typed) ? o.rate_label + " deg/h"
                                                                 : o.rate_label;
  check_inject_options(o, lsb_per_tau, half_range, label);
  InjectResult r;
  r.rate_word = injector_rate_word(lsb_per_tau);
  SigmaDeltaInjector injector(r.rate_word);
  if (o.accumulator_start == AccumulatorStart::kHalf) injector.preload(SigmaDeltaInjector::kOne / 2);
  InjectorDac dac(config.loop.ramp_bits);
  r.q = r.rate_word >> SigmaDeltaInjector::kFractionBits;
  r.period_taus = sequence_period_taus(r.rate_word);
  const InjectSequenceInfo info{config.name, label,     lsb_per_tau,           r.rate_word, o.taus, r.period_taus,
                                config.loop.ramp_bits, std::string(enum_to_name(o.accumulator_start))};

  // The text streams out in pieces of about 1 MiB (1e8 taus of csv are ~2 GB): to the atomic file or the sink.
  std::unique_ptr<AtomicFile> file;
  std::unique_ptr<TraceWriter> npy;
  if (o.format == InjectFormat::kNpy) {
    npy = make_trace_writer(o.out_path, {{"tau", true}, {"step_lsb", true}, {"dac_code", true}});
  } else if (!o.out_path.empty()) {
    file = std::make_unique<AtomicFile>(o.out_path);
  }
  std::string body = inject_header(o.format, info);
  auto flush = [&] {
    if (file) file->write(body);
    else if (o.text) o.text(body);
    body.clear();
  };
  std::int64_t sum = 0;
  for (std::int64_t i = 0; i < o.taus; ++i) {
    const std::int64_t step = injector.step();
    const std::uint64_t code = dac.step(step);
    r.m += (step == r.q + 1);
    sum += step;
    if (npy) {
      const double row[] = {static_cast<double>(i), static_cast<double>(step), static_cast<double>(code)};
      npy->write_row(row);
      continue;
    }
    append_inject_row(o.format, info, i, step, code, body);
    if (body.size() >= (1u << 20)) flush();
  }
  body += inject_footer(o.format);
  flush();
  if (file) file->commit();
  if (npy) npy->close();
  r.n = o.taus;
  r.rate_rad_per_s = o.rate_rad_per_s;
  r.achieved_rate_rad_per_s = static_cast<double>(sum) / static_cast<double>(o.taus) * d.lsb_rate_rad_per_s;
  r.rate_word_fraction_bits = SigmaDeltaInjector::kFractionBits;
  r.long_run_rate_rad_per_s =
      static_cast<double>(r.rate_word) / static_cast<double>(SigmaDeltaInjector::kOne) * d.lsb_rate_rad_per_s;
  r.accumulator_start = o.accumulator_start;
  r.format = o.format;
  r.out_path = o.out_path;
  return r;
}

}  // namespace foglab
