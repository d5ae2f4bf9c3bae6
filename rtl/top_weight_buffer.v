// Weight buffer of the accelerator top (docs/arch.md "Accelerator top").
//
// One bank per PE of the array (Lanes lines x PePerLine PEs). Bank (l, p) holds
// the Block weights W[32b .. 32b+31, tile*PePerLine + p] of every block b with
// b mod Lanes == l, at entry b / Lanes, for the one tile being computed. Depth
// entries per bank (default 43: 8 x 43 = 344 blocks, i.e. K up to 11008, the
// largest K of OpenVLA-7B; 8 x 32 x 43 x 64 B = 688 KiB, cf. the paper's 680 KB
// on-chip buffer). The load port writes up to Words 512-bit words per cycle:
// blocks wr_bidx_i .. wr_bidx_i + wr_len_i - 1 of one column (PE) wr_pe_i, word
// j in bits [512 j +: 512]; consecutive blocks lie in different lanes' banks
// (Words <= Lanes), so every bank takes at most one of them. Each PE
// reads its bank with the PE array's 1-cycle synchronous read (rtl/pe_unit.v).
// The read registers of all banks are slices of one vector, rdata_q, which is
// the read bus: no bus is assembled from per-bank registers (docs/arch.md
// "Simulation speed": Verilator 5.006 built that as a chain of concatenations).
// The tile field of a read address is not used: only the current tile is held.
// Requirements: Lanes a power of two, Words a power of two <= Lanes.
`include "specvla_params.vh"

module top_weight_buffer #(
  parameter integer Lanes     = `SPECVLA_LANES,
  parameter integer PePerLine = `SPECVLA_PE_PER_LINE,
  parameter integer Depth     = `SPECVLA_WB_DEPTH,
  parameter integer G         = `SPECVLA_PE_G,
  parameter integer WW        = `SPECVLA_W_W,
  parameter integer BidxW     = `SPECVLA_BIDX_W,
  parameter integer TileW     = 12,
  parameter integer Words     = 1,
  parameter integer LenW      = 1
) (
  input  wire                                    clk_i,
  input  wire                                    rst_ni,
  // load port: first block index b, words and column p of the current tile
  input  wire                                    wr_en_i,
  input  wire [BidxW-1:0]                        wr_bidx_i,
  input  wire [LenW-1:0]                         wr_len_i,
  input  wire [7:0]                              wr_pe_i,
  input  wire [Words*G*WW-1:0]                   wr_data_i,
  // PE read ports (pe_array w_*)
  input  wire [Lanes*PePerLine-1:0]              rd_req_i,
  input  wire [Lanes*PePerLine*(TileW+BidxW)-1:0] rd_addr_i,
  output wire [Lanes*PePerLine*G*WW-1:0]         rd_data_o
);
  localparam integer AddrW   = TileW + BidxW;
  localparam integer LogL    = (Lanes > 1) ? $clog2(Lanes) : 0;
  localparam integer IdxW    = (Depth > 1) ? $clog2(Depth) : 1;
  localparam integer DW      = G * WW;
  localparam [BidxW-1:0] DepthB = Depth[BidxW-1:0];

  localparam integer WJ      = (Words > 1) ? $clog2(Words) : 1;
  localparam [31:0]      LMask32 = Lanes - 1;
  localparam [BidxW-1:0] LMask   = LMask32[BidxW-1:0];

  // Lane of the first written block.
  wire [BidxW-1:0] wr_lane0 = wr_bidx_i - ((wr_bidx_i >> LogL) << LogL);

  // Read registers, bank I at [I*DW +: DW].
  reg [Lanes*PePerLine*DW-1:0] rdata_q;

  genvar l;
  genvar p;
  generate
    for (l = 0; l < Lanes; l = l + 1) begin : g_line
      // The word of the load this lane takes (j = (l - lane(b)) mod Lanes), its block and entry.
      localparam [BidxW-1:0] LaneB = l;
      wire [BidxW-1:0] wr_j     = (LaneB - wr_lane0) & LMask;
      wire [BidxW-1:0] wr_blk   = wr_bidx_i + wr_j;
      wire [BidxW-1:0] wr_entry = wr_blk >> LogL;
      wire             wr_take  = wr_en_i & (wr_j < {{(BidxW-LenW){1'b0}}, wr_len_i});
      wire [DW-1:0]    wr_word;
      if (Words > 1) begin : g_sel
        assign wr_word = wr_data_i[wr_j[WJ-1:0] * DW +: DW];
      end else begin : g_one
        assign wr_word = wr_data_i;
      end
`ifdef SPECVLA_ASSERT
      always @(posedge clk_i) begin
        if (wr_take && wr_entry >= DepthB) $error("top_weight_buffer: block %0d beyond depth", wr_blk);
      end
