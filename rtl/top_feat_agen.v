// Feature stream of the accelerator top (docs/arch.md "Accelerator top",
// "Memory port", "Phases and loop order"): the PRE phase's read requests for a
// row group and the position of each response.
//
// Requests: for every row n of the group (g0_i + n) and every run of Words
// consecutive blocks b .. b + len - 1 (len = min(Words, KBLK - b)), the X_t
// words and then (unless refresh_i) the X_{t-1} words, at
// base + (g0 + n) KBLK + b, len_o words. last_o marks the group's last
// request, row_o is the group row being requested and row_start_o says the
// next request is a row's first (the condensed row admission,
// rtl/top_row_admit.v, may hold it there).
// Responses come back in order: rsp_cur_o says the next response holds X_t
// words (they wait for their X_{t-1} partners), rsp_b_o is its first block and
// rsp_len_o its words. restart_i (the phase's first cycle) rewinds both sides.
`include "specvla_params.vh"

module top_feat_agen #(
  parameter integer Words = 1,              // PortWords: blocks per request
  parameter integer LenW  = 1,              // $clog2(Words + 1)
  parameter integer BidxW = `SPECVLA_BIDX_W
) (
  input  wire             clk_i,
  input  wire             rst_ni,
  input  wire             restart_i,
  input  wire             refresh_i,     // X_t only (one request per run of blocks)
  input  wire [BidxW-1:0] kblk_i,
  input  wire [BidxW-1:0] g0_i,          // first row of the group
  input  wire [BidxW-1:0] gn_i,          // rows of the group
  input  wire [31:0]      xcur_base_i,
  input  wire [31:0]      xprev_base_i,
  input  wire             req_fire_i,    // a request of this stream was taken
  input  wire             rsp_fire_i,    // a response of this stream was taken
  output wire [31:0]      addr_o,
  output wire [LenW-1:0]  len_o,
  output wire             last_o,
  output wire [BidxW-1:0] row_o,
  output wire             row_start_o,
  output wire             rsp_cur_o,
  output wire [BidxW-1:0] rsp_b_o,
  output wire [LenW-1:0]  rsp_len_o
);
  localparam [31:0] Words32 = Words;
  reg  [BidxW-1:0] ir_q, ib_q;  // request: row in group, first block
  reg              isel_q;      // request: 0 X_t, 1 X_{t-1}
  reg              rsel_q;      // response: 0 X_t, 1 X_{t-1}
  reg  [BidxW-1:0] rb_q;        // response: first block

  wire [31:0] kb32    = {{(32-BidxW){1'b0}}, kblk_i};
  wire [31:0] ileft   = kb32 - {{(32-BidxW){1'b0}}, ib_q};   // blocks of the row from ib_q
  wire [31:0] rleft   = kb32 - {{(32-BidxW){1'b0}}, rb_q};
  wire [31:0] ilen    = (ileft < Words32) ? ileft : Words32;
  wire [31:0] rlen    = (rleft < Words32) ? rleft : Words32;
  wire [31:0] row     = {{(32-BidxW){1'b0}}, g0_i} + {{(32-BidxW){1'b0}}, ir_q};
  wire        blk_end = refresh_i || isel_q;   // this request is its run's last
  wire        row_end = blk_end && (ileft <= Words32);
  assign addr_o      = (isel_q ? xprev_base_i : xcur_base_i) + row * kb32 + {{(32-BidxW){1'b0}}, ib_q};
  assign len_o       = ilen[LenW-1:0];
  assign last_o      = row_end && (ir_q == gn_i - 1'b1);
  assign row_o       = ir_q;
  assign row_start_o = (ib_q == {BidxW{1'b0}}) && !isel_q;
  assign rsp_cur_o   = !refresh_i && !rsel_q;
  assign rsp_b_o     = rb_q;
  assign rsp_len_o   = rlen[LenW-1:0];
  /* verilator lint_off UNUSED */
  wire unused_len = ^{ilen[31:LenW], rlen[31:LenW]};   // len <= Words < 2^LenW
  /* verilator lint_on UNUSED */

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ir_q <= {BidxW{1'b0}};  ib_q <= {BidxW{1'b0}};  isel_q <= 1'b0;
      rsel_q <= 1'b0;  rb_q <= {BidxW{1'b0}};
    end else if (restart_i) begin
      ir_q <= {BidxW{1'b0}};  ib_q <= {BidxW{1'b0}};  isel_q <= 1'b0;
      rsel_q <= 1'b0;  rb_q <= {BidxW{1'b0}};
    end else begin
      if (req_fire_i) begin
        isel_q <= !blk_end;
        if (blk_end) begin
          if (row_end) begin
            ib_q <= {BidxW{1'b0}};
            ir_q <= ir_q + 1'b1;
          end else ib_q <= ib_q + Words32[BidxW-1:0];
        end
      end
      if (rsp_fire_i) begin
        if (rsp_cur_o) rsel_q <= 1'b1;
        else begin
          rsel_q <= 1'b0;
          rb_q   <= (rleft <= Words32) ? {BidxW{1'b0}} : rb_q + Words32[BidxW-1:0];
        end
      end
    end
  end
endmodule
