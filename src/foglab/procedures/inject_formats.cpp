#include "foglab/procedures/inject_formats.hpp"

#include <fmt/format.h>

#include "foglab/stimulus/sigma_delta_injector.hpp"

namespace foglab {
namespace {

// One sentence of what the file holds, for every commented header.
std::string describe(const InjectSequenceInfo& s, std::string_view holds) {
  return fmt::format(
      "foglab inject: {} at {} ({:.9g} LSB per tau), {} taus: {}. Rate word {} ({} fraction bits); the step "
      "sequence repeats every {} taus; accumulator start {}. Generated; do not edit.",
      s.gyro, s.rate_label, s.lsb_per_tau, s.taus, holds, s.rate_word, SigmaDeltaInjector::kFractionBits,
      s.period_taus, s.accumulator_start);
}

}  // namespace

std::string inject_header(InjectFormat format, const InjectSequenceInfo& s) {
  switch (format) {
    case InjectFormat::kCsv: return "tau,step_lsb,dac_code\n";
    case InjectFormat::kHex:
    case InjectFormat::kNpy: return "";
    case InjectFormat::kMem:
      return "// " + describe(s, fmt::format("the injector DAC's {}-bit code after each tau, for $readmemh", s.ramp_bits)) +
             "\n";
    case InjectFormat::kC:
      return fmt::format(
          "/* {} */\n#include <stdint.h>\n#define FOGLAB_INJECT_RATE_WORD INT64_C({})  /* LSB per tau, {} fraction "
          "bits */\n#define FOGLAB_INJECT_TAUS {}\n#define FOGLAB_INJECT_PERIOD_TAUS INT64_C({})\n"
          "static const int32_t foglab_inject_steps_lsb[FOGLAB_INJECT_TAUS] = {{\n",
          describe(s, "the step of each tau in DAC LSB"), s.rate_word, SigmaDeltaInjector::kFractionBits, s.taus,
          s.period_taus);
    case InjectFormat::kVhdl:
      // 64-bit constants as hex literals: VHDL's integer holds 32 bits only.
      return fmt::format(
          "-- {}\nlibrary ieee;\nuse ieee.numeric_std.all;\n\npackage foglab_inject_pkg is\n"
          "  constant FOGLAB_INJECT_RATE_WORD : signed(63 downto 0) := signed'(x\"{:016x}\");\n"
          "  constant FOGLAB_INJECT_TAUS : natural := {};\n"
          "  constant FOGLAB_INJECT_PERIOD_TAUS : unsigned(63 downto 0) := unsigned'(x\"{:016x}\");\n"
          "  type foglab_inject_codes_t is array (0 to {}) of unsigned({} downto 0);\n"
          "  constant FOGLAB_INJECT_CODES : foglab_inject_codes_t := (\n",
          describe(s, fmt::format("the injector DAC's {}-bit code after each tau", s.ramp_bits)),
          static_cast<std::uint64_t>(s.rate_word), s.taus, static_cast<std::uint64_t>(s.period_taus), s.taus - 1,
          s.ramp_bits - 1);
    case InjectFormat::kSv:
      return fmt::format(
          "// {}\npackage foglab_inject_pkg;\n  localparam longint FOGLAB_INJECT_RATE_WORD = {}64'sd{};\n"
          "  localparam int FOGLAB_INJECT_TAUS = {};\n  localparam longint FOGLAB_INJECT_PERIOD_TAUS = {};\n"
          "  localparam logic [{}:0] FOGLAB_INJECT_CODES [{}] = '{{\n",
          describe(s, fmt::format("the injector DAC's {}-bit code after each tau", s.ramp_bits)),
          s.rate_word < 0 ? "-" : "", s.rate_word < 0 ? -s.rate_word : s.rate_word, s.taus, s.period_taus,
          s.ramp_bits - 1, s.taus);
  }
  return "";
}

void append_inject_row(InjectFormat format, const InjectSequenceInfo& s, std::int64_t i, std::int64_t step,
                       std::uint64_t code, std::string& body) {
  const int digits = (s.ramp_bits + 3) / 4;
  const bool last = i + 1 == s.taus;
  const char* wrap = (i + 1) % 16 ? " " : "\n    ";
  switch (format) {
    case InjectFormat::kCsv: body += fmt::format("{},{},{}\n", i, step, code); break;
    case InjectFormat::kHex:
    case InjectFormat::kMem: body += fmt::format("{:0{}x}\n", code, digits); break;
    case InjectFormat::kC: body += fmt::format("{}{}", step, last ? "\n" : ((i + 1) % 32 ? "," : ",\n")); break;
    case InjectFormat::kVhdl:
      // A one-element aggregate needs its index named.
      body += fmt::format("{}to_unsigned({}, {}){}", i == 0 ? (s.taus == 1 ? "    0 => " : "    ") : "", code, s.ramp_bits,
                          last ? "" : std::string(",") + wrap);
      break;
    case InjectFormat::kSv:
      body += fmt::format("{}{}'h{:0{}x}{}", i == 0 ? "    " : "", s.ramp_bits, code, digits,
                          last ? "" : std::string(",") + wrap);
      break;
    case InjectFormat::kNpy: break;
  }
}

std::string inject_footer(InjectFormat format) {
  switch (format) {
    case InjectFormat::kC: return "};\n";
    case InjectFormat::kVhdl: return "\n  );\nend package foglab_inject_pkg;\n";
    case InjectFormat::kSv: return "\n  };\nendpackage\n";
    default: return "";
  }
}

}  // namespace foglab