`endif
      for (p = 0; p < PePerLine; p = p + 1) begin : g_pe
        localparam integer I = l * PePerLine + p;
        reg [DW-1:0] mem [0:Depth-1];
        wire [AddrW-1:0] a   = rd_addr_i[I*AddrW +: AddrW];
        wire [BidxW-1:0] ent = a[BidxW-1:0] >> LogL;
        wire we = wr_take & (wr_pe_i == p) & (wr_entry < DepthB);
        always @(posedge clk_i) begin
          if (we) mem[wr_entry[IdxW-1:0]] <= wr_word;
        end
        always @(posedge clk_i or negedge rst_ni) begin
          if (!rst_ni) rdata_q[I*DW +: DW] <= {DW{1'b0}};
          else if (rd_req_i[I]) rdata_q[I*DW +: DW] <= (ent < DepthB) ? mem[ent[IdxW-1:0]] : {DW{1'b0}};
        end
        /* verilator lint_off UNUSED */
        wire unused_tile = ^a[AddrW-1:BidxW];  // one tile held at a time (see header)
        /* verilator lint_on UNUSED */
`ifdef SPECVLA_FORMAL
        // Proven by formal/formal.py (Yosys SAT k-induction from reset): entry
        // f_ent (arbitrary, fixed) of this bank holds the last word written at
        // the load port for block f_ent * Lanes + l and column p (word j of a
        // load of len words from block b is block b + j), a read
        // of it returns that word (the contents before any write are unknown:
        // no claim), a read beyond Depth returns 0, and no write beyond Depth lands.
        (* anyconst *) reg [BidxW-1:0] f_ent;
        wire [BidxW-1:0] f_blk = (f_ent << LogL) | l;
        // the spec's write: word j < len of the load is block wr_bidx_i + j
        reg          f_wr;
        reg [DW-1:0] f_word;
        integer      fj;
        always @* begin
          f_wr = 1'b0;
          f_word = {DW{1'b0}};
          for (fj = 0; fj < Words; fj = fj + 1)
            if (wr_en_i && wr_pe_i == p && fj < wr_len_i && wr_bidx_i + fj[BidxW-1:0] == f_blk && f_ent < DepthB) begin
              f_wr = 1'b1;
              f_word = wr_data_i[fj*DW +: DW];
            end
        end
        reg [DW-1:0] f_shadow_q, f_exp_q;
        reg          f_written_q, f_rd_q, f_exp_valid_q, f_rd_out_q;
        always @(posedge clk_i or negedge rst_ni) begin
          if (!rst_ni) begin
            f_written_q <= 1'b0;
            f_rd_q      <= 1'b0;
          end else begin
            if (f_wr) f_written_q <= 1'b1;
            f_rd_q <= rd_req_i[I];
          end
        end
        always @(posedge clk_i) begin
          if (f_wr) f_shadow_q <= f_word;
          // what this cycle's read must return (the contents before this edge's write)
          f_exp_q       <= f_shadow_q;
          f_exp_valid_q <= f_written_q && ent == f_ent && f_ent < DepthB;
          f_rd_out_q    <= ent >= DepthB;
        end
        always @* begin
          if (f_ent < DepthB && f_written_q) assert (mem[f_ent[IdxW-1:0]] == f_shadow_q);
          if (f_rd_q && f_exp_valid_q) assert (rdata_q[I*DW +: DW] == f_exp_q);
          if (f_rd_q && f_rd_out_q) assert (rdata_q[I*DW +: DW] == {DW{1'b0}});
          assert (!(we && wr_entry >= DepthB));
        end
`endif
      end
    end
  endgenerate
  assign rd_data_o = rdata_q;

`ifdef SPECVLA_ASSERT
  always @(posedge clk_i) begin
    if (Words < 1 || Words > Lanes || (Words & (Words - 1)) != 0)
      $error("top_weight_buffer: Words must be a power of two <= Lanes");
    if ((1 << LogL) != Lanes) $error("top_weight_buffer: Lanes must be a power of two");
  end
`endif
endmodule
