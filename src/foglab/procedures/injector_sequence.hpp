// `inject`: the injector's step sequence for an FPGA or a test bench (stimulus/sigma_delta_injector.hpp). Over the
// n taus, m steps are q + 1 LSB and the others q LSB; the achieved rate (q n + m) / n Omega_LSB lies within
// Omega_LSB / n of the request.
// The formats and what each holds: procedures/inject_formats.hpp (csv, hex, mem, c, vhdl, sv) and npy, the csv's
// columns as a structured array of int64 (io/trace_writer.hpp). The step sequence repeats every
// 2^(F - ctz(W mod 2^F)) taus (1 for a whole number of LSB per tau): period_taus.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/enum_names.hpp"
#include "foglab/core/result_field.hpp"

namespace foglab {

enum class InjectFormat { kCsv, kHex, kC, kNpy, kMem, kVhdl, kSv };
inline constexpr std::array kInjectFormatNames{
    std::pair{std::string_view("csv"), InjectFormat::kCsv}, std::pair{std::string_view("hex"), InjectFormat::kHex},
    std::pair{std::string_view("c"), InjectFormat::kC},     std::pair{std::string_view("npy"), InjectFormat::kNpy},
    std::pair{std::string_view("mem"), InjectFormat::kMem}, std::pair{std::string_view("vhdl"), InjectFormat::kVhdl},
    std::pair{std::string_view("sv"), InjectFormat::kSv}};
constexpr EnumNames<InjectFormat> enum_names(InjectFormat) { return kInjectFormatNames; }

// Where the injector's fractional accumulator starts: zero (the RTL's reset) or half scale (a pattern symmetric in
// the rate's sign: stimulus/sigma_delta_injector.hpp preload).
enum class AccumulatorStart { kZero, kHalf };
inline constexpr std::array kAccumulatorStartNames{std::pair{std::string_view("zero"), AccumulatorStart::kZero},
                                                   std::pair{std::string_view("half"), AccumulatorStart::kHalf}};
constexpr EnumNames<AccumulatorStart> enum_names(AccumulatorStart) { return kAccumulatorStartNames; }

// More taus than this need InjectOptions::force (--force): 1e6 taus are ~20 MB of csv, 1e8 (the hard limit) ~2 GB.
inline constexpr std::int64_t kInjectTausWithoutForce = 1'000'000;
inline constexpr std::int64_t kMaxInjectTaus = 100'000'000;

struct InjectOptions {
  double rate_rad_per_s = 0.0;
  std::int64_t taus = 0;
  InjectFormat format = InjectFormat::kCsv;
  std::string out_path;    // written atomically; "" sends the text to `text` (npy needs a file)
  std::string rate_label;  // the request as the user wrote it, for the headers' comment ("" : in deg/h)
  AccumulatorStart accumulator_start = AccumulatorStart::kZero;
  bool force = false;      // more than kInjectTausWithoutForce taus
  // Receives the text in pieces of about 1 MiB when there is no out_path; may be empty (the text is dropped).
  std::function<void(std::string_view)> text;
};

struct InjectResult {
  std::int64_t m = 0;  // steps of q + 1 LSB
  std::int64_t n = 0;  // taus
  std::int64_t q = 0;  // floor of the rate in LSB per tau
  double rate_rad_per_s = 0.0;
  double achieved_rate_rad_per_s = 0.0;
  std::int64_t rate_word = 0;
  int rate_word_fraction_bits = 0;
  double long_run_rate_rad_per_s = 0.0;  // word / 2^fraction_bits Omega_LSB
  std::int64_t period_taus = 1;          // the step sequence repeats exactly every period_taus
  AccumulatorStart accumulator_start = AccumulatorStart::kZero;
  InjectFormat format = InjectFormat::kCsv;
  std::string out_path;

  template <class V>
  void visit(V& v) const {
    v("m", m, {.doc = "steps of q + 1 LSB", .summary = true});
    v("n", n, {.doc = "transit times", .summary = true});
    v("q", q, {.doc = "q (LSB)", .summary = true});
    v("rate_deg_per_h", rate_rad_per_s, deg_per_h("requested rate", true, 9));
    v("achieved_rate_deg_per_h", achieved_rate_rad_per_s, deg_per_h("achieved rate", true, 9));
    v("rate_word", rate_word, {});
    v("rate_word_fraction_bits", rate_word_fraction_bits, {});
    v("long_run_rate_deg_per_h", long_run_rate_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("period_taus", period_taus, {.doc = "the sequence repeats every (taus)", .summary = true});
    v("accumulator_start", accumulator_start, {});
    v("format", format, {.doc = "format", .summary = true});
    if (!out_path.empty()) v("out", out_path, {.doc = "written to", .summary = true});
  }
};

// The format to write: out_path's extension decides when it names one (.csv, .npy, .hex, .mem, .h and .c, .vhd and
// .vhdl, .sv), and an `asked` format that differs is refused (InputError "--format F: --out P names the G format");
// another extension (or no file) takes `asked`, else csv. npy is binary: only into an .npy file.
InjectFormat inject_format_for(const std::string& out_path, std::optional<InjectFormat> asked);

// InputError (naming --rate, --taus, --format) for a rate beyond the DAC's half range, taus outside [1, 1e8] (or
// beyond 1e6 without force), or npy without an out_path; then writes the sequence.
InjectResult run_inject(const GyroConfig& config, const InjectOptions& options);

}  // namespace foglab
