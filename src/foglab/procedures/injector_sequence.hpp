// `inject`: the injector's step sequence for an FPGA or a test bench (stimulus/sigma_delta_injector.hpp). Over the
// n taus, m steps are q + 1 LSB and the others q LSB; the achieved rate (q n + m) / n Omega_LSB lies within
// Omega_LSB / n of the request.
//   csv  tau,step_lsb,dac_code          hex  one DAC code per line ($readmemh)          c  a header with the steps
//   npy  the csv's columns as a structured array of int64 (io/trace_writer.hpp)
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

enum class InjectFormat { kCsv, kHex, kC, kNpy };
inline constexpr std::array kInjectFormatNames{
    std::pair{std::string_view("csv"), InjectFormat::kCsv}, std::pair{std::string_view("hex"), InjectFormat::kHex},
    std::pair{std::string_view("c"), InjectFormat::kC}, std::pair{std::string_view("npy"), InjectFormat::kNpy}};
constexpr EnumNames<InjectFormat> enum_names(InjectFormat) { return kInjectFormatNames; }

struct InjectOptions {
  double rate_rad_per_s = 0.0;
  std::int64_t taus = 0;
  InjectFormat format = InjectFormat::kCsv;
  std::string out_path;    // written atomically; "" sends the text to `text` (npy needs a file)
  std::string rate_label;  // the request as the user wrote it, for the C header's comment ("" : in deg/h)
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
    v("format", format, {});
    if (!out_path.empty()) v("out", out_path, {.doc = "written to", .summary = true});
  }
};

// The format to write: out_path's extension decides when it names one (.csv, .npy; .hex and .mem for $readmemh; .h
// and .c), and an `asked` format that differs is refused (InputError "--format F: --out P names the G format");
// another extension (or no file) takes `asked`, else csv. npy is binary: only into an .npy file.
InjectFormat inject_format_for(const std::string& out_path, std::optional<InjectFormat> asked);

// InputError (naming --rate, --taus, --format) for a rate beyond the DAC's half range, taus outside [1, 1e8], or
// npy without an out_path; then writes the sequence.
InjectResult run_inject(const GyroConfig& config, const InjectOptions& options);

}  // namespace foglab
