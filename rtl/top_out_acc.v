// Output accumulation of the accelerator top (docs/numerics.md §10,
// docs/arch.md "Accelerator top").
//
// For every row result of the PE array (PePerLine accumulators dY, AccW bits
// each) it emits WPT = ceil(PePerLine / Slots) memory words of Y_t, Slots
// (= MemW / SlotW = 8) columns per word, column j*Slots + s in slot s:
//
//   Y_t = sat_YW( Y_{t-1} + (dY << dy_shift) )       computed in 64 bits
//
// Y_{t-1} comes from the matching words of a FIFO that the top fills with
// read responses (prefetched in output order); in a refresh frame
// (refresh_i = 1) Y_{t-1} = 0 and the FIFO is not used. A slot is Y_W bits
// sign-extended to SlotW; slots of columns >= PePerLine are written as 0.
`include "specvla_params.vh"

module top_out_acc #(
  parameter integer PePerLine = `SPECVLA_PE_PER_LINE,
  parameter integer AccW      = `SPECVLA_ACC_W,
  parameter integer MemW      = `SPECVLA_MEM_W,
  parameter integer YW        = `SPECVLA_Y_W,
  parameter integer SlotW     = `SPECVLA_Y_SLOT_W,
  parameter integer FDepth    = 8
) (
  input  wire                      clk_i,
  input  wire                      rst_ni,
  input  wire                      refresh_i,
  input  wire [3:0]                dy_shift_i,
  // Y_{t-1} words (read responses), always accepted while count_o < FDepth
  input  wire                      push_i,
  input  wire [MemW-1:0]           push_data_i,
  output wire [$clog2(FDepth+1)-1:0] count_o,
  // PE array row results
  input  wire                      pe_valid_i,
  output wire                      pe_ready_o,
  input  wire [PePerLine*AccW-1:0] pe_data_i,
  // Y_t words
  output wire                      wr_valid_o,
  input  wire                      wr_ready_i,
  output wire [MemW-1:0]           wr_data_o,
  output wire                      wr_last_o    // last word of the row result
);
  localparam integer Slots = MemW / SlotW;
  localparam integer Wpt   = (PePerLine + Slots - 1) / Slots;
  localparam integer JW    = (Wpt > 1) ? $clog2(Wpt) : 1;
  localparam integer CntW  = $clog2(FDepth + 1);
  localparam integer PtrW  = (FDepth > 1) ? $clog2(FDepth) : 1;
  localparam integer PadW  = Wpt * Slots * AccW;

  // ---- Y_{t-1} FIFO ----------------------------------------------------------
  reg [MemW-1:0] fifo [0:FDepth-1];
  reg [PtrW-1:0] wp_q, rp_q;
  reg [CntW-1:0] cnt_q;
  wire           pop = wr_valid_o & wr_ready_i & ~refresh_i;
  wire           push = push_i & (cnt_q < FDepth[CntW-1:0]);
  always @(posedge clk_i) begin
    if (push) fifo[wp_q] <= push_data_i;
  end
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wp_q  <= {PtrW{1'b0}};
      rp_q  <= {PtrW{1'b0}};
      cnt_q <= {CntW{1'b0}};
    end else begin
      if (push) wp_q <= (wp_q == FDepth[PtrW-1:0] - 1'b1) ? {PtrW{1'b0}} : wp_q + 1'b1;
      if (pop)  rp_q <= (rp_q == FDepth[PtrW-1:0] - 1'b1) ? {PtrW{1'b0}} : rp_q + 1'b1;
      if (push && !pop) cnt_q <= cnt_q + 1'b1;
      else if (pop && !push) cnt_q <= cnt_q - 1'b1;
    end
  end
  assign count_o = cnt_q;
  wire [MemW-1:0] yprev = refresh_i ? {MemW{1'b0}} : fifo[rp_q];

  // ---- Word counter -----------------------------------------------------------
  reg [JW-1:0] j_q;
  wire         last = (j_q == Wpt[JW-1:0] - 1'b1);
  wire         fire = wr_valid_o & wr_ready_i;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) j_q <= {JW{1'b0}};
    else if (fire) j_q <= last ? {JW{1'b0}} : j_q + 1'b1;
  end
  assign wr_valid_o = pe_valid_i & (refresh_i | (cnt_q != {CntW{1'b0}}));
  assign pe_ready_o = fire & last;
  assign wr_last_o  = last;

  // ---- Accumulate and saturate -------------------------------------------------
  wire [PadW-1:0] padded  = {{(PadW - PePerLine*AccW){1'b0}}, pe_data_i};
  wire [PadW-1:0] shifted = padded >> ({{(32-JW){1'b0}}, j_q} * (Slots * AccW));
  localparam signed [63:0] YMax = (64'sd1 <<< (YW - 1)) - 64'sd1;
  localparam signed [63:0] YMin = -(64'sd1 <<< (YW - 1));

  reg [MemW-1:0] out;
  reg signed [63:0] a64, y64, sum;
  integer s;
  always @* begin
    out = {MemW{1'b0}};
    for (s = 0; s < Slots; s = s + 1) begin
      a64 = {{(64-AccW){shifted[s*AccW + AccW - 1]}}, shifted[s*AccW +: AccW]};
      y64 = {{(64-YW){yprev[s*SlotW + YW - 1]}}, yprev[s*SlotW +: YW]};
      sum = y64 + (a64 <<< dy_shift_i);
      if (sum > YMax) sum = YMax;
      if (sum < YMin) sum = YMin;
      if ({{(32-JW){1'b0}}, j_q} * Slots + s < PePerLine)
        out[s*SlotW +: SlotW] = {{(SlotW-YW){sum[YW-1]}}, sum[YW-1:0]};
    end
  end
  assign wr_data_o = out;

  /* verilator lint_off UNUSED */
  wire unused_hi = ^yprev;  // bits above Y_W of each slot are sign copies
  /* verilator lint_on UNUSED */

`ifdef SPECVLA_FORMAL
  // FIFO and output-handshake invariants, proven by formal/formal.py (Yosys SAT
  // k-induction from reset). Environment assumption: while a Y_t word is
  // stalled the PE array holds its row result and the top its configuration.
  reg                      f_stall_q;
  reg [MemW:0]             f_wr_q;
  reg [PePerLine*AccW+4:0] f_in_q;
  wire [PePerLine*AccW+4:0] f_in = {refresh_i, dy_shift_i, pe_data_i};
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) f_stall_q <= 1'b0;
    else         f_stall_q <= wr_valid_o & ~wr_ready_i;
  end
  always @(posedge clk_i) begin
    f_wr_q <= {wr_last_o, wr_data_o};
    f_in_q <= f_in;
  end
  wire [PtrW:0] f_dist = (wp_q >= rp_q) ? {1'b0, wp_q} - {1'b0, rp_q}
                                        : {1'b0, wp_q} + FDepth[PtrW:0] - {1'b0, rp_q};
  always @* begin
    if (f_stall_q) assume (pe_valid_i && f_in == f_in_q);
    assert (cnt_q <= FDepth[CntW-1:0]);
    assert (wp_q < FDepth[PtrW-1:0] && rp_q < FDepth[PtrW-1:0]);
    assert ({{(CntW > PtrW + 1 ? CntW - PtrW - 1 : 0){1'b0}}, f_dist} ==
            ((cnt_q == FDepth[CntW-1:0]) ? {CntW{1'b0}} : cnt_q));
    assert (!(pop && cnt_q == {CntW{1'b0}}));        // no FIFO underflow
    assert (j_q <= Wpt[JW-1:0] - 1'b1);               // word index inside the row
    if (pe_ready_o) assert (fire && wr_last_o);       // a row leaves with its last word
    if (f_stall_q) assert (wr_valid_o && {wr_last_o, wr_data_o} == f_wr_q);
  end
`endif

`ifdef SPECVLA_ASSERT
  always @(posedge clk_i) begin
    if (push_i && cnt_q >= FDepth[CntW-1:0]) $error("top_out_acc: Y_{t-1} FIFO overflow");
  end
`endif
endmodule
