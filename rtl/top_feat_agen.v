// Feature stream of the accelerator top (docs/arch.md "Accelerator top",
// "Phases and loop order"): the PRE phase's read requests for a row group
// and the position of each response.
//
// Requests: for every row n of the group (g0_i + n) and block b, the word of
// X_t and then (unless refresh_i) of X_{t-1}, at base + (g0 + n) KBLK + b.
// last_o marks the group's last request, row_o is the group row being
// requested and row_start_o says the next request is a row's first (the
// condensed row admission, rtl/top_row_admit.v, may hold it there).
// Responses come back in order: rsp_cur_o says the next response is an X_t
// word (it waits for its X_{t-1} partner), rsp_b_o its block and
// rsp_row_last_o whether the block is its lane's last of the row.
// restart_i (the phase's first cycle) rewinds both sides.
`include "specvla_params.vh"

module top_feat_agen #(
  parameter integer Lanes = `SPECVLA_LANES,
  parameter integer BidxW = `SPECVLA_BIDX_W
) (
  input  wire             clk_i,
  input  wire             rst_ni,
  input  wire             restart_i,
  input  wire             refresh_i,     // X_t only (one word per block)
  input  wire [BidxW-1:0] kblk_i,
  input  wire [BidxW-1:0] g0_i,          // first row of the group
  input  wire [BidxW-1:0] gn_i,          // rows of the group
  input  wire [31:0]      xcur_base_i,
  input  wire [31:0]      xprev_base_i,
  input  wire             req_fire_i,    // a request of this stream was taken
  input  wire             rsp_fire_i,    // a response of this stream was taken
  output wire [31:0]      addr_o,
  output wire             last_o,
  output wire [BidxW-1:0] row_o,
  output wire             row_start_o,
  output wire             rsp_cur_o,
  output wire [BidxW-1:0] rsp_b_o,
  output wire             rsp_row_last_o
);
  reg  [BidxW-1:0] ir_q, ib_q;  // request: row in group, block
  reg              isel_q;      // request: 0 X_t, 1 X_{t-1}
  reg              rsel_q;      // response: 0 X_t, 1 X_{t-1}
  reg  [BidxW-1:0] rb_q;        // response: block

  wire [31:0] kb32    = {{(32-BidxW){1'b0}}, kblk_i};
  wire [31:0] row     = {{(32-BidxW){1'b0}}, g0_i} + {{(32-BidxW){1'b0}}, ir_q};
  wire        blk_end = refresh_i || isel_q;   // this request is its block's last word
  wire        row_end = blk_end && (ib_q == kblk_i - 1'b1);
  assign addr_o         = (isel_q ? xprev_base_i : xcur_base_i) + row * kb32 + {{(32-BidxW){1'b0}}, ib_q};
  assign last_o         = row_end && (ir_q == gn_i - 1'b1);
  assign row_o          = ir_q;
  assign row_start_o    = (ib_q == {BidxW{1'b0}}) && !isel_q;
  assign rsp_cur_o      = !refresh_i && !rsel_q;
  assign rsp_b_o        = rb_q;
  assign rsp_row_last_o = ({{(32-BidxW){1'b0}}, rb_q} + Lanes >= kb32);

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
          end else ib_q <= ib_q + 1'b1;
        end
      end
      if (rsp_fire_i) begin
        if (rsp_cur_o) rsel_q <= 1'b1;
        else begin
          rsel_q <= 1'b0;
          rb_q   <= (rb_q == kblk_i - 1'b1) ? {BidxW{1'b0}} : rb_q + 1'b1;
        end
      end
    end
  end
endmodule
