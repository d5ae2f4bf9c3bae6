// OpenSTA 2.0 report_power crash (docs/synth.md "Timing"): what delta debugging left of
// ASAP7's paper-size pe_unit (15 540 cells, crashed buffered at fan-out 8 and 32; six cells, the two
// buffers on the tie net not needed for the crash): two FAx1
// with B and CI tied low (CON constant 1) and a NOR2 of one's CON and the other's SN. Test synth_asap7.
module sta_const_fa_gl(a_i, b_i, y_o);
  input a_i;
  input b_i;
  output y_o;
  wire t0;
  wire n1;
  wire n2;
  wire s1;
  wire c2;
  TIELOx1_ASAP7_75t_R u_tie (
    .L(t0)
  );
  FAx1_ASAP7_75t_R u1 (
    .A(a_i),
    .B(t0),
    .CI(t0),
    .CON(n1),
    .SN(s1)
  );
  FAx1_ASAP7_75t_R u2 (
    .A(b_i),
    .B(t0),
    .CI(t0),
    .CON(c2),
    .SN(n2)
  );
  NOR2xp33_ASAP7_75t_R u3 (
    .A(n2),
    .B(n1),
    .Y(y_o)
  );
endmodule
