// Tiny block whose mapped cell count is known by hand (synth flow self-test).
// 4 registered XORs with asynchronous reset, one NAND, one 2:1 mux of 4 bits.
// Hand count (docs/synth.md "Self-tests"): 4 DFFR_X1, 4 XOR2_X1, 1 NAND2_X1,
// 4 MUX2_X1 = 13 cells, 4*5.320 + 4*1.596 + 0.798 + 4*1.862 = 35.91 um^2.
module synth_tiny_known (
  input  wire       clk_i,
  input  wire       rst_ni,
  input  wire [3:0] a_i,
  input  wire [3:0] b_i,
  input  wire       c_i,
  input  wire       d_i,
  input  wire       sel_i,
  input  wire [3:0] m0_i,
  input  wire [3:0] m1_i,
  output wire [3:0] x_o,
  output wire       n_o,
  output wire [3:0] m_o
);
  reg [3:0] x_q;
  wire [3:0] x_d = a_i ^ b_i;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) x_q <= 4'd0;
    else         x_q <= x_d;
  end
  assign x_o = x_q;
  assign n_o = ~(c_i & d_i);
  assign m_o = sel_i ? m1_i : m0_i;
endmodule
