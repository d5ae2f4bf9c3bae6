// Small sequential block for the flow's gate-level equivalence self-test:
// an 8-bit loadable up/down counter with enable, an adder and a comparator.
module synth_tiny_counter #(
  parameter integer Width = 8
) (
  input  wire             clk_i,
  input  wire             rst_ni,
  input  wire             en_i,
  input  wire             load_i,
  input  wire             up_i,
  input  wire [Width-1:0] load_val_i,
  input  wire [Width-1:0] add_i,
  output wire [Width-1:0] cnt_o,
  output wire [Width:0]   sum_o,
  output wire             ge_o
);
  reg [Width-1:0] cnt_q;
  reg [Width-1:0] cnt_d;
  always @* begin
    cnt_d = cnt_q;
    if (load_i)    cnt_d = load_val_i;
    else if (en_i) cnt_d = up_i ? cnt_q + 1'b1 : cnt_q - 1'b1;
  end
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) cnt_q <= {Width{1'b0}};
    else         cnt_q <= cnt_d;
  end
  assign cnt_o = cnt_q;
  assign sum_o = {1'b0, cnt_q} + {1'b0, add_i};
  assign ge_o  = (cnt_q >= add_i);
endmodule
