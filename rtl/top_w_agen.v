// Weight stream of the accelerator top (docs/arch.md "Accelerator top"): the
// WLOAD phase's read requests for one tile (KBLK x PePerLine words, column m
// block b at base + m KBLK + b, columns of the tile in order) and the
// weight-buffer position of each response (block, PE of the tile). last_o
// marks the tile's last request, issued_o says every request has been
// taken, done_o says every response has been written. restart_i (the phase's first cycle) rewinds both sides.
`include "specvla_params.vh"

module top_w_agen #(
  parameter integer BidxW = `SPECVLA_BIDX_W,
  parameter integer TileW = 12
) (
  input  wire             clk_i,
  input  wire             rst_ni,
  input  wire             restart_i,
  input  wire [BidxW-1:0] kblk_i,
  input  wire [TileW-1:0] tile_i,
  input  wire [31:0]      words_i,      // KBLK x PePerLine: words of one tile
  input  wire [31:0]      w_base_i,
  input  wire             req_fire_i,
  input  wire             rsp_fire_i,
  output wire [31:0]      addr_o,
  output wire             last_o,
  output wire             issued_o,
  output wire [BidxW-1:0] wr_bidx_o,
  output wire [7:0]       wr_pe_o,
  output wire             done_o
);
  reg [31:0]      wi_q;      // request: word in the tile
  reg [31:0]      wn_q;      // responses written
  reg [7:0]       wp_q;      // response: PE (column) of the tile
  reg [BidxW-1:0] wb_q;      // response: block

  assign addr_o    = w_base_i + {{(32-TileW){1'b0}}, tile_i} * words_i + wi_q;
  assign last_o    = (wi_q + 32'd1 == words_i);
  assign issued_o  = (wi_q == words_i);
  assign wr_bidx_o = wb_q;
  assign wr_pe_o   = wp_q;
  assign done_o    = (wn_q == words_i);

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wi_q <= 32'd0;  wn_q <= 32'd0;  wp_q <= 8'd0;  wb_q <= {BidxW{1'b0}};
    end else if (restart_i) begin
      wi_q <= 32'd0;  wn_q <= 32'd0;  wp_q <= 8'd0;  wb_q <= {BidxW{1'b0}};
    end else begin
      if (req_fire_i) wi_q <= wi_q + 32'd1;
      if (rsp_fire_i) begin
        wn_q <= wn_q + 32'd1;
        if (wb_q == kblk_i - 1'b1) begin
          wb_q <= {BidxW{1'b0}};
          wp_q <= wp_q + 8'd1;
        end else wb_q <= wb_q + 1'b1;
      end
    end
  end
endmodule
