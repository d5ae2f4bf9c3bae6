// One lane of the SpecVLA preprocessing module (docs/numerics.md §2-6,
// docs/arch.md "Preprocessing module").
//
// Per input block (Block elements of X_t and X_{t-1}) the lane computes the
// residual, the block sum S = sum |dX|, the block class (two comparators against
// T_z and T_h), the quantized codes (multiply by M, round half up, shift by SH,
// saturate to 4 or 8 bits by class), splits a high block into its low-bit
// (label 1, unsigned) and high-bit (label 2, signed) components and drops zero
// blocks (a zero block that closes its row becomes a label-3 row marker).
//
// Components of one lane (Block = 32), i.e. the paper's 8 x 32 / 8 x 32 / 5-stage
// figures for the LANES = 8 top (rtl/preproc.v):
//   Block (32) subtractors      DW = 17-bit results (residual subtractor group)
//   Block (32) absolute values  + one 5-level adder tree (31 adders, 16..21 bits)
//   2 comparators               S < T_z, S > T_h (22 bits)
//   Block (32) multipliers      17 x 16 bits signed x unsigned (quantizer)
//   Block (32) round/shift/saturate units (34-bit add, arithmetic shift, clamp)
//   a FifoDepth (5) entry block buffer of Block*8 + 19 bits each (output skid;
//   rtl/prim_fifo_sync.v)
//
// Pipeline (one block per cycle, no stall inside the pipeline):
//   S1  residual dX = cur - prev                                  (register s1_*)
//   S2  |dX|, adder tree levels 1..3; products dX * M             (register s2_*)
//   S3  adder tree levels 4..5; round, shift, saturate to q8, q4  (register s3_*)
//   S3->buffer: compare S with T_z/T_h, select the codes, drop zero blocks
//   buffer head -> output: one beat (low, marker) or two beats (high)
//
// Flow control: the pipeline never stalls. A block is accepted only if the
// buffer has room for it and for every block already in S1..S3 (credit count),
// so in_ready_o is a function of registers only: there is no combinational path
// from out_ready_i to in_ready_o, and out_valid_o/out_* come from registers
// through the beat-select mux only. With out_ready_i held high the lane accepts
// a block every cycle (steady-state occupancy 4 of 5); a high block occupies
// the output for two cycles, so a run of high blocks halves the input rate.
// Latency: a block accepted in cycle t (at the clock edge ending it) has its
// first beat on the output in cycle t+4, unless the output is stalled.
//
// Configuration (cfg_*) is sampled combinationally by S2 (M), S3 (SH) and the
// class decision (T_z, T_h); the user must hold it stable while any block is
// in flight, i.e. from the first accepted block of a stream until its last
// beat has left (or reset the lane when changing it mid-stream).
//
// Requirements: Block a power of two, >= 4.
`include "specvla_params.vh"
`include "prim_assert.vh"

