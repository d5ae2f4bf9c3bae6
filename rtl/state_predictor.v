// Reconfigurable state predictor (paper: "State Predictor"; docs/arch.md,
// docs/numerics.md §9). One datapath, two modes selected per beat:
//
//   verification (in_mode_i = 0): one beat carries the predicted action (in_a_i)
//     and the expected action (in_b_i);  dist = sum_k coef[k] * |a[k] - b[k]|,
//     accept = dist < T_s, and terminate_o pulses with an accepting result.
//   state (in_mode_i = 1): a header beat (in_hdr_i = 1) carries the gripper
//     coordinates in lanes 0..2 of in_a_i and the gripper state in_gs_i
//     (1 = closed); then one beat per object (object coordinates in lanes 0..2).
//     in_last_i marks the last beat of the transaction: on the header it means
//     "zero objects". D = sum_xyz (o - g)^2, near = D < T_d (T_d encodes
//     floor((t_d 2^13)^2) + 1), active = closed | (near count > 0).
//
// Datapath per lane: one subtractor (a - (state ? g : b)), |.|, one multiplier
// whose second operand is coef[k] (verification) or |diff| itself (square);
// lanes >= Coords are masked in state mode. A 3-level adder tree over 8 leaves
// (7 lanes + zero) and one "<" comparator whose threshold is muxed by mode.
//
// Pipeline: S1 registers the products, S2 the tree sum and the comparison, S3
// (the accumulator/output stage) updates the object count and the minimum and
// loads the output register. Latency 3 cycles from input handshake to
// out_valid_o. The whole pipeline stalls only when a result must be loaded and
// the output register is full and not being read.
//
// cfg_* must be stable while busy_o is high (between the first beat of a
// transaction and the hand-over of its result).
`include "specvla_params.vh"
`include "prim_assert.vh"

