// Phase control of the accelerator top (docs/arch.md "Accelerator top", "Loop
// order and overlap"): the sequence of PRE / WLOAD / COMP phases of one layer,
// the current row group (g0, gn) and tile, and the weight double buffer.
//
//   group outer (tile_outer_i = 0): per group PRE, then per tile WLOAD + COMP
//   tile outer  (tile_outer_i = 1): per tile WLOAD, then per group PRE + COMP
//     (PRE skipped when the layer is one group and it is in the block buffer)
// A WLOAD is skipped when the tile's weights are already in the buffer
// (TILES = 1 after the first load, or a prefetched tile). With overlap_i
// (CTRL.OVERLAP) the weight buffer holds two tiles (bank_o selects the one
// being computed) and a COMP whose successor COMP computes another tile
// fetches that tile (pf_tile_o) into the other bank while it runs (pf_o); the
// COMP phase then ends when both its outputs are written and the prefetch is
// in (comp_fin_o: the outputs are done, the phase waits for the weights).
// enter_o is high in the first cycle of every phase (the streams rewind).
`include "specvla_params.vh"

module top_phase_ctrl #(
  parameter integer BidxW = `SPECVLA_BIDX_W,
  parameter integer TileW = 12
) (
  input  wire             clk_i,
  input  wire             rst_ni,
  // configuration (register file) and START
  input  wire             start_i,
  input  wire [3:0]       cfg_err_i,     // 0: the registers can run
  input  wire             tile_outer_i,
  input  wire             overlap_i,
  input  wire [BidxW-1:0] rows_i,
  input  wire [BidxW-1:0] grp_rows_i,
  input  wire [TileW-1:0] tiles_i,
  // phase events
  input  wire             pre_cut_i,     // the group ends before row cut_row_i (it does not fit)
  input  wire [BidxW-1:0] cut_row_i,
  input  wire             pre_done_i,
  input  wire             wl_done_i,     // every weight of the tile being loaded is in the buffer
  input  wire             comp_done_i,   // the group's last output word is written
  // state
  output wire             busy_o,
  output wire             done_o,
  output wire [3:0]       err_o,
  output wire             in_pre_o,
  output wire             in_wl_o,
  output wire             in_comp_o,
  output wire             enter_o,
  output wire [BidxW-1:0] g0_o,
  output wire [BidxW-1:0] gn_o,
  output wire [TileW-1:0] tile_o,
  output wire             pf_o,          // this COMP prefetches tile pf_tile_o
  output wire [TileW-1:0] pf_tile_o,
  output wire             bank_o,        // weight-buffer bank of tile_o (0 without overlap)
  output wire             comp_fin_o
);
  localparam [1:0] SIdle = 2'd0, SPre = 2'd1, SWload = 2'd2, SComp = 2'd3;

  reg  [1:0]       state_q;
  reg              done_q, enter_q, comp_fin_q;
  reg  [3:0]       err_q;
  reg  [BidxW-1:0] g0_q, gn_q;
  reg  [TileW-1:0] tile_q;
  reg              wl_ok_q;           // the weights of tile_q are in bank bank_q
  reg              single_q;          // the layer is one group and it is in the block buffer
  reg              bank_q;

  wire [31:0] tiles32   = {{(32-TileW){1'b0}}, tiles_i};
  wire        last_tile = ({{(32-TileW){1'b0}}, tile_q} + 1 >= tiles32);
  wire [BidxW-1:0] g0_next = g0_q + gn_q;
  wire        more_grp  = (g0_next < rows_i);
  wire [BidxW-1:0] left    = rows_i - g0_next;
  wire [BidxW-1:0] gn_next = (left < grp_rows_i) ? left : grp_rows_i;
  wire [BidxW-1:0] gn_first = (rows_i < grp_rows_i) ? rows_i : grp_rows_i;
  // the next COMP computes another tile: group outer, any tile but the
  // layer's last COMP (TILES > 1); tile outer, the last group of a tile
  // before the last tile
  wire pf = overlap_i && (state_q == SComp) &&
            (tile_outer_i ? (!last_tile && !more_grp) : (tiles32 > 1 && (!last_tile || more_grp)));
  wire [TileW-1:0] tile_next = last_tile ? {TileW{1'b0}} : tile_q + 1'b1;
  wire comp_end = (state_q == SComp) && (comp_done_i || comp_fin_q) && (!pf || wl_done_i);

  assign busy_o     = (state_q != SIdle);
  assign done_o     = done_q;
  assign err_o      = err_q;
  assign in_pre_o   = (state_q == SPre);
  assign in_wl_o    = (state_q == SWload);
  assign in_comp_o  = (state_q == SComp);
  assign enter_o    = enter_q;
  assign g0_o       = g0_q;
  assign gn_o       = gn_q;
  assign tile_o     = tile_q;
  assign pf_o       = pf;
  assign pf_tile_o  = tile_next;
  assign bank_o     = bank_q;
  assign comp_fin_o = comp_fin_q;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= SIdle;  done_q <= 1'b0;  err_q <= 4'd0;  enter_q <= 1'b0;  comp_fin_q <= 1'b0;
      g0_q <= {BidxW{1'b0}};  gn_q <= {BidxW{1'b0}};  tile_q <= {TileW{1'b0}};
      wl_ok_q <= 1'b0;  single_q <= 1'b0;  bank_q <= 1'b0;
    end else begin
      enter_q <= 1'b0;
      case (state_q)
        SIdle: begin
          if (start_i) begin
            done_q <= 1'b0;
            err_q  <= cfg_err_i;
            if (cfg_err_i == 4'd0) begin
              enter_q <= 1'b1;  comp_fin_q <= 1'b0;
              g0_q <= {BidxW{1'b0}};  gn_q <= gn_first;  tile_q <= {TileW{1'b0}};
              wl_ok_q <= 1'b0;  single_q <= 1'b0;  bank_q <= 1'b0;
              state_q <= tile_outer_i ? SWload : SPre;
            end
          end
        end
        SPre: begin
          if (pre_cut_i) gn_q <= cut_row_i;
          if (pre_done_i) begin
            enter_q  <= 1'b1;
            single_q <= (g0_q == {BidxW{1'b0}}) && (gn_q == rows_i);
            state_q  <= wl_ok_q ? SComp : SWload;
          end
        end
        SWload: begin
          if (wl_done_i) begin
            enter_q <= 1'b1;  wl_ok_q <= 1'b1;
            state_q <= (tile_outer_i && !single_q) ? SPre : SComp;
          end
        end
        default: begin  // SComp
          if (comp_done_i) comp_fin_q <= 1'b1;
          if (comp_end) begin
            enter_q <= 1'b1;  comp_fin_q <= 1'b0;
            if (pf) bank_q <= ~bank_q;   // the prefetched tile is the next one computed
            if (!tile_outer_i && !last_tile) begin
              tile_q <= tile_next;  wl_ok_q <= pf;
              state_q <= pf ? SComp : SWload;
            end else if (more_grp) begin
              g0_q <= g0_next;  gn_q <= gn_next;  state_q <= SPre;
              if (!tile_outer_i) begin
                tile_q <= {TileW{1'b0}};
                if (tiles32 > 1) wl_ok_q <= pf;
              end
            end else if (tile_outer_i && !last_tile) begin
              tile_q <= tile_next;  wl_ok_q <= pf;  g0_q <= {BidxW{1'b0}};  gn_q <= gn_first;
              state_q <= !pf ? SWload : (single_q ? SComp : SPre);
            end else begin
              state_q <= SIdle;  done_q <= 1'b1;
            end
          end
        end
      endcase
    end
  end
endmodule
