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
//   top_rd_arb (read port: stream choice, outstanding counts, response tags),
//   top_pair_reg (X_t / X_{t-1} pairs to the lanes), top_perf_cnt (counters)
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
//   write         wr_valid_o / wr_ready_i / wr_addr_o / wr_len_o / wr_data_o:
//                 len = 1 .. PortWords consecutive words (a Y_t chunk), word j at [MemW j +: MemW]
// Channels (docs/arch.md "Memory channels"): the read port Channels times over,
// channel c in bit c / slice c of every rd_* vector, each with its own handshakes,
// MaxOut and in-order responses; X and Y_{t-1} requests rotate over the channels,
// channel c fetches the weight columns c, c + Channels, ...; one write port.
// Layout (word addresses relative to the programmed bases):
//   X_t, X_{t-1}: row n block b at n*KBLK + b (32 x s16, element e at [16e +: 16])
//   W:            column m block b at m*KBLK + b (W[32b+e, m] at [16e +: 16]),
//                 M padded with zero columns to TILES*PePerLine
//   Y_{t-1}, Y_t: row n, tile t, word j at (n*TILES + t)*WPT + j, 8 slots of
//                 64 bits per word (column t*PePerLine + 8j + s in slot s)
`include "specvla_params.vh"
`include "prim_assert.vh"

