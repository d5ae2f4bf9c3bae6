// SpecVLA preprocessing module: Lanes independent preproc_lane instances that
// share one configuration (docs/numerics.md §6, docs/arch.md "Preprocessing
// module"). Each lane has its own valid/ready input and output stream; the
// per-lane buses are flattened, lane l at [l*W +: W] of each bus.
//
// Component count for the paper's configuration (Lanes = 8, Block = 32), cf.
// the paper's area table "8x32 subtractors, 8x32 multipliers, 5-stage adder
// trees, 8 KB block buffer":
//   8 x 32 residual subtractors (17-bit)
//   8 five-level adder trees of 31 adders each (label generators) + 8 x 2 comparators
//   8 x 32 quantizer multipliers (17 x 16 bit) with round/shift/saturate
//   8 block buffers of 5 entries x 275 bits = 11000 bits (~1.3 KiB) in total;
//   they are output skid buffers only. The paper's 8 KB buffer also stages
//   residual blocks fetched from DRAM, which this module leaves to the feeder.
//
// The configuration (cfg_*) must be held stable while any block of a stream is
// in flight (see preproc_lane.v). Which blocks go to which lane is the
// feeder's choice; the accelerator top stripes block b of a row to lane b % Lanes.
`include "specvla_params.vh"

module preproc #(
  parameter integer Lanes  = `SPECVLA_LANES,
  parameter integer Block  = `SPECVLA_BLOCK,
  parameter integer XW     = `SPECVLA_X_W,
  parameter integer ThrW   = `SPECVLA_THR_W,
  parameter integer QmW    = `SPECVLA_QM_W,
  parameter integer QshW   = `SPECVLA_QSH_W,
  parameter integer LpW    = `SPECVLA_LP_W,
  parameter integer HpW    = `SPECVLA_HP_W,
  parameter integer LabelW = `SPECVLA_LABEL_W,
  parameter integer BidxW  = `SPECVLA_BIDX_W
) (
  input  wire                        clk_i,
  input  wire                        rst_ni,
  input  wire [ThrW-1:0]             cfg_tz_i,
  input  wire [ThrW-1:0]             cfg_th_i,
  input  wire [QmW-1:0]              cfg_qm_i,
  input  wire [QshW-1:0]             cfg_qsh_i,
  input  wire [Lanes-1:0]            in_valid_i,
  output wire [Lanes-1:0]            in_ready_o,
  input  wire [Lanes*Block*XW-1:0]   in_cur_i,
  input  wire [Lanes*Block*XW-1:0]   in_prev_i,
  input  wire [Lanes*BidxW-1:0]      in_bidx_i,
  input  wire [Lanes-1:0]            in_row_last_i,
  output wire [Lanes-1:0]            out_valid_o,
  input  wire [Lanes-1:0]            out_ready_i,
  output wire [Lanes*Block*LpW-1:0]  out_data_o,
  output wire [Lanes*LabelW-1:0]     out_label_o,
  output wire [Lanes*BidxW-1:0]      out_bidx_o,
  output wire [Lanes-1:0]            out_row_last_o
);
  genvar gl;
  generate
    for (gl = 0; gl < Lanes; gl = gl + 1) begin : g_lane
      preproc_lane #(
        .Block  (Block),
        .XW     (XW),
        .ThrW   (ThrW),
        .QmW    (QmW),
        .QshW   (QshW),
        .LpW    (LpW),
        .HpW    (HpW),
        .LabelW (LabelW),
        .BidxW  (BidxW)
      ) u_lane (
        .clk_i          (clk_i),
        .rst_ni         (rst_ni),
        .cfg_tz_i       (cfg_tz_i),
        .cfg_th_i       (cfg_th_i),
        .cfg_qm_i       (cfg_qm_i),
        .cfg_qsh_i      (cfg_qsh_i),
        .in_valid_i     (in_valid_i[gl]),
        .in_ready_o     (in_ready_o[gl]),
        .in_cur_i       (in_cur_i[gl*Block*XW +: Block*XW]),
        .in_prev_i      (in_prev_i[gl*Block*XW +: Block*XW]),
        .in_bidx_i      (in_bidx_i[gl*BidxW +: BidxW]),
        .in_row_last_i  (in_row_last_i[gl]),
        .out_valid_o    (out_valid_o[gl]),
        .out_ready_i    (out_ready_i[gl]),
        .out_data_o     (out_data_o[gl*Block*LpW +: Block*LpW]),
        .out_label_o    (out_label_o[gl*LabelW +: LabelW]),
        .out_bidx_o     (out_bidx_o[gl*BidxW +: BidxW]),
        .out_row_last_o (out_row_last_o[gl])
      );
    end
  endgenerate
endmodule