module preproc_lane #(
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
  input  wire                  clk_i,
  input  wire                  rst_ni,
  // configuration, shared by all lanes; stable during a stream
  input  wire [ThrW-1:0]       cfg_tz_i,
  input  wire [ThrW-1:0]       cfg_th_i,
  input  wire [QmW-1:0]        cfg_qm_i,
  input  wire [QshW-1:0]       cfg_qsh_i,
  // input blocks
  input  wire                  in_valid_i,
  output wire                  in_ready_o,
  input  wire [Block*XW-1:0]   in_cur_i,
  input  wire [Block*XW-1:0]   in_prev_i,
  input  wire [BidxW-1:0]      in_bidx_i,
  input  wire                  in_row_last_i,
  // condensed output beats
  output wire                  out_valid_o,
  input  wire                  out_ready_i,
  output wire [Block*LpW-1:0]  out_data_o,
  output wire [LabelW-1:0]     out_label_o,
  output wire [BidxW-1:0]      out_bidx_o,
  output wire                  out_row_last_o
);
  // ---- derived widths ---------------------------------------------------------
  localparam integer DW       = XW + 1;               // residual (numerics §2)
  localparam integer AbsW     = DW - 1;               // |dX| <= 2^(XW) - 1
  localparam integer Log2Blk  = $clog2(Block);
  localparam integer SumW     = AbsW + Log2Blk;       // block sum (numerics §3)
  localparam integer Log2Part = Log2Blk / 2;          // tree levels done in S3
  localparam integer NumPart  = 1 << Log2Part;        // partial sums registered in S2
  localparam integer PartLen  = Block / NumPart;      // leaves per S2 subtree
  localparam integer PartW    = AbsW + Log2Blk - Log2Part;
  localparam integer ProdW    = DW + QmW + 1;         // s17 * u16 -> s34 (numerics §4)
  localparam integer CmpW     = (ThrW > SumW) ? ThrW : SumW;
  localparam integer EntW     = 2 + Block * HpW + BidxW + 1;  // kind, codes, bidx, row_last
  localparam integer FifoDepth = 5;                   // 3 pipeline stages + 2 (full rate)
  localparam integer CntW     = 3;                    // $clog2(FifoDepth + 1): holds 0..FifoDepth
  // Credit count: buffer occupancy plus the (up to 3) blocks in S1..S3. Wide
  // enough for any value of its operands (7 + 3), so a broken invariant shows
  // as a count above FifoDepth instead of wrapping back below it.
  localparam integer CredW    = 4;

  // buffer entry kinds
  localparam [1:0] KindLow    = 2'd0;
  localparam [1:0] KindHigh   = 2'd1;
  localparam [1:0] KindMarker = 2'd2;

  localparam [LabelW-1:0] LabelLow   = 0;
  localparam [LabelW-1:0] LabelHiLo  = 1;
  localparam [LabelW-1:0] LabelHiHi  = 2;
  localparam [LabelW-1:0] LabelMark  = 3;

  genvar ge;

  // ---- flow control -------------------------------------------------------------
  reg             s1_valid_q, s2_valid_q, s3_valid_q;
  wire [CntW-1:0] fifo_cnt;   // block buffer occupancy
  wire [CredW-1:0] in_flight = {{(CredW-CntW){1'b0}}, fifo_cnt} + {{(CredW-1){1'b0}}, s1_valid_q}
                               + {{(CredW-1){1'b0}}, s2_valid_q} + {{(CredW-1){1'b0}}, s3_valid_q};
  assign in_ready_o = (in_flight < FifoDepth[CredW-1:0]);
  wire in_fire = in_valid_i & in_ready_o;

  // ---- S1: residual subtractor group ------------------------------------------------
  reg [Block*DW-1:0] s1_dx_q;
  reg [BidxW-1:0]    s1_bidx_q;
  reg                s1_last_q;
  wire [Block*DW-1:0] s1_dx_d;
  generate
    for (ge = 0; ge < Block; ge = ge + 1) begin : g_sub
      assign s1_dx_d[ge*DW +: DW] = {in_cur_i[ge*XW + XW - 1], in_cur_i[ge*XW +: XW]}
                                  - {in_prev_i[ge*XW + XW - 1], in_prev_i[ge*XW +: XW]};
    end
  endgenerate

  always @(posedge clk_i) begin
    if (in_fire) begin
      s1_dx_q   <= s1_dx_d;
      s1_bidx_q <= in_bidx_i;
      s1_last_q <= in_row_last_i;
    end
  end

  // ---- S2: |dX|, adder tree levels 1..(Log2Blk-Log2Part), multipliers -----------------
  wire [Block*AbsW-1:0]   s1_abs;
  wire [NumPart*PartW-1:0] s2_part_d;
  wire [Block*ProdW-1:0]  s2_prod_d;
  generate
    for (ge = 0; ge < Block; ge = ge + 1) begin : g_abs_mul
      wire signed [DW-1:0] dx = s1_dx_q[ge*DW +: DW];
      // |dX| <= 2^XW - 1 fits AbsW bits, and the low AbsW bits of -dX depend only
      // on the low AbsW bits of dX (numerics §3)
      wire        [AbsW-1:0] neg = -s1_dx_q[ge*DW +: AbsW];
      assign s1_abs[ge*AbsW +: AbsW] = dx[DW-1] ? neg : s1_dx_q[ge*DW +: AbsW];
      wire signed [QmW:0]     m = {1'b0, cfg_qm_i};
      wire signed [ProdW-1:0] p = dx * m;   // s17 * s17 (M zero-extended) -> s34, exact
      assign s2_prod_d[ge*ProdW +: ProdW] = p;
    end
    for (ge = 0; ge < NumPart; ge = ge + 1) begin : g_part
      preproc_adder_tree #(
        .NumIn (PartLen),
        .InW   (AbsW),
        .OutW  (PartW)
      ) u_tree (
        .in_i  (s1_abs[ge*PartLen*AbsW +: PartLen*AbsW]),
        .sum_o (s2_part_d[ge*PartW +: PartW])
      );
    end
  endgenerate

  reg [NumPart*PartW-1:0] s2_part_q;
  reg [Block*ProdW-1:0]   s2_prod_q;
  reg [BidxW-1:0]         s2_bidx_q;
  reg                     s2_last_q;
  always @(posedge clk_i) begin
    if (s1_valid_q) begin
      s2_part_q <= s2_part_d;
      s2_prod_q <= s2_prod_d;
      s2_bidx_q <= s1_bidx_q;
      s2_last_q <= s1_last_q;
    end
  end

  // ---- S3: adder tree levels to the root; round half up, shift, saturate ------------
  wire [SumW-1:0] s3_sum_d;
  preproc_adder_tree #(
    .NumIn (NumPart),
    .InW   (PartW),
    .OutW  (SumW)
  ) u_root (
    .in_i  (s2_part_q),
    .sum_o (s3_sum_d)
  );

  // 2^(SH-1), or 0 for SH = 0 (then r = p)
  wire [ProdW-1:0] half = (cfg_qsh_i == {QshW{1'b0}}) ? {ProdW{1'b0}}
                        : ({{(ProdW-1){1'b0}}, 1'b1} << (cfg_qsh_i - {{(QshW-1){1'b0}}, 1'b1}));
  localparam signed [ProdW-1:0] HpMax = (1 << (HpW - 1)) - 1;
  localparam signed [ProdW-1:0] HpMin = -(1 << (HpW - 1));
  localparam signed [ProdW-1:0] LpMax = (1 << (LpW - 1)) - 1;
  localparam signed [ProdW-1:0] LpMin = -(1 << (LpW - 1));

  wire [Block*HpW-1:0] s3_q8_d;
  wire [Block*LpW-1:0] s3_q4_d;
  generate
    for (ge = 0; ge < Block; ge = ge + 1) begin : g_quant
      // |p| < 2^32 and half <= 2^30: the sum fits s34 without overflow
      wire signed [ProdW-1:0] rnd = s2_prod_q[ge*ProdW +: ProdW] + half;
      wire signed [ProdW-1:0] r   = rnd >>> cfg_qsh_i;
      assign s3_q8_d[ge*HpW +: HpW] = (r > HpMax) ? HpMax[HpW-1:0]
                                    : (r < HpMin) ? HpMin[HpW-1:0] : r[HpW-1:0];
      assign s3_q4_d[ge*LpW +: LpW] = (r > LpMax) ? LpMax[LpW-1:0]
                                    : (r < LpMin) ? LpMin[LpW-1:0] : r[LpW-1:0];
    end
  endgenerate

  reg [SumW-1:0]      s3_sum_q;
  reg [Block*HpW-1:0] s3_q8_q;
  reg [Block*LpW-1:0] s3_q4_q;
  reg [BidxW-1:0]     s3_bidx_q;
  reg                 s3_last_q;
  always @(posedge clk_i) begin
    if (s2_valid_q) begin
      s3_sum_q  <= s3_sum_d;
      s3_q8_q   <= s3_q8_d;
      s3_q4_q   <= s3_q4_d;
      s3_bidx_q <= s2_bidx_q;
      s3_last_q <= s2_last_q;
    end
  end

  // ---- label generator comparators and code select --------------------------------
  wire [CmpW-1:0] sum_ext = {{(CmpW-SumW){1'b0}}, s3_sum_q};
  wire [CmpW-1:0] tz_ext  = {{(CmpW-ThrW){1'b0}}, cfg_tz_i};
  wire [CmpW-1:0] th_ext  = {{(CmpW-ThrW){1'b0}}, cfg_th_i};
  wire is_zero = (sum_ext < tz_ext);            // zero has priority (numerics §3)
  wire is_high = ~is_zero & (sum_ext > th_ext);
  wire [1:0] kind = is_zero ? KindMarker : (is_high ? KindHigh : KindLow);

  wire [Block*HpW-1:0] codes;
  generate
    for (ge = 0; ge < Block; ge = ge + 1) begin : g_sel
      assign codes[ge*HpW +: HpW] = is_zero ? {HpW{1'b0}}
                                  : is_high ? s3_q8_q[ge*HpW +: HpW]
                                  : {{(HpW-LpW){1'b0}}, s3_q4_q[ge*LpW +: LpW]};
    end
  endgenerate

  // a zero block is dropped unless it closes its row (then it is a row marker)
  wire           fifo_wr  = s3_valid_q & (~is_zero | s3_last_q);
  wire [EntW-1:0] fifo_din = {kind, codes, s3_bidx_q, s3_last_q};

  // ---- block buffer (FIFO) and beat expansion -------------------------------------------
  // The credit count keeps a write from meeting a full buffer (FifoNoDrop_A).
  reg                 phase_q;   // 1: the high-bit beat of a high block is next
  wire [EntW-1:0]     head;
  wire                fifo_wready;
  wire                fifo_rd_req;   // the head leaves with this beat (if the output fires)

  prim_fifo_sync #(
    .Width (EntW),
    .Depth (FifoDepth)
  ) u_fifo (
    .clk_i    (clk_i),
    .rst_ni   (rst_ni),
    .wvalid_i (fifo_wr),
    .wready_o (fifo_wready),
    .wdata_i  (fifo_din),
    .rvalid_o (out_valid_o),
    .rready_i (fifo_rd_req),
    .rdata_o  (head),
    .depth_o  (fifo_cnt)
  );

  wire [1:0]          head_kind = head[EntW-1 -: 2];
  wire [Block*HpW-1:0] head_code = head[EntW-3 -: Block*HpW];
  wire [BidxW-1:0]    head_bidx = head[1 +: BidxW];
  wire                head_last = head[0];
  wire                head_high = (head_kind == KindHigh);

  wire out_fire = out_valid_o & out_ready_i;
  assign fifo_rd_req = out_ready_i & (~head_high | phase_q);

  reg [LabelW-1:0] label;
  always @* begin
    case (head_kind)
      KindLow:    label = LabelLow;
      KindHigh:   label = phase_q ? LabelHiHi : LabelHiLo;
      KindMarker: label = LabelMark;
      default:    label = LabelMark;
    endcase
  end
  assign out_label_o    = label;
  assign out_bidx_o     = head_bidx;
  assign out_row_last_o = head_last & (~head_high | phase_q);
  generate
    for (ge = 0; ge < Block; ge = ge + 1) begin : g_out
      assign out_data_o[ge*LpW +: LpW] = (head_high & phase_q) ? head_code[ge*HpW + LpW +: LpW]
                                                               : head_code[ge*HpW +: LpW];
    end
  endgenerate

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_valid_q <= 1'b0;
      s2_valid_q <= 1'b0;
      s3_valid_q <= 1'b0;
      phase_q    <= 1'b0;
    end else begin
      s1_valid_q <= in_fire;
      s2_valid_q <= s1_valid_q;
      s3_valid_q <= s2_valid_q;
      if (out_fire & head_high) phase_q <= ~phase_q;
    end
  end

  // ---- assertions (simulation: SPECVLA_ASSERT; proofs: SPECVLA_FORMAL, formal/formal.py) ----
  // With u_fifo's own (count, pointers, queue order): credit <= depth, so no
  // block is ever dropped; the second beat of a high block is pending only while
  // that block is the head; a stalled output beat stays valid and unchanged.
  localparam integer OutW = LabelW + BidxW + 1 + Block * LpW;
  wire [OutW-1:0] out_beat = {out_label_o, out_bidx_o, out_row_last_o, out_data_o};
  `PRIM_ASSERT(CreditInRange_A, in_flight <= FifoDepth[CredW-1:0])
  `PRIM_ASSERT(FifoNoDrop_A, !(fifo_wr && !fifo_wready))
  `PRIM_ASSERT(PhaseAtHighHead_A, !phase_q || (out_valid_o && head_high))
  `PRIM_ASSERT_STABLE(OutStable_A, out_valid_o, out_ready_i, out_beat, OutW)
  `PRIM_ASSERT_KNOWN(OutValidKnown_A, out_valid_o)
  `PRIM_ASSERT_KNOWN(InReadyKnown_A, in_ready_o)
  // cover points (make coverage): buffer full, input refused for credit, a
  // zero block that closes its row (row marker), the second beat of a high block
  `PRIM_COVER(FifoFull_C, fifo_cnt == FifoDepth[CntW-1:0])
  `PRIM_COVER(CreditStall_C, in_valid_i && !in_ready_o)
  `PRIM_COVER(RowMarker_C, fifo_wr && is_zero)
  `PRIM_COVER(HighSecondBeat_C, out_fire && head_high && phase_q)
  /* verilator lint_off UNUSED */
  wire unused_chk = ^{out_beat, fifo_wready};   // read by the assertions only
  /* verilator lint_on UNUSED */

`ifdef SPECVLA_ASSERT
  initial begin
    if (Block < 4 || (Block & (Block - 1)) != 0) $error("preproc_lane: Block must be a power of two >= 4");
  end
`endif
endmodule
