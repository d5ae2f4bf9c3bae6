// Shared by the Icarus benches (tb/icarus/*_tb.v), included inside the bench
// module: the command-line plusargs and the vector file.
//
// open_vectors(dumpname, fd, seed): +seed=S (default 1); +vectors=FILE
// (required; fd is the open file); +dump writes an FST of the whole bench to
// dumpname. Missing or unreadable vectors end the run with "ICARUS FAIL ...".
task automatic open_vectors(input [8*32-1:0] dumpname, output integer fd_o, output integer seed_o);
  reg [1023:0] vpath;
  begin
    if (!$value$plusargs("seed=%d", seed_o)) seed_o = 1;
    if (!$value$plusargs("vectors=%s", vpath)) begin
      $display("ICARUS FAIL: +vectors=FILE missing");
      $finish;
    end
    if ($test$plusargs("dump")) begin
      $dumpfile(dumpname);
      $dumpvars;
    end
    fd_o = $fopen(vpath, "r");
    if (fd_o == 0) begin
      $display("ICARUS FAIL: cannot open %0s", vpath);
      $finish;
    end
  end
endtask