module state_predictor #(
  parameter integer Dims      = `SPECVLA_SP_DIMS,
  parameter integer Coords    = `SPECVLA_SP_COORDS,
  parameter integer InW       = `SPECVLA_SP_IN_W,
  parameter integer CoefW     = `SPECVLA_SP_COEF_W,
  parameter integer TreeLvls  = `SPECVLA_SP_TREE_LVLS,
  parameter integer ProdW     = `SPECVLA_SP_PROD_W,
  parameter integer DistW     = `SPECVLA_SP_DIST_W,
  parameter integer ThrW      = `SPECVLA_SP_THR_W,
  parameter integer CntW      = `SPECVLA_SP_CNT_W
) (
  input  wire                   clk_i,
  input  wire                   rst_ni,
  // configuration registers (numerics.md §9.3)
  input  wire [Dims*CoefW-1:0]  cfg_coef_i,   // lane k at [CoefW*k +: CoefW], UQ12.12
  input  wire [ThrW-1:0]        cfg_ts_i,     // accept iff dist < cfg_ts_i
  input  wire [ThrW-1:0]        cfg_td_i,     // near iff squared distance < cfg_td_i
  // input stream
  input  wire                   in_valid_i,
  output wire                   in_ready_o,
  input  wire                   in_mode_i,    // 0 verification, 1 state
  input  wire                   in_hdr_i,     // state mode: header beat
  input  wire                   in_last_i,    // state mode: last beat of the transaction
  input  wire                   in_gs_i,      // state header: gripper closed (G_s = +1)
  input  wire [Dims*InW-1:0]    in_a_i,       // lane k at [InW*k +: InW], signed
  input  wire [Dims*InW-1:0]    in_b_i,       // verification: expected action
  // result stream
  output wire                   out_valid_o,
  input  wire                   out_ready_i,
  output wire                   out_mode_o,   // mode of the transaction
  output wire                   out_accept_o, // verification: dist < T_s
  output wire                   out_active_o, // state: environment active
  output wire [CntW-1:0]        out_count_o,  // state: near objects (saturating)
  output wire [DistW-1:0]       out_dist_o,   // verification: dist; state: min squared distance
  output wire                   terminate_o,  // one cycle, with the first out_valid_o of an accept
  output wire                   busy_o
);

  localparam integer Leaves = 1 << TreeLvls;

  // ---------------------------------------------------------------------------
  // Pipeline control
  // ---------------------------------------------------------------------------
  reg              s1_valid_q, s2_valid_q, out_valid_q;
  reg              s1_mode_q, s1_hdr_q, s1_last_q, s1_gs_q;
  reg              s2_mode_q, s2_hdr_q, s2_last_q, s2_gs_q, s2_lt_q;
  reg [DistW-1:0]  s2_dist_q;

  // S2 holds a beat that produces a result: a verification or a state last beat.
  wire s2_emit = s2_valid_q & (~s2_mode_q | s2_last_q);
  wire adv     = ~(s2_emit & out_valid_q & ~out_ready_i);
  wire in_fire = in_valid_i & adv;
  wire load    = adv & s2_emit;

  assign in_ready_o = adv;

  // ---------------------------------------------------------------------------
  // Gripper coordinate register (state header) and the operand mux
  // ---------------------------------------------------------------------------
  reg [Coords*InW-1:0] grip_q;
  wire hdr_fire = in_fire & in_mode_i & in_hdr_i;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      grip_q <= {Coords*InW{1'b0}};
    end else if (hdr_fire) begin
      grip_q <= in_a_i[Coords*InW-1:0];
    end
  end

  // ---------------------------------------------------------------------------
  // S1: subtractor group and value-computation units
  // ---------------------------------------------------------------------------
  wire [Dims*ProdW-1:0] prod_d;

  genvar k;
  generate
    for (k = 0; k < Dims; k = k + 1) begin : g_lane
      wire signed [InW-1:0] a = in_a_i[InW*k +: InW];
      wire signed [InW-1:0] b_sel;
      if (k < Coords) begin : g_coord
        assign b_sel = in_mode_i ? grip_q[InW*k +: InW] : in_b_i[InW*k +: InW];
      end else begin : g_act
        assign b_sel = in_b_i[InW*k +: InW];
      end
      // Exact difference, one bit wider than the inputs.
      wire signed [InW:0] diff = {a[InW-1], a} - {b_sel[InW-1], b_sel};
      wire        [InW:0] mag_w = diff[InW] ? (~diff + 1'b1) : diff;
      wire      [InW-1:0] mag = mag_w[InW-1:0];  // |diff| <= 2^InW - 1
      // Multiplier operand: coefficient (|.| then multiply) or |diff| (square).
      wire    [CoefW-1:0] op_b = in_mode_i ? {{(CoefW-InW){1'b0}}, mag}
                                           : cfg_coef_i[CoefW*k +: CoefW];
      wire                lane_en = ~in_mode_i | (k < Coords);
      wire    [ProdW-1:0] prod = mag * op_b;
      assign prod_d[ProdW*k +: ProdW] = lane_en ? prod : {ProdW{1'b0}};
      /* verilator lint_off UNUSED */
      wire unused_msb = mag_w[InW];  // always 0: |diff| < 2^InW
      /* verilator lint_on UNUSED */
    end
  endgenerate

  reg [Dims*ProdW-1:0] s1_prod_q;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_valid_q <= 1'b0;
      s1_prod_q  <= {Dims*ProdW{1'b0}};
      s1_mode_q  <= 1'b0;
      s1_hdr_q   <= 1'b0;
      s1_last_q  <= 1'b0;
      s1_gs_q    <= 1'b0;
    end else if (adv) begin
      s1_valid_q <= in_valid_i;
      if (in_fire) begin
        s1_prod_q <= prod_d;
        s1_mode_q <= in_mode_i;
        s1_hdr_q  <= in_hdr_i & in_mode_i;
        s1_last_q <= in_last_i | ~in_mode_i;
        s1_gs_q   <= in_gs_i;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // S2: adder tree (TreeLvls levels over Leaves inputs, zero padded), comparator
  // ---------------------------------------------------------------------------
  // Heap order, node j at [DistW*j +: DistW]: children 2j+1 and 2j+2, leaves
  // Leaves-1 .. 2*Leaves-2. Full width at every node (synthesis trims the MSBs).
  reg [DistW*(2*Leaves-1)-1:0] tree;
  integer n;
  always @* begin
    tree = {DistW*(2*Leaves-1){1'b0}};
    for (n = 0; n < Dims; n = n + 1) begin
      tree[DistW*(Leaves-1+n) +: DistW] = {{(DistW-ProdW){1'b0}}, s1_prod_q[ProdW*n +: ProdW]};
    end
    for (n = Leaves - 2; n >= 0; n = n - 1) begin
      tree[DistW*n +: DistW] = tree[DistW*(2*n+1) +: DistW] + tree[DistW*(2*n+2) +: DistW];
    end
  end
  wire [DistW-1:0] dist_d = tree[DistW-1:0];
  wire [ThrW-1:0]  thr    = s1_mode_q ? cfg_td_i : cfg_ts_i;
  wire             lt_d   = {1'b0, dist_d} < thr;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s2_valid_q <= 1'b0;
      s2_dist_q  <= {DistW{1'b0}};
      s2_lt_q    <= 1'b0;
      s2_mode_q  <= 1'b0;
      s2_hdr_q   <= 1'b0;
      s2_last_q  <= 1'b0;
      s2_gs_q    <= 1'b0;
    end else if (adv) begin
      s2_valid_q <= s1_valid_q;
      if (s1_valid_q) begin
        s2_dist_q <= dist_d;
        s2_lt_q   <= lt_d;
        s2_mode_q <= s1_mode_q;
        s2_hdr_q  <= s1_hdr_q;
        s2_last_q <= s1_last_q;
        s2_gs_q   <= s1_gs_q;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // S3: state accumulators (near count, OR with the gripper state, minimum)
  // ---------------------------------------------------------------------------
  localparam [CntW-1:0]  CntMax  = {CntW{1'b1}};
  localparam [DistW-1:0] DistMax = {DistW{1'b1}};

  reg  [CntW-1:0]  cnt_q;
  reg  [DistW-1:0] min_q;
  reg              closed_q;

  wire             is_obj  = s2_valid_q & s2_mode_q & ~s2_hdr_q;
  wire             is_hdr  = s2_valid_q & s2_mode_q & s2_hdr_q;
  wire [CntW-1:0]  cnt_inc = (s2_lt_q && cnt_q != CntMax) ? cnt_q + 1'b1 : cnt_q;
  wire [DistW-1:0] min_upd = (s2_dist_q < min_q) ? s2_dist_q : min_q;
  // Values after this beat (a header starts a fresh transaction).
  wire [CntW-1:0]  cnt_d    = is_hdr ? {CntW{1'b0}} : (is_obj ? cnt_inc : cnt_q);
  wire [DistW-1:0] min_d    = is_hdr ? DistMax : (is_obj ? min_upd : min_q);
  wire             closed_d = is_hdr ? s2_gs_q : closed_q;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cnt_q    <= {CntW{1'b0}};
      min_q    <= DistMax;
      closed_q <= 1'b0;
    end else if (adv) begin
      cnt_q    <= cnt_d;
      min_q    <= min_d;
      closed_q <= closed_d;
    end
  end

  // ---------------------------------------------------------------------------
  // Output register and termination pulse
  // ---------------------------------------------------------------------------
  reg              out_mode_q, out_accept_q, out_active_q, term_q;
  reg [CntW-1:0]   out_count_q;
  reg [DistW-1:0]  out_dist_q;

  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      out_valid_q  <= 1'b0;
      out_mode_q   <= 1'b0;
      out_accept_q <= 1'b0;
      out_active_q <= 1'b0;
      out_count_q  <= {CntW{1'b0}};
      out_dist_q   <= {DistW{1'b0}};
      term_q       <= 1'b0;
    end else begin
      term_q <= load & ~s2_mode_q & s2_lt_q;
      if (load) begin
        out_valid_q  <= 1'b1;
        out_mode_q   <= s2_mode_q;
        out_accept_q <= ~s2_mode_q & s2_lt_q;
        out_active_q <= s2_mode_q & (closed_d | (cnt_d != {CntW{1'b0}}));
        out_count_q  <= s2_mode_q ? cnt_d : {CntW{1'b0}};
        out_dist_q   <= s2_mode_q ? min_d : s2_dist_q;
      end else if (out_ready_i) begin
        out_valid_q  <= 1'b0;
      end
    end
  end

  assign out_valid_o  = out_valid_q;
  assign out_mode_o   = out_mode_q;
  assign out_accept_o = out_accept_q;
  assign out_active_o = out_active_q;
  assign out_count_o  = out_count_q;
  assign out_dist_o   = out_dist_q;
  assign terminate_o  = term_q;

  // Busy while any beat is in flight or a state transaction is open.
  reg txn_open_q;
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      txn_open_q <= 1'b0;
    end else if (in_fire && in_mode_i) begin
      txn_open_q <= ~in_last_i;
    end
  end
  assign busy_o = txn_open_q | s1_valid_q | s2_valid_q | out_valid_q;

  // ---- assertions (simulation: SPECVLA_ASSERT; proofs: SPECVLA_FORMAL, formal/formal.py) ----
  // Result-stream invariants, proven by k-induction from reset with every input free.
  localparam integer OutW = 3 + CntW + DistW;
  wire [OutW-1:0] out_res = {out_mode_q, out_accept_q, out_active_q, out_count_q, out_dist_q};
  // a result is loaded only into a free (or just read) output register
  `PRIM_ASSERT(LoadIntoFree_A, !(load && out_valid_q && !out_ready_i))
  // a stalled result stays valid and unchanged
  `PRIM_ASSERT_STABLE(OutStable_A, out_valid_o, out_ready_i, out_res, OutW)
  `PRIM_ASSERT(AcceptOnlyVerify_A, !(out_accept_q && out_mode_q))
  `PRIM_ASSERT(ActiveOnlyState_A, !(out_active_q && !out_mode_q))
  // busy_o covers every beat in flight
  `PRIM_ASSERT(BusyCoversPipe_A, busy_o || (!s1_valid_q && !s2_valid_q && !out_valid_q))
  // cover points (make coverage): the termination pulse, a stalled result
  `PRIM_COVER(Terminate_C, terminate_o)
  `PRIM_COVER(OutStall_C, out_valid_o && !out_ready_i)
  /* verilator lint_off UNUSED */
  wire unused_chk = ^out_res;   // read by the assertions only
  /* verilator lint_on UNUSED */
`ifdef SPECVLA_FORMAL
  // terminate_o: one pulse with each new accepting verification result (the
  // result was not already waiting in the previous cycle)
  always @* begin
    if (terminate_o) assert (!rst_ni || (out_valid_o && out_accept_o && !out_mode_o && !OutStable_A.stall_q));
  end
`endif

`ifdef SPECVLA_ASSERT
  // Protocol checks (simulation only), off while in reset. The reset is used
  // only as the asynchronous reset of this (register-free) block, as everywhere
  // else, so lint sees no synchronous use of rst_ni (SYNCASYNCNET).
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
    end else if (in_fire) begin
      if (txn_open_q && !in_mode_i)
        $error("state_predictor: verification beat inside an open state transaction");
      if (txn_open_q && in_mode_i && in_hdr_i)
        $error("state_predictor: state header before the previous transaction's last beat");
      if (!txn_open_q && in_mode_i && !in_hdr_i)
        $error("state_predictor: state object beat without a header");
    end
  end
`endif

endmodule