module specvla_top #(
  parameter integer Lanes     = `SPECVLA_LANES,       // = PE lines
  parameter integer PePerLine = `SPECVLA_PE_PER_LINE,
  parameter integer BbDepth   = `SPECVLA_BB_DEPTH,
  parameter integer WbDepth   = `SPECVLA_WB_DEPTH,
  parameter integer MaxOut    = `SPECVLA_TOP_MAX_OUT, // outstanding read requests (>= latency x rate)
  parameter integer YfDepth   = `SPECVLA_YF_DEPTH,    // Y_{t-1} prefetch FIFO words
  parameter integer ResDepth  = `SPECVLA_TOP_RES_DEPTH,
  parameter integer TileW     = `SPECVLA_TILE_W,
  parameter integer AddrW     = 32,
  parameter integer PortWords = `SPECVLA_PORT_WORDS,  // words per read request: power of two, <= Lanes
  parameter integer Channels  = `SPECVLA_TOP_CHANNELS, // memory read channels, 1 .. PePerLine (docs/arch.md "Memory channels")
  // derived: do not override
  parameter integer LenW      = $clog2(PortWords + 1)
) (
  input  wire                        clk_i,
  input  wire                        rst_ni,
  // register port
  input  wire                        reg_we_i,
  input  wire [`SPECVLA_REG_ADDR_W-1:0] reg_addr_i,
  input  wire [31:0]                 reg_wdata_i,
  output wire [31:0]                 reg_rdata_o,
  output wire                        busy_o,
  output wire                        done_o,
  // memory read channels: channel c at bit c, [AddrW c +: AddrW], [LenW c +: LenW],
  // [PortWords MemW c +: PortWords MemW]
  output wire [Channels-1:0]         rd_req_valid_o,
  input  wire [Channels-1:0]         rd_req_ready_i,
  output wire [Channels*AddrW-1:0]   rd_req_addr_o,
  output wire [Channels*LenW-1:0]    rd_req_len_o,
  input  wire [Channels-1:0]         rd_rsp_valid_i,
  output wire [Channels-1:0]         rd_rsp_ready_o,
  input  wire [Channels*PortWords*`SPECVLA_MEM_W-1:0] rd_rsp_data_i,
  // memory write port
  output wire                        wr_valid_o,
  input  wire                        wr_ready_i,
  output wire [AddrW-1:0]            wr_addr_o,
  output wire [PortWords*`SPECVLA_MEM_W-1:0] wr_data_o,
  output wire [LenW-1:0]             wr_len_o,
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
  // Y_{t-1} / Y_t move in chunks of YCw words (one request, one write); the
  // Y_{t-1} FIFO holds YfDepth words as YfEnt entries of one chunk each.
  localparam integer YCw    = (PortWords < Wpt) ? PortWords : Wpt;
  localparam integer YfEnt  = (YfDepth / YCw > 0) ? YfDepth / YCw : 1;
  localparam integer YcW    = $clog2(YfEnt + 1);
  localparam integer NCnt   = `SPECVLA_N_CNT;
  localparam integer DataW  = Block * LpW;
  localparam integer AddrPe = TileW + BidxW;
  localparam integer ChW    = (Channels > 1) ? $clog2(Channels) : 1;
  localparam integer RspW   = PortWords * MemW;   // one channel's response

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
  wire [NCnt*32-1:0] cnt_flat;      // counter k at [32k +: 32] (top_perf_cnt)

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

  // ---- Read requests ------------------------------------------------------------------
  wire [YcW-1:0] yf_cnt;
  // one address generator per stream (rtl/top_feat_agen.v, top_w_agen.v,
  // top_y_agen.v), each rewound in the first cycle of its phase; the read
  // arbiter (rtl/top_rd_arb.v) chooses the stream of each request
  wire [31:0]      pre_adr, yp_adr, o_adr;
  wire             feat_last, y_rd_last, y_wr_row_last, rsp_is_cur, wl_loaded;
  wire [LenW-1:0]  feat_len, feat_rsp_len, y_len;
  wire [BidxW-1:0] feat_row, rsp_b;
  // the weight stream of each channel (one top_w_agen per channel)
  wire [Channels*32-1:0]    wl_adr;
  wire [Channels*LenW-1:0]  w_len, w_wr_len;
  wire [Channels*BidxW-1:0] w_bidx;
  wire [Channels*8-1:0]     w_pe;
  wire [Channels-1:0]       w_issued, w_done, wreq_fire, wrsp_fire;
  wire [ChW-1:0]            rsp_ch;
  wire             row_start;
  // CTRL.CONDENSED: a row's first request waits until the row fits the block
  // buffer (top_row_admit); a row that cannot fit ends the group.
  wire adm_fit, adm_closed, lanes_closed;
  wire pre_ok  = !condensed || !row_start || adm_fit;
  wire feat_req_fire, yreq_fire, rsp_fire, idone, os_empty, pre_cut, pairs_free;
  wire wr_fire = wr_valid_o & wr_ready_i;
  wire wr_last;
  top_rd_arb #(.MaxOut(MaxOut), .YfDepth(YfEnt), .AddrW(AddrW), .LenW(LenW), .Channels(Channels)) u_arb (
    .clk_i(clk_i), .rst_ni(rst_ni), .in_pre_i(in_pre), .in_wl_i(in_wl), .in_comp_i(in_comp), .enter_i(enter_q),
    .refresh_i(refresh), .pf_i(pf), .pre_ok_i(pre_ok), .stop_i(pre_cut || (in_comp && refresh)),
    .feat_addr_i(pre_adr), .feat_len_i(feat_len), .feat_last_i(feat_last), .w_addr_i(wl_adr), .w_len_i(w_len),
    .w_issued_i(w_issued), .y_addr_i(yp_adr), .y_len_i(y_len), .y_last_i(y_rd_last),
    .yf_cnt_i(yf_cnt),
    .pre_rsp_ready_i(rsp_is_cur | pairs_free),
    .rd_req_valid_o(rd_req_valid_o), .rd_req_ready_i(rd_req_ready_i), .rd_req_addr_o(rd_req_addr_o),
    .rd_req_len_o(rd_req_len_o), .rd_rsp_valid_i(rd_rsp_valid_i), .rd_rsp_ready_o(rd_rsp_ready_o),
    .feat_req_fire_o(feat_req_fire), .w_req_fire_o(wreq_fire), .y_req_fire_o(yreq_fire), .rsp_fire_o(rsp_fire),
    .rsp_ch_o(rsp_ch), .w_rsp_fire_o(wrsp_fire), .idone_o(idone), .os_empty_o(os_empty));
  // the ordered stream's response (features, Y_{t-1}): from channel rsp_ch
  wire [RspW-1:0] ord_data;
  if (Channels > 1) begin : g_ord_mux
    assign ord_data = rd_rsp_data_i[rsp_ch * RspW +: RspW];
  end else begin : g_ord_one
    assign ord_data = rd_rsp_data_i;
    /* verilator lint_off UNUSED */
    wire unused_ch = ^rsp_ch;
    /* verilator lint_on UNUSED */
  end
  top_feat_agen #(.Words(PortWords), .LenW(LenW), .BidxW(BidxW)) u_feat (
    .clk_i(clk_i), .rst_ni(rst_ni), .restart_i(in_pre & enter_q), .refresh_i(refresh), .kblk_i(kblk),
    .g0_i(g0_q), .gn_i(gn_q), .xcur_base_i(xcur_base), .xprev_base_i(xprev_base),
    .req_fire_i(feat_req_fire), .rsp_fire_i(rsp_fire & in_pre), .addr_o(pre_adr), .len_o(feat_len),
    .last_o(feat_last), .row_o(feat_row), .row_start_o(row_start), .rsp_cur_o(rsp_is_cur), .rsp_b_o(rsp_b),
    .rsp_len_o(feat_rsp_len));
  genvar gch;
  generate
    for (gch = 0; gch < Channels; gch = gch + 1) begin : g_wch
      // channel gch fetches columns gch, gch + Channels, ...: Pc of them
      localparam integer Pc = (PePerLine - gch + Channels - 1) / Channels;
      wire [31:0] cwords = kb32 * Pc;
      /* verilator lint_off PINCONNECTEMPTY */
      top_w_agen #(.Words(PortWords), .LenW(LenW), .BidxW(BidxW), .TileW(TileW), .Col0(gch), .Stride(Channels)) u_wgen (
        .clk_i(clk_i), .rst_ni(rst_ni), .restart_i((in_wl | (in_comp & pf)) & enter_q), .kblk_i(kblk),
        .tile_i(in_comp ? pf_tile : tile_q), .words_i(pk), .cwords_i(cwords), .w_base_i(w_base),
        .req_fire_i(wreq_fire[gch]), .rsp_fire_i(wrsp_fire[gch]), .addr_o(wl_adr[gch*32 +: 32]),
        .len_o(w_len[gch*LenW +: LenW]), .last_o(), .issued_o(w_issued[gch]),
        .wr_bidx_o(w_bidx[gch*BidxW +: BidxW]), .wr_len_o(w_wr_len[gch*LenW +: LenW]), .wr_pe_o(w_pe[gch*8 +: 8]),
        .done_o(w_done[gch]));
      /* verilator lint_on PINCONNECTEMPTY */
    end
  endgenerate
  assign wl_loaded = &w_done;
  top_y_agen #(.BidxW(BidxW), .TileW(TileW), .Wpt(Wpt), .Words(PortWords), .LenW(LenW)) u_ygen (
    .clk_i(clk_i), .rst_ni(rst_ni), .restart_i(in_comp & enter_q), .g0_i(g0_q), .gn_i(gn_q), .tile_i(tile_q),
    .tiles_i(tiles), .yprev_base_i(yprev_base), .y_base_i(y_base), .rd_fire_i(yreq_fire),
    .wr_fire_i(wr_fire), .wr_last_i(wr_last), .rd_addr_o(yp_adr), .rd_len_o(y_len), .rd_last_o(y_rd_last),
    .wr_addr_o(o_adr),
    .wr_row_last_o(y_wr_row_last));

  // ---- Read responses: the pair register (PRE) --------------------------------------
  wire [Lanes-1:0]       pp_in_ready, pp_in_valid, pp_last;
  wire [Lanes*MemW-1:0]  pp_cur, pp_prev;
  wire [Lanes*BidxW-1:0] pp_bidx;
  wire                   pairs_empty;
  top_pair_reg #(.Lanes(Lanes), .Words(PortWords), .LenW(LenW), .BidxW(BidxW), .MemW(MemW)) u_pair (
    .clk_i(clk_i), .rst_ni(rst_ni), .refresh_i(refresh), .kblk_i(kblk), .rsp_fire_i(rsp_fire & in_pre),
    .rsp_cur_i(rsp_is_cur), .rsp_b_i(rsp_b), .rsp_len_i(feat_rsp_len), .rsp_data_i(ord_data),
    .free_o(pairs_free), .empty_o(pairs_empty), .lane_valid_o(pp_in_valid), .lane_ready_i(pp_in_ready),
    .lane_cur_o(pp_cur), .lane_prev_o(pp_prev), .lane_bidx_o(pp_bidx), .lane_last_o(pp_last));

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
  wire [Lanes-1:0]        bb_valid, bb_ready, bb_row_last, bb_ride;
  wire [Lanes*DataW-1:0]  bb_data;
  wire [Lanes*LabelW-1:0] bb_label;
  wire [Lanes*BidxW-1:0]  bb_bidx;
  wire                    bb_ovf;
  top_block_buffer #(.Lanes(Lanes), .Depth(BbDepth)) u_bb (
    .clk_i(clk_i), .rst_ni(rst_ni), .clear_i(in_pre & enter_q), .rewind_i(in_comp & enter_q),
    .wr_valid_i(pp_out_valid), .wr_data_i(pp_out_data), .wr_label_i(pp_out_label),
    .wr_bidx_i(pp_out_bidx), .wr_row_last_i(pp_out_row_last), .ride_o(bb_ride),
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
  wire [BidxW-1:0] rd_off   = bank ? bank_off : {BidxW{1'b0}};
  // One weight buffer per channel, holding its columns (PE p of the tile is
  // column p / Channels of buffer p mod Channels): each channel's responses
  // write their own banks, so the channels never conflict.
  generate
    if (Channels == 1) begin : g_wb1
      top_weight_buffer #(.Lanes(Lanes), .PePerLine(PePerLine), .Depth(WbDepth), .TileW(TileW), .Words(PortWords),
                          .LenW(LenW)) u_wb (
        .clk_i(clk_i), .rst_ni(rst_ni), .wr_en_i(wrsp_fire), .wr_bidx_i(w_bidx + (wr_bank ? bank_off : {BidxW{1'b0}})),
        .wr_len_i(w_wr_len), .wr_pe_i(w_pe),
        .wr_data_i(rd_rsp_data_i), .rd_req_i(w_req), .rd_addr_i(w_addr), .rd_data_o(w_data));
    end else begin : g_wbn
      for (gch = 0; gch < Channels; gch = gch + 1) begin : g_wb
        localparam integer Pc = (PePerLine - gch + Channels - 1) / Channels;
        wire [Lanes*Pc-1:0]        c_req;
        wire [Lanes*Pc*AddrPe-1:0] c_addr;
        wire [Lanes*Pc*MemW-1:0]   c_data;
        genvar gl2, gk;
        for (gl2 = 0; gl2 < Lanes; gl2 = gl2 + 1) begin : g_l
          for (gk = 0; gk < Pc; gk = gk + 1) begin : g_k
            localparam integer I = gl2 * PePerLine + gch + gk * Channels;   // PE of the array
            localparam integer J = gl2 * Pc + gk;                          // its bank here
            assign c_req[J] = w_req[I];
            assign c_addr[J*AddrPe +: AddrPe] = w_addr[I*AddrPe +: AddrPe];
            assign w_data[I*MemW +: MemW] = c_data[J*MemW +: MemW];
          end
        end
        top_weight_buffer #(.Lanes(Lanes), .PePerLine(Pc), .Depth(WbDepth), .TileW(TileW), .Words(PortWords),
                            .LenW(LenW)) u_wb (
          .clk_i(clk_i), .rst_ni(rst_ni), .wr_en_i(wrsp_fire[gch]),
          .wr_bidx_i(w_bidx[gch*BidxW +: BidxW] + (wr_bank ? bank_off : {BidxW{1'b0}})),
          .wr_len_i(w_wr_len[gch*LenW +: LenW]), .wr_pe_i(w_pe[gch*8 +: 8]),
          .wr_data_i(rd_rsp_data_i[gch*RspW +: RspW]), .rd_req_i(c_req), .rd_addr_i(c_addr), .rd_data_o(c_data));
      end
    end
  endgenerate

  wire [Lanes-1:0] line_en;
  genvar gl;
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
  top_out_acc #(.PePerLine(PePerLine), .FDepth(YfEnt), .Words(PortWords), .LenW(LenW)) u_acc (
    .clk_i(clk_i), .rst_ni(rst_ni), .refresh_i(refresh), .dy_shift_i(dy_shift),
    .push_i(in_comp & rsp_fire), .push_data_i(ord_data[YCw*MemW-1:0]), .count_o(yf_cnt),
    .pe_valid_i(pe_out_valid & in_comp), .pe_ready_o(pe_out_ready), .pe_data_i(pe_out_data),
    .wr_valid_o(wr_valid_o), .wr_ready_i(wr_ready_i), .wr_data_o(wr_data_o), .wr_len_o(wr_len_o),
    .wr_last_o(wr_last));
  assign wr_addr_o = o_adr[AddrW-1:0];

  // ---- Phase completion ------------------------------------------------------------
  top_row_admit #(.Lanes(Lanes), .Depth(BbDepth), .BidxW(BidxW)) u_adm (
    .clk_i(clk_i), .rst_ni(rst_ni), .clear_i(in_pre & enter_q), .wr_valid_i(pp_out_valid),
    .wr_row_last_i(pp_out_row_last), .wr_ride_i(bb_ride), .line_en_i(line_en), .rows_i(feat_row), .gn_i(gn_q),
    .row_beats_i(row_beats), .fit_o(adm_fit), .closed_o(adm_closed), .done_o(lanes_closed));
  // the group ends before row feat_row: it does not fit although every requested row has closed
  assign pre_cut = in_pre && condensed && !enter_q && !idone && row_start && !adm_fit && adm_closed;
  wire pre_done  = in_pre && !enter_q && idone && os_empty && pairs_empty && lanes_closed;
  wire wl_done   = !enter_q && wl_loaded;
  wire comp_done = in_comp && wr_fire && wr_last && y_wr_row_last;

  top_phase_ctrl #(.BidxW(BidxW), .TileW(TileW)) u_ctrl (
    .clk_i(clk_i), .rst_ni(rst_ni), .start_i(start), .cfg_err_i(cfg_err), .tile_outer_i(tile_outer),
    .overlap_i(overlap), .rows_i(rows), .grp_rows_i(grp_rows), .tiles_i(tiles), .pre_cut_i(pre_cut),
    .cut_row_i(feat_row), .pre_done_i(pre_done), .wl_done_i(wl_done), .comp_done_i(comp_done),
    .busy_o(busy), .done_o(done), .err_o(err), .in_pre_o(in_pre), .in_wl_o(in_wl), .in_comp_o(in_comp),
    .enter_o(enter_q), .g0_o(g0_q), .gn_o(gn_q), .tile_o(tile_q), .pf_o(pf), .pf_tile_o(pf_tile),
    .bank_o(bank), .comp_fin_o(comp_fin));

  // ---- Performance counters --------------------------------------------------------
  top_perf_cnt #(.Lanes(Lanes)) u_cnt (
    .clk_i(clk_i), .rst_ni(rst_ni), .clear_i(start && !busy && cfg_err == ErrNone), .busy_i(busy),
    .rd_stall_i(|(rd_req_valid_o & ~rd_req_ready_i)), .wr_stall_i(wr_valid_o && !wr_ready_i),
    .rsp_wait_i(!os_empty && !(|rd_rsp_valid_i)), .beat_i(pe_in_valid & pe_in_ready),
    .blk_valid_i(pp_out_valid), .blk_label_i(pp_out_label), .pre_i(in_pre),
    .wload_i(in_wl || (in_comp && comp_fin)), .comp_i(in_comp && !comp_fin), .cnt_o(cnt_flat));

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

  // ---- Assertions on the top's ports (docs/verification.md "Named assertions") ------
  // The read port's ordering and counts are checked in top_rd_arb (u_arb), the
  // pair register's in top_pair_reg (u_pair).
  `PRIM_ASSERT(PortWordsLegal_A, PortWords >= 1 && PortWords <= Lanes && (PortWords & (PortWords - 1)) == 0)
  `PRIM_ASSERT(ChannelsLegal_A, Channels >= 1 && Channels <= PePerLine)
  `PRIM_ASSERT(BbNoOverflow_A, !bb_ovf)
  // Register port: STATUS says what busy_o / done_o say; ERR is ERR_CODE != 0;
  // a layer is either running or done, never both; busy means one phase.
  // (STATUS fields: the SPECVLA_STATUS_* defines of rtl/specvla_top_spec.toml)
  `PRIM_ASSERT(StatusPorts_A, reg_addr_i != `SPECVLA_REG_STATUS || (reg_rdata_o[`SPECVLA_STATUS_DONE_LSB] == done_o && reg_rdata_o[`SPECVLA_STATUS_BUSY_LSB] == busy_o))
  `PRIM_ASSERT(StatusErr_A, reg_addr_i != `SPECVLA_REG_STATUS || reg_rdata_o[`SPECVLA_STATUS_ERR_LSB] == (reg_rdata_o[`SPECVLA_STATUS_ERR_CODE_LSB +: `SPECVLA_STATUS_ERR_CODE_W] != `SPECVLA_STATUS_ERR_CODE_W'd0))
  `PRIM_ASSERT(BusyNotDone_A, !(busy_o && done_o))
  `PRIM_ASSERT(BusyIsPhase_A, busy_o == (in_pre || in_wl || in_comp))
  // Memory ports: quiet while idle; Y_t written only in COMP; a stalled write
  // keeps its address and data; responses are taken only while a layer runs.
  `PRIM_ASSERT(IdleQuiet_A, busy_o || !((|rd_req_valid_o) || wr_valid_o || (|rd_rsp_ready_o)))
  `PRIM_ASSERT(WrInComp_A, !wr_valid_o || in_comp)
  `PRIM_ASSERT_STABLE(WrStable_A, wr_valid_o, wr_ready_i, {wr_addr_o, wr_len_o, wr_data_o}, AddrW + LenW + PortWords * MemW)

`ifdef SPECVLA_ASSERT
  // Register writes while BUSY are ignored (docs/arch.md register map): the
  // configuration the datapath sees does not change across such a write.
  localparam integer CfgW = 5 + 2 * ThrW + QmW + QshW + 4 + 3 * BidxW + TileW + 5 * 32;
  wire [CfgW-1:0] cfg_now = {refresh, tile_outer, condensed, overlap, start, tz, th, qm, qsh, dy_shift, rows, kblk,
                             grp_rows, tiles, xcur_base, xprev_base, w_base, yprev_base, y_base};
  reg             we_busy_q;
  reg [CfgW-1:0]  cfg_q;
  always @(posedge clk_i or negedge rst_ni) begin : WriteWhileBusyIgnored_A
    if (!rst_ni) begin
      we_busy_q <= 1'b0;
    end else begin
      if (we_busy_q && cfg_now != cfg_q)
        $error("%m: assertion failed: a register write while BUSY changed the configuration");
      we_busy_q <= reg_we_i && busy_o;
    end
  end
  always @(posedge clk_i) cfg_q <= cfg_now;
`endif
endmodule
