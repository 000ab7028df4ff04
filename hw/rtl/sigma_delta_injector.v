// The simulated-rate injector's step generator and DAC code register (PHYSICS.md section 8), bit for bit the C++
// model of src/foglab/stimulus/sigma_delta_injector.hpp (SigmaDeltaInjector, InjectorDac, InjectorReference).
// Synthesizable Verilog-2005; one clock domain; every register changes only at a rising edge of clk.
//
// At a rising edge with strobe = 1 (one cycle per transit time tau) and enable = 1, clear = 0:
//   W      = rate_word, signed, WORD_BITS bits, FRAC_BITS of them fractional (DAC LSB per tau)
//   q      = floor(W / 2^F)                            rate_word[WORD_BITS-1:F], signed
//   sum    = a + (W mod 2^F)                           F+1 bits
//   a     <= sum mod 2^F;   carry = sum >= 2^F
//   step  <= q + carry                                  signed, WORD_BITS - F + 1 bits
//   code  <= (code + step) mod 2^N                      N = DAC_BITS, the C++ InjectorDac's wrap
//   step_valid <= 1 (0 at every other edge)
// enable = 0 at a strobe: a, step and code hold (the C++ model is not stepped). clear = 1 at any edge: a, step and code
// go to 0, synchronously, before any strobe of the same edge (the C++ reset()); the rate word is not touched.
// V_pi tracking trim (HAS_TRIM = 1): the injector DAC's reference code, updated at each strobe,
//   ref <= clamp(2^(R-1) + floor(t / 2^(TRIM_FRAC-R+1)), 0, 2^R - 1)   when track_vpi, else 2^(R-1)
// i.e. the full scale (1 + t 2^-TRIM_FRAC) times its nominal mid-scale reference, R = REF_BITS, t the gyro gain
// loop's signed trim; with HAS_TRIM = 0 ref is the constant 2^(R-1). Initial state (after clear): a = code = step = 0.
module sigma_delta_injector #(
    parameter integer DAC_BITS = 16,
    parameter integer FRAC_BITS = 32,
    parameter integer WORD_BITS = 48,
    parameter integer HAS_TRIM = 1,
    parameter integer TRIM_BITS = 32,
    parameter integer TRIM_FRAC = 30,
    parameter integer REF_BITS = 16
) (
    input wire clk,
    input wire strobe,
    input wire enable,
    input wire clear,
    input wire signed [WORD_BITS-1:0] rate_word,
    input wire track_vpi,
    input wire signed [TRIM_BITS-1:0] trim,
    output reg [DAC_BITS-1:0] dac_code,
    output reg signed [WORD_BITS-FRAC_BITS:0] step,
    output reg step_valid,
    output reg [FRAC_BITS-1:0] accumulator,
    output reg [REF_BITS-1:0] ref_code
);
  localparam integer WHOLE_BITS = WORD_BITS - FRAC_BITS;
  localparam integer STEP_BITS = WHOLE_BITS + 1;
  // The step sign-extended to at least N bits: its low N bits are what the code adds (mod 2^N).
  localparam integer EXT_BITS = STEP_BITS > DAC_BITS ? STEP_BITS : DAC_BITS;
  localparam [REF_BITS-1:0] REF_NOMINAL = {1'b1, {(REF_BITS - 1) {1'b0}}};
  localparam integer TRIM_SHIFT = TRIM_FRAC - REF_BITS + 1;

  wire [FRAC_BITS:0] sum = {1'b0, accumulator} + {1'b0, rate_word[FRAC_BITS-1:0]};
  wire signed [STEP_BITS-1:0] whole = {rate_word[WORD_BITS-1], rate_word[WORD_BITS-1:FRAC_BITS]};
  wire signed [STEP_BITS-1:0] step_next = whole + $signed({{(STEP_BITS - 1) {1'b0}}, sum[FRAC_BITS]});
  /* verilator lint_off WIDTH */
  /* verilator lint_off UNUSEDSIGNAL */
  wire signed [EXT_BITS-1:0] step_ext = step_next;  // a signed operand extends by its sign
  /* verilator lint_on UNUSEDSIGNAL */
  /* verilator lint_on WIDTH */
  wire [DAC_BITS-1:0] code_next = dac_code + step_ext[DAC_BITS-1:0];

  always @(posedge clk) begin
    step_valid <= 1'b0;
    if (clear) begin
      accumulator <= {FRAC_BITS{1'b0}};
      dac_code <= {DAC_BITS{1'b0}};
      step <= {STEP_BITS{1'b0}};
    end else if (strobe && enable) begin
      accumulator <= sum[FRAC_BITS-1:0];
      step <= step_next;
      dac_code <= code_next;
      step_valid <= 1'b1;
    end
  end

  generate
    if (HAS_TRIM != 0) begin : g_trim
      // floor(t / 2^TRIM_SHIFT) in REF_BITS + 2 bits, then the nominal added and the result clamped.
      localparam integer WIDE = TRIM_BITS + 2;
      wire signed [WIDE-1:0] t_wide = {{2{trim[TRIM_BITS-1]}}, trim};
      wire signed [WIDE-1:0] shifted = t_wide >>> TRIM_SHIFT;
      wire signed [WIDE-1:0] ref_wide = shifted + $signed({{(WIDE - REF_BITS) {1'b0}}, REF_NOMINAL});
      wire signed [WIDE-1:0] ref_max = $signed({{(WIDE - REF_BITS) {1'b0}}, {REF_BITS{1'b1}}});
      wire [REF_BITS-1:0] ref_clamped = ref_wide < 0 ? {REF_BITS{1'b0}} :
                                        ref_wide > ref_max ? {REF_BITS{1'b1}} : ref_wide[REF_BITS-1:0];
      always @(posedge clk) begin
        if (strobe) ref_code <= track_vpi ? ref_clamped : REF_NOMINAL;
      end
    end else begin : g_no_trim
      /* verilator lint_off UNUSEDSIGNAL */
      wire unused_trim = track_vpi ^ (^trim);
      /* verilator lint_on UNUSEDSIGNAL */
      always @(posedge clk) ref_code <= REF_NOMINAL;
    end
  endgenerate

  initial begin
    // Simulation and FPGA power-up state; an ASIC relies on clear.
    accumulator = {FRAC_BITS{1'b0}};
    dac_code = {DAC_BITS{1'b0}};
    step = {STEP_BITS{1'b0}};
    step_valid = 1'b0;
    ref_code = REF_NOMINAL;
  end
endmodule
