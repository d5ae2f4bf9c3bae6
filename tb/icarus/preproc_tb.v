// Icarus Verilog (4-state) cross-check of rtl/preproc.v against golden-model
// vectors (tb/icarus_vectors.cpp writes them; tests/run_icarus.py runs both).
//
//   vvp preproc_tb.vvp +vectors=FILE +seed=S [+dump]
//
// Per frame: the configuration is applied, every lane streams its input
// blocks with random bubbles (valid held until accepted) while its output is
// read under random backpressure; each beat must equal the next expected beat
// bit for bit, and no output may be X or Z while it matters (out_valid_o,
// in_ready_o always; the beat while out_valid_o). After the last expected beat
// the lanes must stay silent for 8 cycles. The registers without reset start
// as X here, so any read of unwritten state that reaches an output shows.
// Prints "ICARUS PASS ..." or "ICARUS MISMATCH ..." (first failure) and
// "ICARUS FAIL ..."; the runner turns that into the exit status.
module preproc_tb;
`include "bench_io.vh"
  localparam integer Lanes = 2, B = 32, XW = 16, LpW = 4, LabelW = 2, BidxW = 16, ThrW = 22, QmW = 16,
                     QshW = 5;
  localparam integer MaxN = 8192;  // blocks (and beats / 2) per lane and frame
  localparam integer BeatW = LabelW + BidxW + 1 + B * LpW;

  reg clk_i = 1'b0, rst_ni = 1'b0;
  always #5 clk_i = ~clk_i;

  reg  [ThrW-1:0]          tz, th;
  reg  [QmW-1:0]           qm;
  reg  [QshW-1:0]          qsh;
  reg  [Lanes-1:0]         in_valid, out_ready, in_last;
  reg  [Lanes*B*XW-1:0]    in_cur, in_prev;
  reg  [Lanes*BidxW-1:0]   in_bidx;
  wire [Lanes-1:0]         in_ready, out_valid, out_last;
  wire [Lanes*B*LpW-1:0]   out_data;
  wire [Lanes*LabelW-1:0]  out_label;
  wire [Lanes*BidxW-1:0]   out_bidx;

  preproc #(.Lanes(Lanes)) dut (
    .clk_i(clk_i), .rst_ni(rst_ni), .cfg_tz_i(tz), .cfg_th_i(th), .cfg_qm_i(qm), .cfg_qsh_i(qsh),
    .in_valid_i(in_valid), .in_ready_o(in_ready), .in_cur_i(in_cur), .in_prev_i(in_prev),
    .in_bidx_i(in_bidx), .in_row_last_i(in_last), .out_valid_o(out_valid), .out_ready_i(out_ready),
    .out_data_o(out_data), .out_label_o(out_label), .out_bidx_o(out_bidx), .out_row_last_o(out_last));

  reg [B*XW-1:0]  icur  [0:Lanes*MaxN-1];
  reg [B*XW-1:0]  iprev [0:Lanes*MaxN-1];
  reg [BidxW:0]   iinfo [0:Lanes*MaxN-1];    // {bidx, row_last}
  reg [BeatW-1:0] obeat [0:2*Lanes*MaxN-1];  // {label, bidx, row_last, data}
  integer nin [0:Lanes-1];
  integer nout[0:Lanes-1];
  integer ip  [0:Lanes-1];
  integer op  [0:Lanes-1];
  reg [Lanes-1:0] presenting;

  integer fd, seed, seed0, more, l, k, r, frame, errors, blocks, beats, cycles, quiet, guard;
  integer v_tz, v_th, v_qm, v_qsh;
  reg [BidxW-1:0] h_bidx;
  reg [LabelW-1:0] h_label;
  reg h_last;
  reg [B*XW-1:0] h_cur, h_prev;
  reg [B*LpW-1:0] h_data;
  reg [BeatW-1:0] got;

  task automatic fail_once(input [8*64-1:0] what);
    begin
      if (errors == 0)
        $display("ICARUS MISMATCH seed %0d frame %0d lane %0d beat %0d cycle %0d: %0s", seed0, frame, l,
                 op[l], cycles, what);
      errors = errors + 1;
    end
  endtask

  // One cycle: drive at the falling edge, check the settled outputs, then let
  // the rising edge take the handshakes.
  task automatic cycle_once;
    begin
      @(negedge clk_i);
      for (l = 0; l < Lanes; l = l + 1) begin
        if (!presenting[l] && ip[l] < nin[l] && ($random(seed) & 3) != 0) presenting[l] = 1'b1;
        in_valid[l] = presenting[l];
        in_cur[l*B*XW +: B*XW]   = presenting[l] ? icur[l*MaxN + ip[l]]  : {B*XW{1'bx}};
        in_prev[l*B*XW +: B*XW]  = presenting[l] ? iprev[l*MaxN + ip[l]] : {B*XW{1'bx}};
        in_bidx[l*BidxW +: BidxW] = presenting[l] ? iinfo[l*MaxN + ip[l]][BidxW:1] : {BidxW{1'bx}};
        in_last[l]                = presenting[l] ? iinfo[l*MaxN + ip[l]][0] : 1'bx;
        out_ready[l] = ($random(seed) % 3) != 0;
      end
      #1;
      for (l = 0; l < Lanes; l = l + 1) begin
        if (^{in_ready[l], out_valid[l]} === 1'bx) fail_once("in_ready_o or out_valid_o is X/Z");
        if (out_valid[l] === 1'b1) begin
          got = {out_label[l*LabelW +: LabelW], out_bidx[l*BidxW +: BidxW], out_last[l],
                 out_data[l*B*LpW +: B*LpW]};
          if (^got === 1'bx) fail_once("valid beat with X/Z bits");
          if (out_ready[l]) begin
            if (op[l] >= nout[l]) fail_once("beat beyond the expected stream");
            else if (got !== obeat[l*2*MaxN + op[l]]) begin
              if (errors == 0)
                $display("ICARUS MISMATCH seed %0d frame %0d lane %0d beat %0d: expected %h got %h", seed0, frame, l,
                         op[l], obeat[l*2*MaxN + op[l]], got);
              errors = errors + 1;
            end
            op[l] = op[l] + 1;
            beats = beats + 1;
          end
        end
        if (presenting[l] && in_ready[l] === 1'b1) begin
          presenting[l] = 1'b0;
          ip[l] = ip[l] + 1;
          blocks = blocks + 1;
        end
      end
      cycles = cycles + 1;
    end
  endtask

  initial begin
    open_vectors("preproc_tb.fst", fd, seed);
    seed0 = seed;
    errors = 0; blocks = 0; beats = 0; cycles = 0; frame = 0;
    in_valid = {Lanes{1'b0}}; out_ready = {Lanes{1'b0}}; presenting = {Lanes{1'b0}};
    tz = 0; th = 0; qm = 0; qsh = 0;
    repeat (2) @(posedge clk_i);
    #1 rst_ni = 1'b1;
    r = $fscanf(fd, " %d", more);
    while (r == 1 && more == 1 && errors == 0) begin
      r = $fscanf(fd, " %d %d %d %d", v_tz, v_th, v_qm, v_qsh);
      tz = v_tz; th = v_th; qm = v_qm; qsh = v_qsh;
      for (l = 0; l < Lanes; l = l + 1) r = $fscanf(fd, " %d %d", nin[l], nout[l]);
      for (l = 0; l < Lanes; l = l + 1) begin
        if (nin[l] > MaxN || nout[l] > 2 * MaxN) begin
          $display("ICARUS FAIL: frame %0d too large for the bench (MaxN %0d)", frame, MaxN);
          $finish;
        end
        for (k = 0; k < nin[l]; k = k + 1) begin
          r = $fscanf(fd, " %h %h %h %h", h_bidx, h_last, h_cur, h_prev);
          icur[l*MaxN + k] = h_cur; iprev[l*MaxN + k] = h_prev; iinfo[l*MaxN + k] = {h_bidx, h_last};
        end
      end
      for (l = 0; l < Lanes; l = l + 1)
        for (k = 0; k < nout[l]; k = k + 1) begin
          r = $fscanf(fd, " %h %h %h %h", h_label, h_bidx, h_last, h_data);
          obeat[l*2*MaxN + k] = {h_label, h_bidx, h_last, h_data};
        end
      for (l = 0; l < Lanes; l = l + 1) begin ip[l] = 0; op[l] = 0; end
      // Run until every lane delivered its stream, then 8 silent cycles.
      guard = 0;
      quiet = 0;
      while (quiet == 0 && errors == 0) begin
        cycle_once;
        guard = guard + 1;
        quiet = 1;
        for (l = 0; l < Lanes; l = l + 1)
          if (ip[l] < nin[l] || op[l] < nout[l]) quiet = 0;
        if (quiet == 0 && guard > 40 * MaxN) begin
          l = 0;
          fail_once("timeout");
        end
      end
      repeat (8) begin
        cycle_once;
        for (l = 0; l < Lanes; l = l + 1)
          if (out_valid[l] !== 1'b0) fail_once("beat after the expected stream");
      end
      frame = frame + 1;
      r = $fscanf(fd, " %d", more);
    end
    if (errors == 0 && r == 1 && more == 0)
      $display("ICARUS PASS seed %0d: %0d frames, %0d blocks, %0d beats, %0d cycles, all bit-exact, no X", seed0,
               frame, blocks, beats, cycles);
    else if (errors == 0)
      $display("ICARUS FAIL seed %0d: vector file ended early (frame %0d)", seed0, frame);
    else
      $display("ICARUS FAIL seed %0d: %0d errors", seed0, errors);
    $finish;
  end
endmodule
