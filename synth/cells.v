// Behavioural Verilog models of the cells of synth/lib/specvla_generic45.lib,
// for gate-level simulation of mapped netlists (Icarus Verilog 11, -g2012).
// Zero-delay; functions equal the liberty `function` / `ff` statements.
`timescale 1ns / 1ps
module INV_X1   (input A, output ZN);           assign ZN = ~A;                       endmodule
module BUF_X1   (input A, output Z);            assign Z  = A;                        endmodule
module NAND2_X1 (input A1, input A2, output ZN); assign ZN = ~(A1 & A2);              endmodule
module NOR2_X1  (input A1, input A2, output ZN); assign ZN = ~(A1 | A2);              endmodule
module AND2_X1  (input A1, input A2, output ZN); assign ZN = A1 & A2;                 endmodule
module OR2_X1   (input A1, input A2, output ZN); assign ZN = A1 | A2;                 endmodule
module AOI21_X1 (input A, input B1, input B2, output ZN); assign ZN = ~(A | (B1 & B2)); endmodule
module OAI21_X1 (input A, input B1, input B2, output ZN); assign ZN = ~(A & (B1 | B2)); endmodule
module XOR2_X1  (input A, input B, output Z);   assign Z  = A ^ B;                    endmodule
module XNOR2_X1 (input A, input B, output ZN);  assign ZN = ~(A ^ B);                 endmodule
module MUX2_X1  (input A, input B, input S, output Z); assign Z = S ? B : A;          endmodule
module HA_X1    (input A, input B, output CO, output S);
  assign CO = A & B;
  assign S  = A ^ B;
endmodule
module FA_X1    (input A, input B, input CI, output CO, output S);
  assign CO = (A & B) | (CI & (A | B));
  assign S  = A ^ B ^ CI;
endmodule
module DFF_X1   (input D, input CK, output reg Q);
  always @(posedge CK) Q <= D;
endmodule
module DFFR_X1  (input D, input CK, input RN, output reg Q);
  always @(posedge CK or negedge RN)
    if (!RN) Q <= 1'b0;
    else     Q <= D;
endmodule
