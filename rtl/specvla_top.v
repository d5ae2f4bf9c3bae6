// SpecVLA accelerator top (docs/arch.md "Overview" and "Accelerator top",
// arithmetic docs/numerics.md §10).
//
//   memory read port --> feature pairs (X_t, X_{t-1}) --> preproc (Lanes lanes)
//        |                                                   | condensed beats
//        |                                             top_block_buffer (row group)
//        |                                                   | replayed once per tile
//        +--> weights ----> top_weight_buffer ----------> pe_array (Lanes lines x PePerLine)
//        |                                                   | row results dY (AccW)
//        +--> Y_{t-1} ----> top_out_acc: Y_t = sat(Y_{t-1} + dY << dy_shift) --> memory write port
//   top_regfile (register port): thresholds, M/SH, shapes, bases, start, status, counters
//   state_predictor: beside the datapath, own stream ports, configured from the register file
//
// A layer (ROWS x KBLK blocks -> TILES x PePerLine columns) runs as a sequence
// of phases on row groups of GRP_ROWS rows (rtl/top_phase_ctrl.v): PRE (fetch
// the group's features, preprocess into the block buffer), WLOAD (fetch a
// tile's weights into the weight buffer) and COMP (replay the group's beats
// with the tile index, accumulate, write Y_t), in the loop order CTRL.TILE_OUTER
// selects. With CTRL.OVERLAP the weight buffer holds two tiles and each COMP
// fetches the next tile's weights on the same read port while it computes
// (Y_{t-1} requests first); otherwise phases do not overlap. See docs/arch.md
// for the cycle diagram and docs/perf_model.md for the cycle formulas. With
// CTRL.CONDENSED a group holds as many rows as their condensed beats fit in the
// block buffer (top_row_admit; GRP_ROWS is then only a cap), not the all-high
// worst case.
//
// Memory port (docs/arch.md "Memory port"; word addresses, MemW = 512-bit words):
//   read request  rd_req_valid_o / rd_req_ready_i / rd_req_addr_o / rd_req_len_o:
//                 len = 1 .. PortWords consecutive words
//   read response rd_rsp_valid_i / rd_rsp_ready_o / rd_rsp_data_i (PortWords
//                 words, word j at [MemW j +: MemW], words >= len don't care),
//                 in request order, any latency; at most MaxOut requests outstanding
//   write         wr_valid_o / wr_ready_i / wr_addr_o / wr_data_o (one word)
// Layout (word addresses relative to the programmed bases):
//   X_t, X_{t-1}: row n block b at n*KBLK + b (32 x s16, element e at [16e +: 16])
//   W:            column m block b at m*KBLK + b (W[32b+e, m] at [16e +: 16]),
//                 M padded with zero columns to TILES*PePerLine
//   Y_{t-1}, Y_t: row n, tile t, word j at (n*TILES + t)*WPT + j, 8 slots of
//                 64 bits per word (column t*PePerLine + 8j + s in slot s)
`include "specvla_params.vh"

module specvla_top #(
  parameter integer Lanes     = `SPECVLA_LANES,       // = PE lines
  parameter integer PePerLine = `SPECVLA_PE_PER_LINE,
  parameter integer BbDepth   = `SPECVLA_BB_DEPTH,
  parameter integer WbDepth   = `SPECVLA_WB_DEPTH,
  parameter integer MaxOut    = 64,                   // outstanding read requests (>= latency x rate)
  parameter integer YfDepth   = `SPECVLA_YF_DEPTH,    // Y_{t-1} prefetch FIFO words
  parameter integer ResDepth  = 8,
  parameter integer TileW     = 12,
  parameter integer AddrW     = 32,
  parameter integer PortWords = `SPECVLA_PORT_WORDS,  // words per read request: power of two, <= Lanes
  // derived: do not override
  parameter integer LenW      = $clog2(PortWords + 1)
) (
  input  wire                        clk_i,
  input  wire                        rst_ni,
  // register port
  input  wire                        reg_we_i,
  input  wire [5:0]                  reg_addr_i,
  input  wire [31:0]                 reg_wdata_i,
  output wire [31:0]                 reg_rdata_o,
  output wire                        busy_o,
  output wire                        done_o,
  // memory read port
  output wire                        rd_req_valid_o,
  input  wire                        rd_req_ready_i,
  output wire [AddrW-1:0]            rd_req_addr_o,
  output wire [LenW-1:0]             rd_req_len_o,
  input  wire                        rd_rsp_valid_i,
  output wire                        rd_rsp_ready_o,
  input  wire [PortWords*`SPECVLA_MEM_W-1:0] rd_rsp_data_i,
  // memory write port
  output wire                        wr_valid_o,
  input  wire                        wr_ready_i,
  output wire [AddrW-1:0]            wr_addr_o,
  output wire [`SPECVLA_MEM_W-1:0]   wr_data_o,
  // state predictor streams (rtl/state_predictor.v)
  input  wire                        sp_in_valid_i,
  output wire                        sp_in_ready_o,
  input  wire                        sp_in_mode_i,
  input  wire                        sp_in_hdr_i,
  input  wire                        sp_in_last_i,
  input  wire                        sp_in_gs_i,
  input  wire [`SPECVLA_SP_DIMS*`SPECVLA_SP_IN_W-1:0] sp_in_a_i,
  input  wire [`SPECVLA_SP_DIMS*`SPECVLA_SP_IN_W-1:0] sp_in_b_i,
  output wire                        sp_out_valid_o,
  input  wire                        sp_out_ready_i,
  output wire                        sp_out_mode_o,
  output wire                        sp_out_accept_o,
  output wire                        sp_out_active_o,
  output wire [`SPECVLA_SP_CNT_W-1:0]  sp_out_count_o,
  output wire [`SPECVLA_SP_DIST_W-1:0] sp_out_dist_o,
  output wire                        sp_terminate_o
);
  localparam integer Block  = `SPECVLA_BLOCK;
  localparam integer MemW   = `SPECVLA_MEM_W;
  localparam integer LpW    = `SPECVLA_LP_W;
  localparam integer LabelW = `SPECVLA_LABEL_W;
  localparam integer BidxW  = `SPECVLA_BIDX_W;
  localparam integer AccW   = `SPECVLA_ACC_W;
  localparam integer ThrW   = `SPECVLA_THR_W;
  localparam integer QmW    = `SPECVLA_QM_W;
  localparam integer QshW   = `SPECVLA_QSH_W;
  localparam integer Slots  = MemW / `SPECVLA_Y_SLOT_W;
  localparam integer Wpt    = (PePerLine + Slots - 1) / Slots;
  localparam integer LogL   = (Lanes > 1) ? $clog2(Lanes) : 0;
  localparam integer OsW    = $clog2(MaxOut + 1);
  localparam integer YcW    = $clog2(YfDepth + 1);
  localparam integer NCnt   = 10;
  localparam integer DataW  = Block * LpW;
  localparam integer AddrPe = TileW + BidxW;
  localparam integer PW     = PortWords * MemW;
  localparam [31:0]      LMask32 = Lanes - 1;
  localparam [31:0]      Pw32    = PortWords;
  localparam [BidxW-1:0] LMask   = LMask32[BidxW-1:0];
  localparam [BidxW-1:0] PwB     = Pw32[BidxW-1:0];
  localparam integer WJ     = (PortWords > 1) ? $clog2(PortWords) : 1;

  // ---- Register file ------------------------------------------------------------
  wire             start, refresh, tile_outer, condensed, overlap;
  wire [ThrW-1:0]  tz, th;
  wire [QmW-1:0]   qm;
  wire [QshW-1:0]  qsh;
  wire [3:0]       dy_shift;
  wire [BidxW-1:0] rows, kblk, grp_rows;
  wire [TileW-1:0] tiles;
  wire [31:0]      xcur_base, xprev_base, w_base, yprev_base, y_base;
  wire [`SPECVLA_SP_DIMS*`SPECVLA_SP_COEF_W-1:0] sp_coef;
  wire [`SPECVLA_SP_THR_W-1:0] sp_ts, sp_td;
  wire             busy, done, in_pre, in_wl, in_comp, enter_q, pf, bank, comp_fin;
  wire [3:0]       err;
  wire [BidxW-1:0] g0_q, gn_q;
  wire [TileW-1:0] tile_q, pf_tile;
  reg  [NCnt*32-1:0] cnt_q;         // counter k at [32k +: 32]
  wire [NCnt*32-1:0] cnt_flat = cnt_q;

  top_regfile #(.TileW(TileW), .NCnt(NCnt)) u_regs (
    .clk_i(clk_i), .rst_ni(rst_ni), .reg_we_i(reg_we_i), .reg_addr_i(reg_addr_i),
    .reg_wdata_i(reg_wdata_i), .reg_rdata_o(reg_rdata_o),
    .busy_i(busy), .done_i(done), .err_code_i(err), .cnt_i(cnt_flat),
    .start_o(start), .refresh_o(refresh), .tile_outer_o(tile_outer), .condensed_o(condensed), .overlap_o(overlap), .tz_o(tz), .th_o(th), .qm_o(qm), .qsh_o(qsh),
    .dy_shift_o(dy_shift), .rows_o(rows), .kblk_o(kblk), .tiles_o(tiles), .grp_rows_o(grp_rows),
    .xcur_base_o(xcur_base), .xprev_base_o(xprev_base), .w_base_o(w_base),
    .yprev_base_o(yprev_base), .y_base_o(y_base),
    .sp_coef_o(sp_coef), .sp_ts_o(sp_ts), .sp_td_o(sp_td));

  assign busy_o = busy;
  assign done_o = done;

  // ---- Shape arithmetic (32-bit) ------------------------------------------------------
  wire [31:0] kb32    = {{(32-BidxW){1'b0}}, kblk};
  wire [31:0] kb_lane = (kb32 + Lanes - 1) >> LogL;            // blocks per lane, rounded up
  wire [31:0] pk      = kb32 * PePerLine;                       // words of one weight tile
  wire [31:0] row_beats = kb_lane << 1;                       // worst-case beats of a row per lane
  // STATUS.ERR_CODE of a refused START (docs/arch.md register map): the
  // first limit the registers violate. With CTRL.CONDENSED GRP_ROWS is a cap
  // and only one row must fit the block buffer in the worst case.
  // With CTRL.OVERLAP both tiles of the double buffer must fit a PE's bank.
  localparam [3:0] ErrNone = 4'd0, ErrShape = 4'd1, ErrWbuf = 4'd2, ErrBbuf = 4'd3, ErrDbuf = 4'd4;
  wire [31:0] grp_need = (condensed ? 32'd1 : {{(32-BidxW){1'b0}}, grp_rows}) * row_beats;
  wire [3:0]  cfg_err = ((kblk == 0) || (rows == 0) || (tiles == 0) || (grp_rows == 0)) ? ErrShape :
                        (kb_lane > WbDepth) ? ErrWbuf :
                        (grp_need > BbDepth) ? ErrBbuf :
                        (overlap && (kb_lane << 1) > WbDepth) ? ErrDbuf : ErrNone;

  // ---- Control state ----------------------------------------------------------------
  reg  [OsW-1:0]   os_q;              // outstanding read requests
  reg  [OsW-1:0]   yos_q;             // of them Y_{t-1} requests (COMP)
  reg              idone_q;           // every request of the phase's own stream issued
  reg              whold_q;           // a weight request is presented and not yet taken
  // pair register (PRE): the X_t words waiting for their X_{t-1} partners,
  // then up to PortWords pairs (blocks pair_b_q + j, to lanes (pair_b_q + j) mod Lanes)
  reg  [PW-1:0]        cur_q;
  reg  [PortWords-1:0] pair_v_q;
  reg  [PW-1:0]        pair_cur_q, pair_prev_q;
  reg  [BidxW-1:0]     pair_b_q;

  // ---- Read requests ------------------------------------------------------------------
  wire [YcW-1:0] yf_cnt;
  // one address generator per stream (rtl/top_feat_agen.v, top_w_agen.v,
  // top_y_agen.v), each rewound in the first cycle of its phase
  wire [31:0]      pre_adr, wl_adr, yp_adr, o_adr;
  wire             feat_last, w_last, w_issued, y_rd_last, y_wr_row_last, rsp_is_cur, wl_loaded;
  wire [LenW-1:0]  feat_len, w_len, feat_rsp_len, w_wr_len;
  wire [BidxW-1:0] feat_row, rsp_b, w_bidx;
  wire [7:0]       w_pe;
  wire             row_start;
  wire os_room = (os_q < MaxOut[OsW-1:0]);
  wire yf_room = ({{(32-OsW){1'b0}}, yos_q} + {{(32-YcW){1'b0}}, yf_cnt}) < YfDepth;
  // CTRL.CONDENSED: a row's first request waits until the row fits the block
  // buffer (top_row_admit); a row that cannot fit ends the group.
  wire adm_fit, adm_closed, lanes_closed;
  wire pre_ok  = !condensed || !row_start || adm_fit;
  // The phase's own stream (features, weights, Y_{t-1}) ...
  wire own_v  = !enter_q && !idone_q && os_room && !whold_q &&
                ((in_pre && pre_ok) || in_wl || (in_comp && !refresh && yf_room));
  // ... and, in a COMP that prefetches (pf), the next tile's weights when the
  // Y_{t-1} stream does not request; a presented weight request is held
  // until taken (the request channel's data stay stable while valid).
  wire pf_v   = in_comp && pf && !enter_q && !w_issued && os_room && !own_v;
  wire sel_w  = in_wl || pf_v;
  assign rd_req_valid_o = own_v || pf_v;
  assign rd_req_addr_o  = in_pre ? pre_adr[AddrW-1:0] : sel_w ? wl_adr[AddrW-1:0] : yp_adr[AddrW-1:0];
  assign rd_req_len_o   = in_pre ? feat_len : sel_w ? w_len : {{(LenW-1){1'b0}}, 1'b1};
  wire req_fire = rd_req_valid_o & rd_req_ready_i;
  wire wreq_fire = req_fire & sel_w;
  wire yreq_fire = req_fire & in_comp & !sel_w;
  wire rsp_fire;
  wire wr_fire = wr_valid_o & wr_ready_i;
  wire wr_last;
  top_feat_agen #(.Words(PortWords), .LenW(LenW), .BidxW(BidxW)) u_feat (
    .clk_i(clk_i), .rst_ni(rst_ni), .restart_i(in_pre & enter_q), .refresh_i(refresh), .kblk_i(kblk),
    .g0_i(g0_q), .gn_i(gn_q), .xcur_base_i(xcur_base), .xprev_base_i(xprev_base),
    .req_fire_i(req_fire & in_pre), .rsp_fire_i(rsp_fire & in_pre), .addr_o(pre_adr), .len_o(feat_len),
    .last_o(feat_last), .row_o(feat_row), .row_start_o(row_start), .rsp_cur_o(rsp_is_cur), .rsp_b_o(rsp_b),
    .rsp_len_o(feat_rsp_len));
  wire rsp_w;   // the response is a weight word (WLOAD, or a prefetch in COMP)
  top_w_agen #(.Words(PortWords), .LenW(LenW), .BidxW(BidxW), .TileW(TileW)) u_wgen (
    .clk_i(clk_i), .rst_ni(rst_ni), .restart_i((in_wl | (in_comp & pf)) & enter_q), .kblk_i(kblk),
    .tile_i(in_comp ? pf_tile : tile_q), .words_i(pk), .w_base_i(w_base), .req_fire_i(wreq_fire),
    .rsp_fire_i(rsp_fire & rsp_w), .addr_o(wl_adr), .len_o(w_len), .last_o(w_last), .issued_o(w_issued),
    .wr_bidx_o(w_bidx), .wr_len_o(w_wr_len), .wr_pe_o(w_pe), .done_o(wl_loaded));
  top_y_agen #(.BidxW(BidxW), .TileW(TileW), .Wpt(Wpt)) u_ygen (
    .clk_i(clk_i), .rst_ni(rst_ni), .restart_i(in_comp & enter_q), .g0_i(g0_q), .gn_i(gn_q), .tile_i(tile_q),
    .tiles_i(tiles), .yprev_base_i(yprev_base), .y_base_i(y_base), .rd_fire_i(yreq_fire),
    .wr_fire_i(wr_fire), .wr_last_i(wr_last), .rd_addr_o(yp_adr), .rd_last_o(y_rd_last), .wr_addr_o(o_adr),
    .wr_row_last_o(y_wr_row_last));

  // ---- Read responses ---------------------------------------------------------------
  // Pair j of the pair register goes to lane (pair_b_q + j) mod Lanes; lane l
  // takes pair (l - pair_b_q) mod Lanes when that is below PortWords and valid.
  wire [Lanes-1:0]     pp_in_ready;
  wire [Lanes-1:0]     pp_in_valid;
  wire [PortWords-1:0] pair_fire;     // pair j leaves this cycle
  wire [BidxW-1:0]     pair_lane0 = pair_b_q & LMask;
  wire [Lanes*MemW-1:0]  pp_cur, pp_prev;
  wire [Lanes*BidxW-1:0] pp_bidx;
  wire [Lanes-1:0]       pp_last;
  wire [Lanes-1:0]       lane_fire = pp_in_valid & pp_in_ready;
  genvar gl, gj;
  generate
    for (gl = 0; gl < Lanes; gl = gl + 1) begin : g_pair
      localparam [BidxW-1:0] LaneB = gl;
      wire [BidxW-1:0] j = (LaneB - pair_lane0) & LMask;
      wire [BidxW-1:0] b = pair_b_q + j;
      if (PortWords > 1) begin : g_w
        wire [WJ-1:0] jj = j[WJ-1:0];
        assign pp_in_valid[gl] = (j < PwB) && pair_v_q[jj];
        assign pp_cur[gl*MemW +: MemW]  = pair_cur_q[jj * MemW +: MemW];
        assign pp_prev[gl*MemW +: MemW] = pair_prev_q[jj * MemW +: MemW];
      end else begin : g_1
        assign pp_in_valid[gl] = (j == {BidxW{1'b0}}) && pair_v_q[0];
        assign pp_cur[gl*MemW +: MemW]  = pair_cur_q;
        assign pp_prev[gl*MemW +: MemW] = pair_prev_q;
      end
      assign pp_bidx[gl*BidxW +: BidxW] = b;
      assign pp_last[gl] = ({{(32-BidxW){1'b0}}, b} + Lanes >= kb32);   // the lane's last block of the row
    end
    for (gj = 0; gj < PortWords; gj = gj + 1) begin : g_pfire
      localparam [31:0] JB = gj;
      if (Lanes > 1) begin : g_l
        wire [LogL-1:0] lj = pair_lane0[LogL-1:0] + JB[LogL-1:0];   // mod Lanes
        assign pair_fire[gj] = pair_v_q[gj] & lane_fire[lj];
      end else begin : g_1
        assign pair_fire[gj] = pair_v_q[gj] & lane_fire[0];
      end
    end
  endgenerate
  // the next X_{t-1} response is taken once every pair of the previous one leaves
  wire pairs_free = ((pair_v_q & ~pair_fire) == {PortWords{1'b0}});
  assign rd_rsp_ready_o = in_pre ? (rsp_is_cur | pairs_free) : (in_wl | in_comp);
  assign rsp_fire = rd_rsp_valid_i & rd_rsp_ready_o;
  // COMP: which stream each outstanding request belongs to (responses come
  // in request order), 1 = weights
  wire tag_head;
  /* verilator lint_off PINCONNECTEMPTY */
  prim_fifo_sync #(.Width(1), .Depth(MaxOut)) u_tag (
    .clk_i(clk_i), .rst_ni(rst_ni), .wvalid_i(req_fire & in_comp), .wready_o(), .wdata_i(sel_w),
    .rvalid_o(), .rready_i(rsp_fire & in_comp), .rdata_o(tag_head), .depth_o());
  /* verilator lint_on PINCONNECTEMPTY */
  assign rsp_w = in_wl | (in_comp & tag_head);

  // ---- Preprocessing ----------------------------------------------------------------
  wire [Lanes-1:0]           pp_out_valid, pp_out_row_last;
  wire [Lanes*DataW-1:0]     pp_out_data;
  wire [Lanes*LabelW-1:0]    pp_out_label;
  wire [Lanes*BidxW-1:0]     pp_out_bidx;

  preproc #(.Lanes(Lanes)) u_pre (
    .clk_i(clk_i), .rst_ni(rst_ni), .cfg_tz_i(tz), .cfg_th_i(th), .cfg_qm_i(qm), .cfg_qsh_i(qsh),
    .in_valid_i(pp_in_valid), .in_ready_o(pp_in_ready),
    .in_cur_i(pp_cur), .in_prev_i(pp_prev), .in_bidx_i(pp_bidx), .in_row_last_i(pp_last),
    .out_valid_o(pp_out_valid), .out_ready_i({Lanes{1'b1}}), .out_data_o(pp_out_data),
    .out_label_o(pp_out_label), .out_bidx_o(pp_out_bidx), .out_row_last_o(pp_out_row_last));

  // ---- Block buffer -----------------------------------------------------------------
  wire [Lanes-1:0]        bb_valid, bb_ready, bb_row_last;
  wire [Lanes*DataW-1:0]  bb_data;
  wire [Lanes*LabelW-1:0] bb_label;
  wire [Lanes*BidxW-1:0]  bb_bidx;
  wire                    bb_ovf;
  top_block_buffer #(.Lanes(Lanes), .Depth(BbDepth)) u_bb (
    .clk_i(clk_i), .rst_ni(rst_ni), .clear_i(in_pre & enter_q), .rewind_i(in_comp & enter_q),
    .wr_valid_i(pp_out_valid), .wr_data_i(pp_out_data), .wr_label_i(pp_out_label),
    .wr_bidx_i(pp_out_bidx), .wr_row_last_i(pp_out_row_last),
    .rd_valid_o(bb_valid), .rd_ready_i(bb_ready), .rd_data_o(bb_data), .rd_label_o(bb_label),
    .rd_bidx_o(bb_bidx), .rd_row_last_o(bb_row_last), .ovf_o(bb_ovf));

  // ---- Weight buffer + PE array ----------------------------------------------------
  wire [Lanes*PePerLine-1:0]        w_req;
  wire [Lanes*PePerLine*AddrPe-1:0] w_addr;
  wire [Lanes*PePerLine*MemW-1:0]   w_data;
  // Double buffer (CTRL.OVERLAP): bank 1 is entries KB_LANE .. 2 KB_LANE - 1 of
  // every PE, addressed as blocks KB_LANE x Lanes higher. WLOAD writes the bank
  // being computed, a prefetch the other one.
  wire [BidxW-1:0] bank_off = kb_lane[BidxW-1:0] << LogL;
  wire             wr_bank  = in_comp ? ~bank : bank;
  wire [BidxW-1:0] w_bidx_b = w_bidx + (wr_bank ? bank_off : {BidxW{1'b0}});
  wire [BidxW-1:0] rd_off   = bank ? bank_off : {BidxW{1'b0}};
  top_weight_buffer #(.Lanes(Lanes), .PePerLine(PePerLine), .Depth(WbDepth), .TileW(TileW), .Words(PortWords),
                      .LenW(LenW)) u_wb (
    .clk_i(clk_i), .rst_ni(rst_ni), .wr_en_i(rsp_w & rsp_fire), .wr_bidx_i(w_bidx_b), .wr_len_i(w_wr_len),
    .wr_pe_i(w_pe),
    .wr_data_i(rd_rsp_data_i), .rd_req_i(w_req), .rd_addr_i(w_addr), .rd_data_o(w_data));

  wire [Lanes-1:0] line_en;
  generate
    for (gl = 0; gl < Lanes; gl = gl + 1) begin : g_len
      assign line_en[gl] = (kblk > gl);
    end
  endgenerate
  wire [Lanes-1:0] pe_in_valid = bb_valid & {Lanes{in_comp}};
  wire [Lanes*BidxW-1:0] pe_bidx;
  generate
    for (gl = 0; gl < Lanes; gl = gl + 1) begin : g_bank
      assign pe_bidx[gl*BidxW +: BidxW] = bb_bidx[gl*BidxW +: BidxW] + rd_off;
    end
  endgenerate
  wire [Lanes-1:0] pe_in_ready;
  assign bb_ready = pe_in_ready & {Lanes{in_comp}};
  wire                      pe_out_valid, pe_out_ready;
  wire [PePerLine*AccW-1:0] pe_out_data;
  pe_array #(.PePerLine(PePerLine), .Lines(Lanes), .TileW(TileW), .ResDepth(ResDepth)) u_pe (
    .clk_i(clk_i), .rst_ni(rst_ni), .line_en_i(line_en), .in_valid_i(pe_in_valid),
    .in_ready_o(pe_in_ready), .in_label_i(bb_label), .in_code_i(bb_data), .in_bidx_i(pe_bidx),
    .in_tile_i({Lanes{tile_q}}), .in_last_i(bb_row_last), .w_req_o(w_req), .w_addr_o(w_addr),
    .w_data_i(w_data), .out_valid_o(pe_out_valid), .out_ready_i(pe_out_ready),
    .out_data_o(pe_out_data));

  // ---- Output accumulation -----------------------------------------------------------
  top_out_acc #(.PePerLine(PePerLine), .FDepth(YfDepth)) u_acc (
    .clk_i(clk_i), .rst_ni(rst_ni), .refresh_i(refresh), .dy_shift_i(dy_shift),
    .push_i(in_comp & rsp_fire & !rsp_w), .push_data_i(rd_rsp_data_i[MemW-1:0]), .count_o(yf_cnt),
    .pe_valid_i(pe_out_valid & in_comp), .pe_ready_o(pe_out_ready), .pe_data_i(pe_out_data),
    .wr_valid_o(wr_valid_o), .wr_ready_i(wr_ready_i), .wr_data_o(wr_data_o), .wr_last_o(wr_last));
  assign wr_addr_o = o_adr[AddrW-1:0];

  // ---- Phase completion ------------------------------------------------------------
  top_row_admit #(.Lanes(Lanes), .Depth(BbDepth), .BidxW(BidxW)) u_adm (
    .clk_i(clk_i), .rst_ni(rst_ni), .clear_i(in_pre & enter_q), .wr_valid_i(pp_out_valid),
    .wr_row_last_i(pp_out_row_last), .line_en_i(line_en), .rows_i(feat_row), .gn_i(gn_q),
    .row_beats_i(row_beats), .fit_o(adm_fit), .closed_o(adm_closed), .done_o(lanes_closed));
  // the group ends before row feat_row: it does not fit although every requested row has closed
  wire pre_cut   = in_pre && condensed && !enter_q && !idone_q && row_start && !adm_fit && adm_closed;
  wire pre_done  = in_pre && !enter_q && idone_q && (os_q == 0) && (pair_v_q == {PortWords{1'b0}}) && lanes_closed;
  wire wl_done   = !enter_q && wl_loaded;
  wire comp_done = in_comp && wr_fire && wr_last && y_wr_row_last;

  top_phase_ctrl #(.BidxW(BidxW), .TileW(TileW)) u_ctrl (
    .clk_i(clk_i), .rst_ni(rst_ni), .start_i(start), .cfg_err_i(cfg_err), .tile_outer_i(tile_outer),
    .overlap_i(overlap), .rows_i(rows), .grp_rows_i(grp_rows), .tiles_i(tiles), .pre_cut_i(pre_cut),
    .cut_row_i(feat_row), .pre_done_i(pre_done), .wl_done_i(wl_done), .comp_done_i(comp_done),
    .busy_o(busy), .done_o(done), .err_o(err), .in_pre_o(in_pre), .in_wl_o(in_wl), .in_comp_o(in_comp),
    .enter_o(enter_q), .g0_o(g0_q), .gn_o(gn_q), .tile_o(tile_q), .pf_o(pf), .pf_tile_o(pf_tile),
    .bank_o(bank), .comp_fin_o(comp_fin));

  // beats into the PE array, low and high blocks out of the preprocessing, this cycle
  reg [31:0] n_beats, n_low, n_high;
  integer bi;
  always @* begin
    n_beats = 32'd0;  n_low = 32'd0;  n_high = 32'd0;
    for (bi = 0; bi < Lanes; bi = bi + 1) begin
      if (pe_in_valid[bi] && pe_in_ready[bi]) n_beats = n_beats + 1;
      if (pp_out_valid[bi] && pp_out_label[bi*LabelW +: LabelW] == 2'd0) n_low = n_low + 1;
      if (pp_out_valid[bi] && pp_out_label[bi*LabelW +: LabelW] == 2'd2) n_high = n_high + 1;
    end
  end

  // ---- Request bookkeeping, pair register, counters ---------------------------------
  wire yrsp_fire = rsp_fire & in_comp & !rsp_w;
  // pairs of an X_{t-1} response: words 0 .. len - 1
  reg [PortWords-1:0] len_mask;
  integer mj;
  always @* begin
    for (mj = 0; mj < PortWords; mj = mj + 1) len_mask[mj] = ({{(32-LenW){1'b0}}, feat_rsp_len} > mj);
  end
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      os_q <= {OsW{1'b0}};  yos_q <= {OsW{1'b0}};
      idone_q <= 1'b0;  whold_q <= 1'b0;  cur_q <= {PW{1'b0}};
      pair_v_q <= {PortWords{1'b0}};  pair_cur_q <= {PW{1'b0}};
      pair_prev_q <= {PW{1'b0}};  pair_b_q <= {BidxW{1'b0}};
      cnt_q <= {(NCnt*32){1'b0}};
    end else begin
      // outstanding reads
      if (req_fire && !rsp_fire) os_q <= os_q + 1'b1;
      else if (rsp_fire && !req_fire) os_q <= os_q - 1'b1;
      if (yreq_fire && !yrsp_fire) yos_q <= yos_q + 1'b1;
      else if (yrsp_fire && !yreq_fire) yos_q <= yos_q - 1'b1;
      whold_q <= pf_v && !rd_req_ready_i;

      // counters: 0 cycles, 1 rd stall, 2 wr stall, 3 rsp wait, 4 PE beats,
      // 5 low blocks, 6 high blocks, 7 PRE, 8 WLOAD, 9 COMP cycles (a COMP
      // whose outputs are written and that waits for its prefetch counts as
      // WLOAD)
      if (start && !busy && cfg_err == ErrNone) begin
        cnt_q <= {(NCnt*32){1'b0}};
      end else begin
        if (busy) cnt_q[0*32 +: 32] <= cnt_q[0*32 +: 32] + 1;
        if (rd_req_valid_o && !rd_req_ready_i) cnt_q[1*32 +: 32] <= cnt_q[1*32 +: 32] + 1;
        if (wr_valid_o && !wr_ready_i) cnt_q[2*32 +: 32] <= cnt_q[2*32 +: 32] + 1;
        if (os_q != 0 && !rd_rsp_valid_i) cnt_q[3*32 +: 32] <= cnt_q[3*32 +: 32] + 1;
        cnt_q[4*32 +: 32] <= cnt_q[4*32 +: 32] + n_beats;
        cnt_q[5*32 +: 32] <= cnt_q[5*32 +: 32] + n_low;
        cnt_q[6*32 +: 32] <= cnt_q[6*32 +: 32] + n_high;
        if (in_pre) cnt_q[7*32 +: 32] <= cnt_q[7*32 +: 32] + 1;
        if (in_wl || (in_comp && comp_fin)) cnt_q[8*32 +: 32] <= cnt_q[8*32 +: 32] + 1;
        if (in_comp && !comp_fin) cnt_q[9*32 +: 32] <= cnt_q[9*32 +: 32] + 1;
      end

      // every request of the phase's own stream issued (cleared in a phase's first cycle)
      if (enter_q) idone_q <= 1'b0;
      else if (req_fire && ((in_pre && feat_last) || (in_wl && w_last) || (yreq_fire && y_rd_last))) idone_q <= 1'b1;
      else if (pre_cut || (in_comp && refresh)) idone_q <= 1'b1;

      // responses
      pair_v_q <= pair_v_q & ~pair_fire;
      if (rsp_fire && in_pre) begin
        if (rsp_is_cur) begin
          cur_q  <= rd_rsp_data_i;
        end else begin
          pair_v_q    <= len_mask;
          pair_cur_q  <= refresh ? rd_rsp_data_i : cur_q;
          pair_prev_q <= refresh ? {PW{1'b0}} : rd_rsp_data_i;
          pair_b_q    <= rsp_b;
        end
      end
    end
  end

  // ---- State predictor ------------------------------------------------------------------
  /* verilator lint_off PINCONNECTEMPTY */
  state_predictor u_sp (
    .clk_i(clk_i), .rst_ni(rst_ni), .cfg_coef_i(sp_coef), .cfg_ts_i(sp_ts), .cfg_td_i(sp_td),
    .in_valid_i(sp_in_valid_i), .in_ready_o(sp_in_ready_o), .in_mode_i(sp_in_mode_i),
    .in_hdr_i(sp_in_hdr_i), .in_last_i(sp_in_last_i), .in_gs_i(sp_in_gs_i), .in_a_i(sp_in_a_i),
    .in_b_i(sp_in_b_i), .out_valid_o(sp_out_valid_o), .out_ready_i(sp_out_ready_i),
    .out_mode_o(sp_out_mode_o), .out_accept_o(sp_out_accept_o), .out_active_o(sp_out_active_o),
    .out_count_o(sp_out_count_o), .out_dist_o(sp_out_dist_o), .terminate_o(sp_terminate_o),
    .busy_o());
  /* verilator lint_on PINCONNECTEMPTY */

  /* verilator lint_off UNUSED */
  wire unused = bb_ovf;  // checked under SPECVLA_ASSERT only
  /* verilator lint_on UNUSED */

`ifdef SPECVLA_ASSERT
  always @(posedge clk_i) begin
    if (bb_ovf) $error("specvla_top: block buffer overflow");
    if (rsp_fire && os_q == 0) $error("specvla_top: read response without a request");
    if (PortWords < 1 || PortWords > Lanes || (PortWords & (PortWords - 1)) != 0)
      $error("specvla_top: PortWords = %0d must be a power of two <= Lanes", PortWords);
  end
`endif
endmodule
