// Named assertions (docs/verification.md "Named assertions"), after the
// habit of lowRISC/OpenTitan's prim_assert: one line per property, a name that
// ends in _A, the same text checked by simulation and proven by formal/.
//
//   `PRIM_ASSERT(Name_A, property)       property holds at every clock edge out of reset
//   `PRIM_ASSUME(Name_M, property)        property of the module's environment: checked like
//                                        PRIM_ASSERT in simulation, assumed by the proofs
//   `PRIM_ASSERT_KNOWN(Name_A, signal)   signal is neither X nor Z at every clock edge out of reset
//   `PRIM_ASSERT_STABLE(Name_A, valid, ready, data, width)
//                                        valid/ready output: a stalled beat (valid & ~ready at
//                                        one edge) is still valid with the same width-bit data
//                                        at the next edge
//   `PRIM_COVER(Name_C, property)        functional cover point: counted at every clock edge
//                                        out of reset where property holds
//
// Under SPECVLA_ASSERT (Verilator, Icarus) a failing property prints
// "<instance>.<Name_A>: assertion failed: <property>" with $error. Under
// SPECVLA_FORMAL (Yosys read_verilog -formal, formal/formal.py) PRIM_ASSERT is
// an immediate assert, checked in every step with the reset released;
// PRIM_ASSERT_KNOWN is empty there (Yosys is 2-state). Otherwise both expand to
// nothing. The module must have clk_i and rst_ni (active-low reset); the
// simulation check uses rst_ni only as the asynchronous reset of its block, as
// the rest of the RTL does, so lint sees no synchronous use of it (SYNCASYNCNET).
//
// PRIM_COVER is an immediate cover statement under SPECVLA_COVER (the
// coverage build of `make coverage` with --coverage, docs/verification.md
// "Coverage"), nothing otherwise. Its count appears in the coverage data under
// the instance path ending in Name_C.
//
// No include guard on purpose: Icarus 11 preprocesses a -y library file after
// the file that included this one, and a guard would hide the macros from it.
// Defining a macro again with the same text is legal and lint-clean.


`ifdef SPECVLA_FORMAL
`define PRIM_ASSERT(name, prop) \
  always @* begin : name \
    assert (!rst_ni || (prop)); \
  end
`define PRIM_ASSUME(name, prop) \
  always @* begin : name \
    assume (!rst_ni || (prop)); \
  end
`define PRIM_ASSERT_KNOWN(name, sig)
`define PRIM_ASSERT_STABLE(name, valid, ready, data, width) \
  if (1) begin : name \
    reg             stall_q; \
    reg [width-1:0] data_q; \
    always @(posedge clk_i or negedge rst_ni) begin \
      if (!rst_ni) stall_q <= 1'b0; \
      else         stall_q <= (valid) & ~(ready); \
    end \
    always @(posedge clk_i) data_q <= (data); \
    always @* assert (!rst_ni || !stall_q || ((valid) && (data) == data_q)); \
  end
`elsif SPECVLA_ASSERT
`define PRIM_ASSERT(name, prop) \
  always @(posedge clk_i or negedge rst_ni) begin : name \
    if (!rst_ni) begin \
    end else if (!(prop)) begin \
      $error("%m: assertion failed: %s", `"prop`"); \
    end \
  end
`define PRIM_ASSUME(name, prop) `PRIM_ASSERT(name, prop)
`define PRIM_ASSERT_KNOWN(name, sig) \
  always @(posedge clk_i or negedge rst_ni) begin : name \
    if (!rst_ni) begin \
    end else if ($isunknown(sig)) begin \
      $error("%m: %s is X or Z", `"sig`"); \
    end \
  end
`define PRIM_ASSERT_STABLE(name, valid, ready, data, width) \
  if (1) begin : name \
    reg             stall_q; \
    reg [width-1:0] data_q; \
    always @(posedge clk_i or negedge rst_ni) begin \
      if (!rst_ni) begin \
        stall_q <= 1'b0; \
      end else begin \
        if (stall_q && !((valid) && (data) == data_q)) \
          $error("%m: assertion failed: a stalled %s beat changed or was withdrawn", `"valid`"); \
        stall_q <= (valid) & ~(ready); \
      end \
    end \
    always @(posedge clk_i) data_q <= (data); \
  end
`else
`define PRIM_ASSERT(name, prop)
`define PRIM_ASSUME(name, prop)
`define PRIM_ASSERT_KNOWN(name, sig)
`define PRIM_ASSERT_STABLE(name, valid, ready, data, width)
`endif

`ifdef SPECVLA_COVER
`define PRIM_COVER(name, prop) \
  always @(posedge clk_i or negedge rst_ni) begin : name \
    if (!rst_ni) begin \
    end else begin \
      cover (prop); \
    end \
  end
`else
`define PRIM_COVER(name, prop)
`endif
