// Row admission of the accelerator top's preprocessing phase (docs/arch.md
// "Condensed row groups").
//
// Per lane it counts the rows the preprocessing has closed (a beat with
// row_last written into the block buffer, or a marker the buffer folded into
// the row's last entry, wr_ride_i) and the block-buffer entries those closed
// rows occupy. With CTRL.CONDENSED the top starts a row's feature
// requests only while every enabled lane can hold its closed rows, the rows
// already requested but not closed (at their worst case of row_beats_i
// entries) and one more row at its worst case (fit_o); when a row does not
// fit even after every requested row has closed (closed_o), the group ends
// there. A group thus holds as many rows as the condensed beats allow,
// instead of the all-high worst case of GRP_ROWS. The counters are registers:
// a beat written in cycle c is seen from cycle c + 1.
`include "specvla_params.vh"

module top_row_admit #(
  parameter integer Lanes = `SPECVLA_LANES,
  parameter integer Depth = `SPECVLA_BB_DEPTH,   // block buffer entries per lane
  parameter integer BidxW = `SPECVLA_BIDX_W
) (
  input  wire             clk_i,
  input  wire             rst_ni,
  input  wire             clear_i,        // first cycle of a group's PRE: counters to 0
  input  wire [Lanes-1:0] wr_valid_i,     // a beat enters lane l's block buffer
  input  wire [Lanes-1:0] wr_row_last_i,  //   and it closes a row
  input  wire [Lanes-1:0] wr_ride_i,      //   a marker folded into the last entry: no entry of its own
  input  wire [Lanes-1:0] line_en_i,      // lanes that receive blocks
  input  wire [BidxW-1:0] rows_i,         // rows of the group requested so far
  input  wire [BidxW-1:0] gn_i,           // rows of the group
  input  wire [31:0]      row_beats_i,    // worst-case entries of one row in one lane (2 ceil(KBLK / Lanes))
  output wire             fit_o,          // one more row fits every enabled lane in the worst case
  output wire             closed_o,       // every enabled lane closed rows_i rows
  output wire             done_o          // every enabled lane closed gn_i rows
);
  localparam integer CW = 40;  // (rows_i + 1) x row_beats_i < 2^17 x 2^17 never overflows
  localparam [31:0] Depth32 = Depth;

  wire [Lanes-1:0] fit_l, closed_l, done_l;
  genvar l;
  generate
    for (l = 0; l < Lanes; l = l + 1) begin : g_lane
      reg [BidxW-1:0] rows_q;  // rows closed
      reg [31:0]      wn_q;    // entries written
      reg [31:0]      cb_q;    // entries of the closed rows
      always @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) begin
          rows_q <= {BidxW{1'b0}};
          wn_q   <= 32'd0;
          cb_q   <= 32'd0;
        end else if (clear_i) begin
          rows_q <= {BidxW{1'b0}};
          wn_q   <= 32'd0;
          cb_q   <= 32'd0;
        end else if (wr_valid_i[l]) begin
          if (!wr_ride_i[l]) wn_q <= wn_q + 32'd1;
          if (wr_row_last_i[l]) begin
            rows_q <= rows_q + 1'b1;
            cb_q   <= wr_ride_i[l] ? wn_q : wn_q + 32'd1;
          end
        end
      end
      // rows requested and not closed, plus the next one, at the worst case
      wire [CW-1:0] open_rows = {{(CW-BidxW){1'b0}}, rows_i} - {{(CW-BidxW){1'b0}}, rows_q} + 1'b1;
      wire [CW-1:0] need      = {8'd0, cb_q} + open_rows * {8'd0, row_beats_i};
      assign fit_l[l]    = !line_en_i[l] || (need[CW-1:32] == 8'd0 && need[31:0] <= Depth32);
      assign closed_l[l] = !line_en_i[l] || (rows_q == rows_i);
      assign done_l[l]   = !line_en_i[l] || (rows_q == gn_i);
`ifdef SPECVLA_ASSERT
      always @(posedge clk_i) begin
        if (cb_q > wn_q) $error("top_row_admit: lane %0d closed entries beyond the written ones", l);
      end
`endif
    end
  endgenerate
  assign fit_o    = &fit_l;
  assign closed_o = &closed_l;
  assign done_o   = &done_l;
endmodule
