// Icarus Verilog (4-state) cross-check of rtl/state_predictor.v against
// golden-model vectors (tb/icarus_vectors.cpp writes them; tests/run_icarus.py
// runs both).
//
//   vvp state_predictor_tb.vvp +vectors=FILE +seed=S [+dump]
//
// Per batch: the configuration is applied, the beats are streamed with random
// bubbles (valid held until accepted), results are read under random
// backpressure and each must equal the next expected one bit for bit. No
// output may be X or Z (in_ready_o, out_valid_o, busy_o, terminate_o always;
// the result while out_valid_o). terminate_o must pulse exactly once per
// accepting verification result, in the cycle it first becomes valid; busy_o
// must be low once a batch is done. Prints "ICARUS PASS ..." or
// "ICARUS MISMATCH ..." (first failure) and "ICARUS FAIL ...".
module state_predictor_tb;
`include "bench_io.vh"
  localparam integer Dims = 7, InW = 16, CoefW = 24, ThrW = 44, DistW = 43, CntW = 16;
  localparam integer MaxB = 4096, MaxR = 1024;
  localparam integer ResW = 3 + CntW + DistW;

  reg clk_i = 1'b0, rst_ni = 1'b0;
  always #5 clk_i = ~clk_i;

  reg  [Dims*CoefW-1:0] coef;
  reg  [ThrW-1:0]       ts, td;
  reg                   in_valid, in_mode, in_hdr, in_last, in_gs, out_ready;
  reg  [Dims*InW-1:0]   in_a, in_b;
  wire                  in_ready, out_valid, out_mode, out_accept, out_active, terminate, busy;
  wire [CntW-1:0]       out_count;
  wire [DistW-1:0]      out_dist;

  state_predictor dut (
    .clk_i(clk_i), .rst_ni(rst_ni), .cfg_coef_i(coef), .cfg_ts_i(ts), .cfg_td_i(td),
    .in_valid_i(in_valid), .in_ready_o(in_ready), .in_mode_i(in_mode), .in_hdr_i(in_hdr), .in_last_i(in_last),
    .in_gs_i(in_gs), .in_a_i(in_a), .in_b_i(in_b), .out_valid_o(out_valid), .out_ready_i(out_ready),
    .out_mode_o(out_mode), .out_accept_o(out_accept), .out_active_o(out_active), .out_count_o(out_count),
    .out_dist_o(out_dist), .terminate_o(terminate), .busy_o(busy));

  reg [3:0]          bflags [0:MaxB-1];   // {mode, hdr, last, gs}
  reg [Dims*InW-1:0] ba     [0:MaxB-1];
  reg [Dims*InW-1:0] bb     [0:MaxB-1];
  reg [ResW-1:0]     res    [0:MaxR-1];   // {mode, accept, active, count, dist}

  integer fd, seed, seed0, more, r, k, batch, errors, nb, nr, ip, op, cycles, guard, total, pulses, accepts;
  integer v_mode, v_hdr, v_last, v_gs, v_accept, v_active;
  reg [CoefW-1:0] v_coef;
  reg [ThrW-1:0]  v_ts, v_td;
  reg [CntW-1:0]  v_count;
  reg [DistW-1:0] v_dist;
  reg [Dims*InW-1:0] v_a, v_b;
  reg presenting, fresh, stalled;
  reg [ResW-1:0] got;

  task automatic fail_once(input [8*64-1:0] what);
    begin
      if (errors == 0)
        $display("ICARUS MISMATCH seed %0d batch %0d result %0d cycle %0d: %0s", seed0, batch, op, cycles, what);
      errors = errors + 1;
    end
  endtask

  task automatic cycle_once;
    begin
      @(negedge clk_i);
      if (!presenting && ip < nb && ($random(seed) & 3) != 0) presenting = 1'b1;
      in_valid = presenting;
      {in_mode, in_hdr, in_last, in_gs} = presenting ? bflags[ip] : 4'bxxxx;
      in_a = presenting ? ba[ip] : {Dims*InW{1'bx}};
      in_b = presenting ? bb[ip] : {Dims*InW{1'bx}};
      out_ready = ($random(seed) % 3) != 0;
      #1;
      if (^{in_ready, out_valid, terminate, busy} === 1'bx) fail_once("a control output is X/Z");
      if (terminate === 1'b1) begin
        pulses = pulses + 1;
        if (!(out_valid && fresh && out_accept && !out_mode)) fail_once("terminate_o without a new accept");
      end
      if (out_valid === 1'b1) begin
        got = {out_mode, out_accept, out_active, out_count, out_dist};
        if (^got === 1'bx) fail_once("valid result with X/Z bits");
        if (fresh && out_accept && !out_mode && terminate !== 1'b1) fail_once("accept without terminate_o");
        if (out_ready) begin
          if (op >= nr) fail_once("result beyond the expected stream");
          else if (got !== res[op]) begin
            if (errors == 0)
              $display("ICARUS MISMATCH seed %0d batch %0d result %0d: expected %h got %h", seed0, batch, op,
                       res[op], got);
            errors = errors + 1;
          end
          op = op + 1;
        end
      end
      if (presenting && in_ready === 1'b1) begin
        presenting = 1'b0;
        ip = ip + 1;
      end
      cycles = cycles + 1;
      stalled = (out_valid === 1'b1) && !out_ready;
      @(posedge clk_i);
      // A result is new in the first cycle it is valid, i.e. unless it was stalled.
      #1 fresh = (out_valid === 1'b1) && !stalled;
    end
  endtask

  initial begin
    open_vectors("state_predictor_tb.fst", fd, seed);
    seed0 = seed;
    errors = 0; cycles = 0; batch = 0; total = 0; pulses = 0; accepts = 0;
    in_valid = 1'b0; out_ready = 1'b0; presenting = 1'b0; fresh = 1'b0;
    coef = 0; ts = 0; td = 0;
    repeat (2) @(posedge clk_i);
    #1 rst_ni = 1'b1;
    r = $fscanf(fd, " %d", more);
    while (r == 1 && more == 1 && errors == 0) begin
      for (k = 0; k < Dims; k = k + 1) begin
        r = $fscanf(fd, " %d", v_coef);
        coef[k*CoefW +: CoefW] = v_coef;
      end
      r = $fscanf(fd, " %d %d %d %d", v_ts, v_td, nb, nr);
      ts = v_ts; td = v_td;
      if (nb > MaxB || nr > MaxR) begin
        $display("ICARUS FAIL: batch %0d too large for the bench", batch);
        $finish;
      end
      for (k = 0; k < nb; k = k + 1) begin
        r = $fscanf(fd, " %d %d %d %d %h %h", v_mode, v_hdr, v_last, v_gs, v_a, v_b);
        bflags[k] = {v_mode[0], v_hdr[0], v_last[0], v_gs[0]};
        ba[k] = v_a; bb[k] = v_b;
      end
      for (k = 0; k < nr; k = k + 1) begin
        r = $fscanf(fd, " %d %d %d %h %h", v_mode, v_accept, v_active, v_count, v_dist);
        res[k] = {v_mode[0], v_accept[0], v_active[0], v_count, v_dist};
        if (!v_mode[0] && v_accept[0]) accepts = accepts + 1;
      end
      ip = 0; op = 0; guard = 0;
      while ((ip < nb || op < nr) && errors == 0) begin
        cycle_once;
        guard = guard + 1;
        if (guard > 100 * MaxB) fail_once("timeout");
      end
      repeat (4) begin
        cycle_once;
        if (out_valid !== 1'b0) fail_once("result after the expected stream");
      end
      if (busy !== 1'b0) fail_once("busy_o high after the batch");
      total = total + nr;
      batch = batch + 1;
      r = $fscanf(fd, " %d", more);
    end
    if (errors == 0 && pulses != accepts) begin
      $display("ICARUS MISMATCH seed %0d: %0d terminate_o pulses for %0d accepting results", seed0, pulses, accepts);
      errors = errors + 1;
    end
    if (errors == 0 && r == 1 && more == 0)
      $display("ICARUS PASS seed %0d: %0d batches, %0d results (%0d accepts = terminate pulses), %0d cycles, all bit-exact, no X",
               seed0, batch, total, accepts, cycles);
    else if (errors == 0)
      $display("ICARUS FAIL seed %0d: vector file ended early (batch %0d)", seed0, batch);
    else
      $display("ICARUS FAIL seed %0d: %0d errors", seed0, errors);
    $finish;
  end
endmodule
