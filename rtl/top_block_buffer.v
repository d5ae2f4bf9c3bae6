// Block buffer of the accelerator top (docs/arch.md "Accelerator top").
//
// One store per lane for the condensed beats (docs/numerics.md §6) of a row
// group: the preprocessing module writes a group once (clear_i empties the
// store first), then the buffer replays the same beats once per tile of output
// columns into the PE array (rewind_i restarts every lane's read pointer at
// entry 0). Entry = {row_last, bidx, label, data}: 1 + 16 + 2 + 128 = 147 bits;
// Depth entries per lane (default 56: 8 lanes x 56 x 147 bit = 8.04 KB, the
// paper's 8 KB block buffer). The host sizes a group so that it fits
// (worst case 2 beats per block, docs/arch.md); a write to a full lane is
// dropped and flagged on ovf_o (asserted under SPECVLA_ASSERT).
//
// Row ends ride on payload (docs/arch.md "Row ends and lane rotation"): a row
// marker (label 3) that arrives while the lane's current row already has an
// entry is not stored; it sets the row_last bit of that entry (the lane's last
// one) instead, and ride_o[l] says so (the entry count does not grow). A
// marker is stored only for a lane row without payload. The replay then spends
// no cycle on markers of rows with payload; the array's result is the same.
`include "specvla_params.vh"

module top_block_buffer #(
  parameter integer Lanes  = `SPECVLA_LANES,
  parameter integer Depth  = `SPECVLA_BB_DEPTH,
  parameter integer Block  = `SPECVLA_BLOCK,
  parameter integer LpW    = `SPECVLA_LP_W,
  parameter integer LabelW = `SPECVLA_LABEL_W,
  parameter integer BidxW  = `SPECVLA_BIDX_W
) (
  input  wire                       clk_i,
  input  wire                       rst_ni,
  input  wire                       clear_i,    // empty every lane (start of a group)
  input  wire                       rewind_i,   // read pointers to 0 (start of a tile)
  // write side (preprocessing output, always accepted)
  input  wire [Lanes-1:0]           wr_valid_i,
  input  wire [Lanes*Block*LpW-1:0] wr_data_i,
  input  wire [Lanes*LabelW-1:0]    wr_label_i,
  input  wire [Lanes*BidxW-1:0]     wr_bidx_i,
  input  wire [Lanes-1:0]           wr_row_last_i,
  output wire [Lanes-1:0]           ride_o,     // the beat was a marker folded into the last entry
  // replay side (PE array input)
  output wire [Lanes-1:0]           rd_valid_o,
  input  wire [Lanes-1:0]           rd_ready_i,
  output wire [Lanes*Block*LpW-1:0] rd_data_o,
  output wire [Lanes*LabelW-1:0]    rd_label_o,
  output wire [Lanes*BidxW-1:0]     rd_bidx_o,
  output wire [Lanes-1:0]           rd_row_last_o,
  output wire                       ovf_o
);
  localparam integer DataW = Block * LpW;
  localparam integer EW    = 1 + BidxW + LabelW + DataW;
  localparam integer PtrW  = $clog2(Depth + 1);  // counts 0..Depth
  localparam integer AW    = (Depth > 1) ? $clog2(Depth) : 1;  // indexes 0..Depth-1

  wire [Lanes-1:0] ovf;
  assign ovf_o = |ovf;

  genvar l;
  generate
    for (l = 0; l < Lanes; l = l + 1) begin : g_lane
      reg [EW-2:0]   mem [0:Depth-1];  // {bidx, label, data}
      reg [Depth-1:0] last_q;          // row_last of each entry (set again by a ridden marker)
      reg [PtrW-1:0] wr_q;
      reg [PtrW-1:0] rd_q;
      reg            open_q;           // the lane's current row has an entry (open_q implies wr_q > 0)
      wire           full   = (wr_q == Depth[PtrW-1:0]);
      wire           marker = wr_row_last_i[l] & (wr_label_i[l*LabelW +: LabelW] == {LabelW{1'b1}});
      wire           ride   = wr_valid_i[l] & marker & open_q & ~clear_i;
      wire           we     = wr_valid_i[l] & ~ride & ~full & ~clear_i;
      wire [AW-1:0]  wr_prev = wr_q[AW-1:0] - 1'b1;  // the last entry (wr_q = Depth: its low bits wrap to Depth - 1)
      assign ovf[l]  = wr_valid_i[l] & ~ride & full & ~clear_i;
      assign ride_o[l] = ride;

      always @(posedge clk_i) begin
        if (we) mem[wr_q[AW-1:0]] <= {wr_bidx_i[l*BidxW +: BidxW], wr_label_i[l*LabelW +: LabelW],
                                       wr_data_i[l*DataW +: DataW]};
        if (we) last_q[wr_q[AW-1:0]] <= wr_row_last_i[l];
        else if (ride) last_q[wr_prev] <= 1'b1;
      end

      always @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) begin
          wr_q   <= {PtrW{1'b0}};
          rd_q   <= {PtrW{1'b0}};
          open_q <= 1'b0;
        end else begin
          if (clear_i) open_q <= 1'b0;
          else if (we) open_q <= ~wr_row_last_i[l];
          else if (ride) open_q <= 1'b0;
          if (clear_i) wr_q <= {PtrW{1'b0}};
          else if (we) wr_q <= wr_q + 1'b1;
          if (clear_i || rewind_i) rd_q <= {PtrW{1'b0}};
          else if (rd_valid_o[l] && rd_ready_i[l]) rd_q <= rd_q + 1'b1;
        end
      end

      // Read index: rd_q < wr_q <= Depth whenever it is used, so its low AW
      // bits are the entry (a write happens only when wr_q < Depth, likewise).
      wire [EW-1:0] head = (rd_q < Depth[PtrW-1:0]) ? {last_q[rd_q[AW-1:0]], mem[rd_q[AW-1:0]]} : {EW{1'b0}};
      assign rd_valid_o[l]                    = (rd_q < wr_q) & ~clear_i & ~rewind_i;
      assign rd_data_o[l*DataW +: DataW]      = head[DataW-1:0];
      assign rd_label_o[l*LabelW +: LabelW]   = head[DataW +: LabelW];
      assign rd_bidx_o[l*BidxW +: BidxW]      = head[DataW+LabelW +: BidxW];
      assign rd_row_last_o[l]                 = head[EW-1];

`ifdef SPECVLA_FORMAL
      // Store and replay invariants, proven by formal/formal.py (Yosys SAT
      // k-induction from reset, every input free). f_idx is an arbitrary fixed
      // entry: what the lane replays from it is what was written there.
      (* anyconst *) reg [AW-1:0] f_idx;
      reg [EW-1:0] f_shadow_q;
      reg          f_stall_q;
      reg          f_ride_q;   // a ride may set the row_last bit of the stalled head
      reg [EW-1:0] f_head_q;
      wire [EW-1:0] f_din = {wr_row_last_i[l], wr_bidx_i[l*BidxW +: BidxW],
                             wr_label_i[l*LabelW +: LabelW], wr_data_i[l*DataW +: DataW]};
      always @(posedge clk_i) begin
        if (we && wr_q[AW-1:0] == f_idx) f_shadow_q <= f_din;
        else if (ride && wr_prev == f_idx) f_shadow_q[EW-1] <= 1'b1;
        f_head_q <= head;
      end
      always @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) begin
          f_stall_q <= 1'b0;
          f_ride_q  <= 1'b0;
        end else begin
          f_stall_q <= rd_valid_o[l] & ~rd_ready_i[l];
          f_ride_q  <= ride;
        end
      end
      wire f_written = {{(PtrW-AW){1'b0}}, f_idx} < wr_q;
      always @* begin
        assert (wr_q <= Depth[PtrW-1:0]);
        assert (rd_q <= wr_q);
        assert (!(we && full));
        if (open_q) assert (wr_q != {PtrW{1'b0}});
        if (ride) assert (!we);
        assert (ovf[l] == (wr_valid_i[l] && !ride && !clear_i && wr_q == Depth[PtrW-1:0]));
        if (f_idx < Depth[AW-1:0] && f_written) assert ({last_q[f_idx], mem[f_idx]} == f_shadow_q);
        if (rd_valid_o[l] && rd_q[AW-1:0] == f_idx) assert (head == f_shadow_q);
        if (f_stall_q && !clear_i && !rewind_i) assert (rd_valid_o[l] && (f_ride_q || head == f_head_q));
      end
`endif

`ifdef SPECVLA_ASSERT
      always @(posedge clk_i) begin
        if (ovf[l]) $error("top_block_buffer: lane %0d overflow (group too large)", l);
      end
`endif
    end
  endgenerate
endmodule
