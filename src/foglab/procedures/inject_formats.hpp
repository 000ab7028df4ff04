// The text formats of `foglab inject` (procedures/injector_sequence.hpp), and what each holds:
//   csv   tau,step_lsb,dac_code: every tau's step and the injector DAC's code after it
//   hex   the DAC code after each tau, one hex word a line, nothing else ($readmemh in Verilog)
//   mem   the same DAC codes for $readmemh, after a // comment header saying what they are
//   c     a C header: the steps (int32_t foglab_inject_steps_lsb[]) with the rate word and tau count as macros
//   vhdl  a VHDL package: the DAC codes as a constant array of unsigned(N-1 downto 0), the rate word, the period
//   sv    a SystemVerilog package: the same DAC codes as a localparam array, the rate word, the period
// A header (csv's column names, the comments) names the gyro, the rate with its unit, the taus and the sequence's
// exact period.
#pragma once

#include <cstdint>
#include <string>

#include "foglab/procedures/injector_sequence.hpp"

namespace foglab {

// What a header says about the sequence.
struct InjectSequenceInfo {
  std::string gyro;
  std::string rate_label;  // the request with its unit: "0.03deg/h"
  double lsb_per_tau = 0.0;
  std::int64_t rate_word = 0;
  std::int64_t taus = 0;
  std::int64_t period_taus = 0;
  int ramp_bits = 0;
  std::string accumulator_start;
};

// The text before the first row, one row (tau i, its step and the DAC code after it), and the text after the last.
std::string inject_header(InjectFormat format, const InjectSequenceInfo& info);
void append_inject_row(InjectFormat format, const InjectSequenceInfo& info, std::int64_t i, std::int64_t step,
                       std::uint64_t code, std::string& body);
std::string inject_footer(InjectFormat format);

}  // namespace foglab
