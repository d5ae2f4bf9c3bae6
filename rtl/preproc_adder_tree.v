// Combinational balanced adder tree: sums NumIn unsigned operands of InW bits
// into one OutW-bit result in log2(NumIn) levels of pairwise adders. Used by the
// label generator of preproc_lane (numerics.md §3); the lane splits its 5-level
// tree into two of these with a pipeline register between them.
//
// The reduction is written as an in-place loop over levels: at the level with w
// pairs, t[i] = t[2i] + t[2i+1] for i < w (w = NumIn/2, NumIn/4, ..., 1), which
// unrolls into NumIn-1 two-input adders arranged as a balanced tree.
module preproc_adder_tree #(
  parameter integer NumIn = 8,   // power of two, >= 2
  parameter integer InW   = 16,
  parameter integer OutW  = 19   // > InW and >= InW + log2(NumIn): no overflow
) (
  input  wire [NumIn*InW-1:0] in_i,
  output reg  [OutW-1:0]      sum_o
);
  reg [NumIn*OutW-1:0] t;  // t[i] is t[i*OutW +: OutW]
  integer i;
  integer w;

  always @* begin
    for (i = 0; i < NumIn; i = i + 1) t[i*OutW +: OutW] = {{(OutW - InW){1'b0}}, in_i[i*InW +: InW]};
    for (w = NumIn / 2; w >= 1; w = w / 2) begin
      for (i = 0; i < w; i = i + 1) t[i*OutW +: OutW] = t[2*i*OutW +: OutW] + t[(2*i + 1)*OutW +: OutW];
    end
    sum_o = t[0 +: OutW];
  end

`ifdef SPECVLA_ASSERT
  initial begin
    if (NumIn < 2 || (NumIn & (NumIn - 1)) != 0) $error("preproc_adder_tree: NumIn must be a power of two >= 2");
    if (OutW <= InW) $error("preproc_adder_tree: OutW must exceed InW");
  end
`endif
endmodule
