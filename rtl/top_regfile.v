// Register file of the accelerator top (docs/arch.md "Accelerator top",
// register map). A simple synchronous write / combinational read port of
// 32-bit registers at word addresses 0..63. Configuration registers are
// ignored while a layer runs (busy_i); counters are read-only and live in the
// top. Unmapped addresses read 0. CTRL bit 0 (START) is a write-only pulse;
// bit 3 (CONDENSED) makes GRP_ROWS a cap and sizes each row group by the
// beats the block buffer actually holds (rtl/top_row_admit.v); bit 4
// (OVERLAP) double-buffers the weight tiles (rtl/top_phase_ctrl.v).
`include "specvla_params.vh"
`include "prim_assert.vh"

module top_regfile #(
  parameter integer ThrW   = `SPECVLA_THR_W,
  parameter integer QmW    = `SPECVLA_QM_W,
  parameter integer QshW   = `SPECVLA_QSH_W,
  parameter integer BidxW  = `SPECVLA_BIDX_W,
  parameter integer TileW  = 12,
  parameter integer Dims   = `SPECVLA_SP_DIMS,
  parameter integer CoefW  = `SPECVLA_SP_COEF_W,
  parameter integer SpThrW = `SPECVLA_SP_THR_W,
  parameter integer NCnt   = 10
) (
  input  wire                 clk_i,
  input  wire                 rst_ni,
  input  wire                 reg_we_i,
  input  wire [5:0]           reg_addr_i,
  input  wire [31:0]          reg_wdata_i,
  output reg  [31:0]          reg_rdata_o,
  // status and counters from the top
  input  wire                 busy_i,
  input  wire                 done_i,
  input  wire [3:0]           err_code_i,    // 0: the last START ran; else the limit it violated
  input  wire [NCnt*32-1:0]   cnt_i,
  // configuration
  output wire                 start_o,
  output reg                  refresh_o,
  output reg                  tile_outer_o,
  output reg                  condensed_o,
  output reg                  overlap_o,
  output reg  [ThrW-1:0]      tz_o,
  output reg  [ThrW-1:0]      th_o,
  output reg  [QmW-1:0]       qm_o,
  output reg  [QshW-1:0]      qsh_o,
  output reg  [3:0]           dy_shift_o,
  output reg  [BidxW-1:0]     rows_o,
  output reg  [BidxW-1:0]     kblk_o,
  output reg  [TileW-1:0]     tiles_o,
  output reg  [BidxW-1:0]     grp_rows_o,
  output reg  [31:0]          xcur_base_o,
  output reg  [31:0]          xprev_base_o,
  output reg  [31:0]          w_base_o,
  output reg  [31:0]          yprev_base_o,
  output reg  [31:0]          y_base_o,
  output reg  [Dims*CoefW-1:0] sp_coef_o,
  output reg  [SpThrW-1:0]    sp_ts_o,
  output reg  [SpThrW-1:0]    sp_td_o
);
  localparam [5:0] ACtrl = 6'd0, AStatus = 6'd1, ATz = 6'd2, ATh = 6'd3, AQm = 6'd4, AQsh = 6'd5,
                   AShift = 6'd6, ARows = 6'd7, AKblk = 6'd8, ATiles = 6'd9, AGrp = 6'd10,
                   AXcur = 6'd11, AXprev = 6'd12, AW = 6'd13, AYprev = 6'd14, AY = 6'd15,
                   ACnt0 = 6'd16, ACoef0 = 6'd40, ATsLo = 6'd47, ATsHi = 6'd48, ATdLo = 6'd49,
                   ATdHi = 6'd50;

  wire we = reg_we_i & ~busy_i;
  assign start_o = we & (reg_addr_i == ACtrl) & reg_wdata_i[0];

  integer k;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      refresh_o <= 1'b0;  tile_outer_o <= 1'b0;  condensed_o <= 1'b0;  overlap_o <= 1'b0;  tz_o <= {ThrW{1'b0}};  th_o <= {ThrW{1'b1}};
      qm_o <= {{(QmW-1){1'b0}}, 1'b1};  qsh_o <= {QshW{1'b0}};  dy_shift_o <= 4'd0;
      rows_o <= {BidxW{1'b0}};  kblk_o <= {BidxW{1'b0}};  tiles_o <= {TileW{1'b0}};
      grp_rows_o <= {BidxW{1'b0}};
      xcur_base_o <= 32'd0;  xprev_base_o <= 32'd0;  w_base_o <= 32'd0;
      yprev_base_o <= 32'd0;  y_base_o <= 32'd0;
      sp_coef_o <= {(Dims*CoefW){1'b0}};  sp_ts_o <= {SpThrW{1'b0}};  sp_td_o <= {SpThrW{1'b0}};
    end else if (we) begin
      case (reg_addr_i)
        ACtrl: begin
          refresh_o    <= reg_wdata_i[1];
          tile_outer_o <= reg_wdata_i[2];
          condensed_o  <= reg_wdata_i[3];
          overlap_o    <= reg_wdata_i[4];
        end
        ATz:    tz_o         <= reg_wdata_i[ThrW-1:0];
        ATh:    th_o         <= reg_wdata_i[ThrW-1:0];
        AQm:    qm_o         <= reg_wdata_i[QmW-1:0];
        AQsh:   qsh_o        <= reg_wdata_i[QshW-1:0];
        AShift: dy_shift_o   <= reg_wdata_i[3:0];
        ARows:  rows_o       <= reg_wdata_i[BidxW-1:0];
        AKblk:  kblk_o       <= reg_wdata_i[BidxW-1:0];
        ATiles: tiles_o      <= reg_wdata_i[TileW-1:0];
        AGrp:   grp_rows_o   <= reg_wdata_i[BidxW-1:0];
        AXcur:  xcur_base_o  <= reg_wdata_i;
        AXprev: xprev_base_o <= reg_wdata_i;
        AW:     w_base_o     <= reg_wdata_i;
        AYprev: yprev_base_o <= reg_wdata_i;
        AY:     y_base_o     <= reg_wdata_i;
        ATsLo:  sp_ts_o[31:0] <= reg_wdata_i;
        ATsHi:  sp_ts_o[SpThrW-1:32] <= reg_wdata_i[SpThrW-33:0];
        ATdLo:  sp_td_o[31:0] <= reg_wdata_i;
        ATdHi:  sp_td_o[SpThrW-1:32] <= reg_wdata_i[SpThrW-33:0];
        default: begin
          for (k = 0; k < Dims; k = k + 1)
            if (reg_addr_i == ACoef0 + k[5:0]) sp_coef_o[k*CoefW +: CoefW] <= reg_wdata_i[CoefW-1:0];
        end
      endcase
    end
  end

  integer r;
  always @* begin
    reg_rdata_o = 32'd0;
    case (reg_addr_i)
      ACtrl:   reg_rdata_o = {27'd0, overlap_o, condensed_o, tile_outer_o, refresh_o, 1'b0};
      AStatus: reg_rdata_o = {24'd0, err_code_i, 1'b0, (err_code_i != 4'd0), done_i, busy_i};
      ATz:     reg_rdata_o = {{(32-ThrW){1'b0}}, tz_o};
      ATh:     reg_rdata_o = {{(32-ThrW){1'b0}}, th_o};
      AQm:     reg_rdata_o = {{(32-QmW){1'b0}}, qm_o};
      AQsh:    reg_rdata_o = {{(32-QshW){1'b0}}, qsh_o};
      AShift:  reg_rdata_o = {28'd0, dy_shift_o};
      ARows:   reg_rdata_o = {{(32-BidxW){1'b0}}, rows_o};
      AKblk:   reg_rdata_o = {{(32-BidxW){1'b0}}, kblk_o};
      ATiles:  reg_rdata_o = {{(32-TileW){1'b0}}, tiles_o};
      AGrp:    reg_rdata_o = {{(32-BidxW){1'b0}}, grp_rows_o};
      AXcur:   reg_rdata_o = xcur_base_o;
      AXprev:  reg_rdata_o = xprev_base_o;
      AW:      reg_rdata_o = w_base_o;
      AYprev:  reg_rdata_o = yprev_base_o;
      AY:      reg_rdata_o = y_base_o;
      ATsLo:   reg_rdata_o = sp_ts_o[31:0];
      ATsHi:   reg_rdata_o = {{(64-SpThrW){1'b0}}, sp_ts_o[SpThrW-1:32]};
      ATdLo:   reg_rdata_o = sp_td_o[31:0];
      ATdHi:   reg_rdata_o = {{(64-SpThrW){1'b0}}, sp_td_o[SpThrW-1:32]};
      default: begin
        for (r = 0; r < NCnt; r = r + 1)
          if (reg_addr_i == ACnt0 + r[5:0]) reg_rdata_o = cnt_i[r*32 +: 32];
        for (r = 0; r < Dims; r = r + 1)
          if (reg_addr_i == ACoef0 + r[5:0]) reg_rdata_o = {{(32-CoefW){1'b0}}, sp_coef_o[r*CoefW +: CoefW]};
      end
    endcase
  end
  // cover points (make coverage): each rejected configuration, by the code the
  // top reports in STATUS.ERR_CODE (specvla_top: 1 zero shape, 2 weight buffer,
  // 3 block buffer, 4 weight double buffer), and a configuration write refused while busy
  `PRIM_COVER(RejectShape_C, err_code_i == 4'd1)
  `PRIM_COVER(RejectWbuf_C, err_code_i == 4'd2)
  `PRIM_COVER(RejectBbuf_C, err_code_i == 4'd3)
  `PRIM_COVER(RejectDbuf_C, err_code_i == 4'd4)
  `PRIM_COVER(WriteWhileBusy_C, reg_we_i && busy_i)

`ifdef SPECVLA_FORMAL
  // Error paths, proven by formal/formal.py (Yosys SAT k-induction from reset):
  // a write while busy changes nothing and starts nothing; reads of unmapped
  // addresses and of the write-only START bit return 0.
  localparam integer CfgW = 4 + 2 * ThrW + QmW + QshW + 4 + 3 * BidxW + TileW + 5 * 32 + Dims * CoefW + 2 * SpThrW;
  wire [CfgW-1:0] f_cfg = {refresh_o, tile_outer_o, condensed_o, overlap_o, tz_o, th_o, qm_o, qsh_o, dy_shift_o, rows_o, kblk_o, tiles_o,
                           grp_rows_o, xcur_base_o, xprev_base_o, w_base_o, yprev_base_o, y_base_o, sp_coef_o,
                           sp_ts_o, sp_td_o};
  reg             f_busy_q;
  reg [CfgW-1:0]  f_cfg_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) f_busy_q <= 1'b0;
    else         f_busy_q <= busy_i;
  end
  always @(posedge clk_i) f_cfg_q <= f_cfg;
  wire f_unmapped = (reg_addr_i >= ACnt0 + NCnt[5:0] && reg_addr_i < ACoef0) ||
                    (reg_addr_i >= ACoef0 + Dims[5:0] && reg_addr_i < ATsLo) || reg_addr_i > ATdHi;
  always @* begin
    if (f_busy_q) assert (f_cfg == f_cfg_q);
    if (start_o) assert (!busy_i);
    if (f_unmapped) assert (reg_rdata_o == 32'd0);
    if (reg_addr_i == ACtrl) assert (!reg_rdata_o[0]);
  end
`endif
endmodule
