// Yosys techmap: maps the $fa cells found by `extract_fa` onto the library's
// FA_X1 / HA_X1 cells (one cell per bit; a bit whose carry input is constant 0
// becomes a half adder). Used by the flow with --fa (off by default).
(* techmap_celltype = "$fa" *)
module _specvla_map_fa (A, B, C, X, Y);
  parameter WIDTH = 1;
  parameter _TECHMAP_CONSTMSK_C_ = 0;
  parameter _TECHMAP_CONSTVAL_C_ = 0;
  input  [WIDTH-1:0] A, B, C;
  output [WIDTH-1:0] X, Y;
  genvar i;
  generate
    for (i = 0; i < WIDTH; i = i + 1) begin : g_bit
      if (_TECHMAP_CONSTMSK_C_[i] && !_TECHMAP_CONSTVAL_C_[i]) begin : g_ha
        HA_X1 u_ha (.A(A[i]), .B(B[i]), .CO(X[i]), .S(Y[i]));
      end else begin : g_fa
        FA_X1 u_fa (.A(A[i]), .B(B[i]), .CI(C[i]), .CO(X[i]), .S(Y[i]));
      end
    end
  endgenerate
endmodule
