// The injector as the gyro's processor sees it: sigma_delta_injector behind a 32-bit register port (docs/hardware.md,
// "Register map"). Synthesizable Verilog-2005, one clock domain. Word addresses:
//   0 CTRL     rw  bit 0 ENABLE, bit 1 TRACK_VPI; writing bit 8 = 1 clears the accumulator, step and code at that
//                  edge (CLEAR, reads 0)
//   1 WORD_LO  rw  rate word bits 31:0, held in a shadow until WORD_HI is written
//   2 WORD_HI  rw  rate word bits WORD_BITS-1:32 (reads sign-extended); the write commits {WORD_HI, WORD_LO} to the
//                  active word at its edge, so a 64-bit word changes atomically
//   3 CODE     r   DAC code
//   4 ACC      r   sigma-delta accumulator
//   5 REF      r   reference (V_pi trim) code
//   6 STEP     r   last step, sign-extended
//   7 ID       r   {8'h1D, DAC_BITS[7:0], FRAC_BITS[7:0], WORD_BITS[7:0]}
// A strobe at the edge of a WORD_HI write still uses the old word; a CTRL write's ENABLE applies from the next edge,
// its CLEAR at its own edge (over a strobe there). Reads are combinational from rd_addr. Needs FRAC_BITS = 32 and
// 32 < WORD_BITS <= 64.
module injector_regs #(
    parameter integer DAC_BITS = 16,
    parameter integer WORD_BITS = 48,
    parameter integer HAS_TRIM = 1,
    parameter integer TRIM_BITS = 32,
    parameter integer TRIM_FRAC = 30,
    parameter integer REF_BITS = 16
) (
    input wire clk,
    input wire strobe,
    input wire wr_en,
    input wire [2:0] wr_addr,
    input wire [31:0] wr_data,
    input wire [2:0] rd_addr,
    output reg [31:0] rd_data,
    input wire signed [TRIM_BITS-1:0] trim,
    output wire [DAC_BITS-1:0] dac_code,
    output wire [REF_BITS-1:0] ref_code,
    output wire step_valid
);
  localparam integer FRAC_BITS = 32;
  localparam integer HI_BITS = WORD_BITS - 32;
  localparam integer STEP_BITS = WORD_BITS - FRAC_BITS + 1;

  reg enable = 1'b0;
  reg track_vpi = 1'b0;
  reg [31:0] word_lo = 32'd0;
  reg signed [WORD_BITS-1:0] word = {WORD_BITS{1'b0}};
  wire clear = wr_en && wr_addr == 3'd0 && wr_data[8];
  wire signed [STEP_BITS-1:0] step;
  wire [FRAC_BITS-1:0] accumulator;

  always @(posedge clk) begin
    if (wr_en) begin
      case (wr_addr)
        3'd0: begin
          enable <= wr_data[0];
          track_vpi <= wr_data[1];
        end
        3'd1: word_lo <= wr_data;
        3'd2: word <= {wr_data[HI_BITS-1:0], word_lo};
        default: ;
      endcase
    end
  end

  sigma_delta_injector #(
      .DAC_BITS (DAC_BITS),
      .FRAC_BITS(FRAC_BITS),
      .WORD_BITS(WORD_BITS),
      .HAS_TRIM (HAS_TRIM),
      .TRIM_BITS(TRIM_BITS),
      .TRIM_FRAC(TRIM_FRAC),
      .REF_BITS (REF_BITS)
  ) core (
      .clk(clk),
      .strobe(strobe),
      .enable(enable),
      .clear(clear),
      .rate_word(word),
      .track_vpi(track_vpi),
      .trim(trim),
      .dac_code(dac_code),
      .step(step),
      .step_valid(step_valid),
      .accumulator(accumulator),
      .ref_code(ref_code)
  );

  // The word and the step sign-extended to 64 bits (signed operands extend by their sign); 63:32 and 31:0 read.
  /* verilator lint_off WIDTH */
  /* verilator lint_off UNUSEDSIGNAL */
  wire signed [63:0] word_ext = word;
  wire signed [63:0] step_ext = step;
  /* verilator lint_on UNUSEDSIGNAL */
  /* verilator lint_on WIDTH */
  always @(*) begin
    case (rd_addr)
      3'd0: rd_data = {30'd0, track_vpi, enable};
      3'd1: rd_data = word_lo;
      3'd2: rd_data = word_ext[63:32];
      3'd3: rd_data = {{(32 - DAC_BITS) {1'b0}}, dac_code};
      3'd4: rd_data = accumulator;
      3'd5: rd_data = {{(32 - REF_BITS) {1'b0}}, ref_code};
      3'd6: rd_data = step_ext[31:0];
      default: rd_data = {8'h1D, DAC_BITS[7:0], FRAC_BITS[7:0], WORD_BITS[7:0]};
    endcase
  end
endmodule
