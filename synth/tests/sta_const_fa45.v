// OpenSTA 2.0 report_power crash (docs/synth.md "Timing"): the shipped FA_X1 pair of 8a6746c,
// a full adder with two tied-0 inputs driving one with a tied-0 input. Test synth_const_simplify.
module sta_const_fa45_gl(a_i, b_i, s1_o, s_o, co_o);
  input a_i;
  input b_i;
  output s1_o;
  output s_o;
  output co_o;
  wire n;
  FA_X1 u1 (
    .A(1'h0),
    .B(a_i),
    .CI(1'h0),
    .CO(n),
    .S(s1_o)
  );
  FA_X1 u2 (
    .A(n),
    .B(b_i),
    .CI(1'h0),
    .CO(co_o),
    .S(s_o)
  );
endmodule
