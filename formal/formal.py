#!/usr/bin/python3
"""Formal proofs of the RTL's handshake and buffer invariants (Yosys 0.23 SAT).

    formal.py list                       the proofs and their mutants
    formal.py prove <proof>              prove every assertion of <proof>
    formal.py mutant <proof> <mutant>    apply the mutation to a copy of the RTL
                                         and require a counterexample
    formal.py all                        every proof and every mutant (summary)

The properties are `assert` statements inside `ifdef SPECVLA_FORMAL` blocks of
the RTL modules (Yosys reads them with read_verilog -formal; Verilator and
Icarus never see them). Each proof elaborates one module at small parameters,
turns its asynchronous reset into a synchronous one (async2sync), holds reset
low in step 1 and runs k-induction (sat -tempinduct -prove-asserts): the base
case checks every assertion in every step reachable from reset up to the
induction length, the induction step proves that no run of k states satisfying
every assertion can be followed by one that violates any. Nothing else is
assumed: the inputs are free in every step, and registers without a reset
start with arbitrary values. A proof passes only if Yosys reports the
induction as proven ("Induction step proven: SUCCESS!"); a failing base case
("model found for base case") or reaching the step limit fails.

Structural checks ("comb_free"): an output that must come from registers only
(no combinational path from any input) is checked on the elaborated netlist: its
input cone, cut at flip-flops, may contain no module input but the clock and
reset.

Mutants: each proof lists textual mutations (one exact, unique substring of one
RTL file replaced) that a correct proof must reject. `mutant` copies rtl/ to a
temporary directory, applies the mutation and passes only if Yosys finds a
counterexample (base case failing from reset, printed) or the structural check
fails. Exit status: 0 as expected, 1 not as expected, 2 tool or usage error.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RTL = os.path.join(ROOT, "rtl")


def P(top, files, params, maxsteps, mutants, comb_free=()):
    return {"top": top, "files": files, "params": params, "maxsteps": maxsteps, "mutants": mutants,
            "comb_free": comb_free}


def M(file, old, new, why):
    return {"file": file, "old": old, "new": new, "why": why}


# Small parameters: the invariants do not depend on the data widths, and the
# buffer depths are the real ones (or the smallest ones the tests use).
PROOFS = {
    "prim_fifo_sync": P(
        "prim_fifo_sync", ["prim_fifo_sync.v"], {"Width": 2, "Depth": 3}, 10,
        {
            "push_when_full": M("prim_fifo_sync.v", "wire push = wvalid_i & wready_o;", "wire push = wvalid_i;",
                                "a write into a full FIFO lands (overwrites the oldest word)"),
            "pop_when_empty": M("prim_fifo_sync.v", "wire pop  = rvalid_o & rready_i;", "wire pop  = rready_i;",
                                "a read of an empty FIFO moves the read pointer"),
            "wrap_late": M("prim_fifo_sync.v", "ptr_inc = (ptr == LastPtr) ?", "ptr_inc = (ptr > LastPtr) ?",
                           "the pointers wrap one entry past the last (non-power-of-two depth)"),
            "read_write_pointer": M("prim_fifo_sync.v", "assign rdata_o = mem_q[rptr_q];",
                                    "assign rdata_o = mem_q[wptr_q];", "the head is read at the write pointer"),
        }),
    "prim_fifo_sync_d1": P(
        "prim_fifo_sync", ["prim_fifo_sync.v"], {"Width": 2, "Depth": 1}, 10,
        {
            "push_when_full": M("prim_fifo_sync.v", "wire push = wvalid_i & wready_o;", "wire push = wvalid_i;",
                                "a write into a full FIFO lands (overwrites the oldest word)"),
        }),
    "prim_fifo_sync_d4": P(
        "prim_fifo_sync", ["prim_fifo_sync.v"], {"Width": 2, "Depth": 4}, 10,
        {
            "push_when_full": M("prim_fifo_sync.v", "wire push = wvalid_i & wready_o;", "wire push = wvalid_i;",
                                "a write into a full FIFO lands (overwrites the oldest word)"),
        }),
    "preproc_lane": P(
        "preproc_lane", ["preproc_lane.v", "preproc_adder_tree.v", "prim_fifo_sync.v"],
        {"Block": 4, "XW": 3, "ThrW": 6, "QmW": 2, "QshW": 2, "LpW": 2, "HpW": 4, "BidxW": 2},
        12,
        {
            "credit_off_by_one": M("preproc_lane.v", "assign in_ready_o = (in_flight < FifoDepth",
                                   "assign in_ready_o = (in_flight <= FifoDepth",
                                   "accepts a sixth block in flight: buffer overflow"),
            "pop_without_ready": M("preproc_lane.v", "assign fifo_rd_req = out_ready_i & (~head_high | phase_q);",
                                   "assign fifo_rd_req = ~head_high | phase_q;",
                                   "drops the head block while the output is stalled"),
            "phase_without_ready": M("preproc_lane.v", "wire out_fire = out_valid_o & out_ready_i;",
                                     "wire out_fire = out_valid_o;",
                                     "a stalled high block's beat changes from the low to the high half"),
            "ready_from_output": M("preproc_lane.v", "assign in_ready_o = (in_flight < FifoDepth[CredW-1:0]);",
                                   "assign in_ready_o = (in_flight < FifoDepth[CredW-1:0]) | out_ready_i;",
                                   "in_ready_o depends combinationally on out_ready_i"),
        },
        comb_free=("in_ready_o",)),
    "state_predictor": P(
        "state_predictor", ["state_predictor.v"],
        {"Dims": 3, "Coords": 3, "InW": 3, "CoefW": 4, "TreeLvls": 2, "ProdW": 7, "DistW": 9, "ThrW": 10,
         "CntW": 2},
        12,
        {
            "overwrite_stalled": M("state_predictor.v", "wire adv     = ~(s2_emit & out_valid_q & ~out_ready_i);",
                                   "wire adv     = ~(s2_emit & out_valid_q & out_ready_i);",
                                   "ready inverted: loads a new result over an unread, stalled one"),
            "repeat_terminate": M("state_predictor.v", "term_q <= load & ~s2_mode_q & s2_lt_q;",
                                  "term_q <= s2_valid_q & ~s2_mode_q & s2_lt_q;",
                                  "repeats the termination pulse while an accepting result waits"),
        }),
    "pe_line": P(
        "pe_line", ["pe_line.v", "pe_unit.v", "prim_fifo_sync.v"],
        {"G": 2, "PePerLine": 3, "LpW": 2, "WW": 2, "AccW": 8, "LabelW": 2, "BidxW": 1, "TileW": 1, "ResDepth": 2},
        10,
        {
            "admit_when_full": M("pe_line.v", "wire            room   = rows_q < RoomLim[CntW-1:0];",
                                 "wire            room   = rows_q <= RoomLim[CntW-1:0];",
                                 "admits a row end while ResDepth rows are pending: result FIFO overflow"),
            "admit_and_pop": M("pe_line.v", "else if (pop && !admit) rows_q <= rows_q - 1'b1;",
                               "else if (pop) rows_q <= rows_q - 1'b1;",
                               "a row end admitted in the cycle of a pop is not counted"),
            "push_from_stage1": M("pe_unit.v", "wire push = ps_last_q;", "wire push = last_q;",
                                  "the row sum is pushed a cycle early, before its last partial sum"),
        }),
    "pe_line_rows": P(
        "pe_line", ["pe_line.v", "pe_unit.v", "prim_fifo_sync.v"],
        {"G": 2, "PePerLine": 3, "LpW": 2, "WW": 2, "AccW": 8, "LabelW": 2, "BidxW": 1, "TileW": 1, "ResDepth": 4,
         "Rows": 2},
        10,
        {
            "admit_group_without_room": M("pe_line.v", "localparam integer RoomLim = ResDepth - Rows + 1;",
                                          "localparam integer RoomLim = ResDepth;",
                                          "admits a group end while fewer than Rows rows are free: overflow"),
            "pop_group_early": M("pe_unit.v", ".rready_i (res_pop_i & last_row),", ".rready_i (res_pop_i),",
                                 "the group leaves the FIFO with its first row"),
        }),
    "top_out_acc": P(
        "top_out_acc", ["top_out_acc.v", "prim_fifo_sync.v"],
        {"PePerLine": 6, "AccW": 4, "MemW": 32, "YW": 6, "SlotW": 8, "FDepth": 3},
        12,
        {
            "valid_without_yprev": M("top_out_acc.v", "assign wr_valid_o = pe_valid_i & (refresh_i | yf_valid);",
                                     "assign wr_valid_o = pe_valid_i;",
                                     "a Y_t word is offered before its Y_{t-1} word has arrived"),
            "row_done_early": M("top_out_acc.v", "assign pe_ready_o = fire & last;", "assign pe_ready_o = fire;",
                                "the row result is popped after its first word"),
            "pop_without_ready": M("top_out_acc.v", "wire           pop = wr_valid_o & wr_ready_i & ~refresh_i;",
                                   "wire           pop = wr_valid_o & ~refresh_i;",
                                   "Y_{t-1} word consumed while the Y_t word is stalled"),
        }),
    "top_block_buffer": P(
        "top_block_buffer", ["top_block_buffer.v"],
        {"Lanes": 2, "Depth": 3, "Block": 2, "LpW": 2, "LabelW": 2, "BidxW": 2},
        12,
        {
            "write_when_full": M("top_block_buffer.v", "wire           we     = wr_valid_i[l] & ~ride & ~full & ~clear_i;",
                                 "wire           we     = wr_valid_i[l] & ~ride & ~clear_i;",
                                 "a write to a full lane goes past the store"),
            "replay_past_end": M("top_block_buffer.v", "assign rd_valid_o[l]                    = (rd_q < wr_q)",
                                 "assign rd_valid_o[l]                    = (rd_q <= wr_q)",
                                 "replays one entry beyond the last one written"),
            "read_pointer_slips": M("top_block_buffer.v",
                                    "else if (rd_valid_o[l] && rd_ready_i[l]) rd_q <= rd_q + 1'b1;",
                                    "else if (rd_valid_o[l]) rd_q <= rd_q + 1'b1;",
                                    "advances the replay while the PE array stalls it"),
            "write_wrong_entry": M("top_block_buffer.v", "if (we) mem[wr_q[AW-1:0]] <=", "if (we) mem[rd_q[AW-1:0]] <=",
                                   "a beat is stored at the replay position instead of the write position"),
            "ride_wrong_entry": M("top_block_buffer.v", "else if (ride) last_q[wr_prev] <= 1'b1;",
                                  "else if (ride) last_q[rd_q[AW-1:0]] <= 1'b1;",
                                  "a ridden marker closes the row at the replay position, not on the lane's last entry"),
            "ride_stores_marker": M("top_block_buffer.v", "wire           we     = wr_valid_i[l] & ~ride & ~full & ~clear_i;",
                                    "wire           we     = wr_valid_i[l] & ~full & ~clear_i;",
                                    "a ridden marker is also stored as an entry"),
        }),
    "top_regfile": P(
        "top_regfile", ["top_regfile.v"],
        {"ThrW": 22, "QmW": 16, "QshW": 5, "BidxW": 16, "TileW": 12, "Dims": 7, "CoefW": 24, "SpThrW": 44,
         "NCnt": 10},
        4,
        {
            "write_while_busy": M("top_regfile.v", "wire we = reg_we_i & ~busy_i;", "wire we = reg_we_i;",
                                  "configuration written while a layer runs"),
            "counter_alias": M("top_regfile.v",
                               "if (reg_addr_i == ACnt0 + r[RegAW-1:0]) reg_rdata_o = cnt_i[r*32 +: 32];",
                               "if (reg_addr_i == ACnt0 + r[RegAW-1:0] + 6'd1) reg_rdata_o = cnt_i[r*32 +: 32];",
                               "counter map shifted by one word: the last counter appears at an unmapped address"),
        }),
    # The read arbiter of the top: counts, tags and the in-order routing of
    # COMP responses (InOrder_A: any one request, picked by the solver, gets
    # its own stream's response), with the memory and the phase controller as
    # assumptions (PRIM_ASSUME, checked in simulation).
    "top_rd_arb": P(
        "top_rd_arb", ["top_rd_arb.v", "prim_fifo_sync.v"], {"MaxOut": 3, "YfDepth": 2, "AddrW": 2, "LenW": 2}, 12,
        {
            "tag_stream_lost": M("top_rd_arb.v", ".wdata_i(sel_w),", ".wdata_i(in_wl_i),",
                                 "COMP tags every request as Y_{t-1}: a prefetched weight word goes to the Y FIFO"),
            "tag_pop_late": M("top_rd_arb.v", ".rready_i(rsp_fire & in_comp_i)", ".rready_i(req_fire & in_comp_i)",
                              "the tag FIFO pops on a request instead of a response: responses read the wrong tag"),
            "room_off_by_one": M("top_rd_arb.v", "wire os_room = (os_q < MaxOut[OsW-1:0]);",
                                 "wire os_room = (os_q <= MaxOut[OsW-1:0]);",
                                 "one request more than MaxOut outstanding"),
            "count_both": M("top_rd_arb.v", "else if (rsp_fire && !req_fire) os_q <= os_q - 1'b1;",
                            "else if (rsp_fire) os_q <= os_q - 1'b1;",
                            "a request and a response in one cycle: the request is not counted"),
            "yos_not_counted": M("top_rd_arb.v", "if (yreq_fire && !yrsp_fire) yos_q <= yos_q + 1'b1;",
                                 "if (yreq_fire && !yrsp_fire && !rsp_any) yos_q <= yos_q + 1'b1;",
                                 "a Y_{t-1} request in the cycle of a weight response is not counted"),
        }),
    # The same arbiter on two memory channels (per-channel counts, tags and ordering).
    "top_rd_arb_c2": P(
        "top_rd_arb", ["top_rd_arb.v", "prim_fifo_sync.v"],
        {"MaxOut": 3, "YfDepth": 2, "AddrW": 2, "LenW": 2, "Channels": 2}, 12,
        {
            "yos_not_counted": M("top_rd_arb.v", "if (yreq_fire && !yrsp_fire) yos_q <= yos_q + 1'b1;",
                                 "if (yreq_fire && !yrsp_fire && !rsp_any) yos_q <= yos_q + 1'b1;",
                                 "a Y_{t-1} request in the cycle of any response is not counted"),
            "tag_stream_lost": M("top_rd_arb.v", ".wdata_i(sel_w),", ".wdata_i(in_wl_i),",
                                 "COMP tags every request as Y_{t-1}: a prefetched weight word goes to the Y FIFO"),
        }),
    "top_weight_buffer": P(
        "top_weight_buffer", ["top_weight_buffer.v"],
        {"Lanes": 2, "PePerLine": 2, "Depth": 3, "G": 1, "WW": 3, "BidxW": 3, "TileW": 1},
        8,
        {
            "lane_decode": M("top_weight_buffer.v",
                             "wire [BidxW-1:0] wr_lane0 = wr_bidx_i - ((wr_bidx_i >> LogL) << LogL);",
                             "wire [BidxW-1:0] wr_lane0 = wr_bidx_i - (wr_bidx_i >> LogL);",
                             "a block is written into the wrong line's bank"),
            "write_past_depth": M("top_weight_buffer.v",
                                  "wire we = wr_take & (wr_pe_i == p) & (wr_entry < DepthB);",
                                  "wire we = wr_take & (wr_pe_i == p);",
                                  "a block beyond the depth overwrites an entry (index wraps)"),
        }),
    # The output handshake with Y in chunks of two words (PortWords = 2; three
    # words per row: chunks of 2 and 1).
    "top_out_acc_w2": P(
        "top_out_acc", ["top_out_acc.v", "prim_fifo_sync.v"],
        {"PePerLine": 10, "AccW": 4, "MemW": 32, "YW": 6, "SlotW": 8, "FDepth": 2, "Words": 2, "LenW": 2},
        12,
        {
            "row_done_early": M("top_out_acc.v", "assign pe_ready_o = fire & last;", "assign pe_ready_o = fire;",
                                "the row result is popped after its first chunk"),
        }),
    # The same bank invariants with a two-word load port (PortWords = 2).
    "top_weight_buffer_w2": P(
        "top_weight_buffer", ["top_weight_buffer.v"],
        {"Lanes": 2, "PePerLine": 2, "Depth": 3, "G": 1, "WW": 3, "BidxW": 3, "TileW": 1, "Words": 2, "LenW": 2},
        8,
        {
            "word_select": M("top_weight_buffer.v", "assign wr_word = wr_data_i[wr_j[WJ-1:0] * DW +: DW];",
                             "assign wr_word = wr_data_i[DW-1:0];",
                             "every lane takes the load's first word"),
            "len_ignored": M("top_weight_buffer.v",
                             "wire             wr_take  = wr_en_i & (wr_j < {{(BidxW-LenW){1'b0}}, wr_len_i});",
                             "wire             wr_take  = wr_en_i;",
                             "a word beyond len is written"),
        }),
}


class ToolError(RuntimeError):
    pass


def yosys(script, cwd):
    p = subprocess.run(["yosys", "-q", "-p", script], cwd=cwd, capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def read_script(proof, rtl):
    files = " ".join(os.path.join(rtl, f) for f in proof["files"])
    chp = " ".join(f"-chparam {k} {v}" for k, v in proof["params"].items())
    return (f"read_verilog -formal -DSPECVLA_FORMAL -I{rtl} {files}; "
            f"hierarchy -check -top {proof['top']} {chp}; prep -top {proof['top']}; ")


def structural(proof, rtl, work):
    """Names of comb_free outputs whose register-cut input cone reaches an input."""
    bad = []
    for out in proof["comb_free"]:
        script = (read_script(proof, rtl) + "flatten; opt_clean; "
                  f"select -set cone o:{out} %ci*:-$dff,$adff,$dffe,$adffe,$sdff,$sdffe,$mem,$mem_v2; "
                  "select -set ins i:* i:clk_i i:rst_ni %d; "
                  "select -assert-none @cone @ins %i")
        rc, out_text = yosys(script, work)
        if rc != 0:
            if "Assertion failed" in out_text or "assert-none" in out_text:
                bad.append(out)
            else:
                raise ToolError(f"yosys (structural check of {out}) failed:\n{out_text}")
    return bad


def sat(proof, rtl, work):
    """(status, log) of the k-induction of every assertion of the proof's top:
    "proven", "cex" (an assertion fails in a run from reset: the base case) or
    "open" (the induction step still fails at the step limit)."""
    script = (read_script(proof, rtl) + "flatten; memory_map; opt_clean; async2sync; dffunmap; opt_clean; "
              f"sat -tempinduct -prove-asserts -set-assumes -set-at 1 rst_ni 0 -seq 1 -maxsteps {proof['maxsteps']} "
              "-show-ports")
    # No -verify: with it, Yosys 0.23 can stop on a failing base case before it
    # prints the model (seen on prim_fifo_sync), so the outcome is read from the
    # log lines, which sat prints in every case.
    p = subprocess.run(["yosys", "-p", script], cwd=work, capture_output=True, text=True)
    log = p.stdout + p.stderr
    if p.returncode == 0 and "Induction step proven: SUCCESS!" in log:
        return "proven", log
    if p.returncode == 0 and "model found for base case: FAIL!" in log:
        return "cex", log
    if p.returncode == 0 and "Reached maximum number of time steps -> proof failed." in log:
        return "open", log
    raise ToolError(f"yosys sat ended abnormally:\n{log[-4000:]}")


def counterexample(log):
    """The port values (hex) of the failing base case, one line per step from
    reset (step 1: reset held low), clock omitted."""
    tail = log.split("model found for base case: FAIL!", 1)[-1]
    steps = {}
    for ln in tail.splitlines():
        m = re.match(r"^\s+(\d+)\s+\\(\w+_[io])\s+\S+\s+(\S+)", ln)
        if m and m.group(2) != "clk_i":
            steps.setdefault(int(m.group(1)), []).append(f"{m.group(2)}={m.group(3)}")
    return "\n".join(f"step {t}: " + " ".join(v) for t, v in sorted(steps.items()))


def run_proof(name, rtl=RTL):
    """(structural failures, sat status, log, seconds, induction length)."""
    proof = PROOFS[name]
    with tempfile.TemporaryDirectory(prefix="formal_") as work:
        t0 = time.time()
        bad = structural(proof, rtl, work)
        status, log = sat(proof, rtl, work)
        dt = time.time() - t0
    steps = [int(d) for d in re.findall(r"Trying induction with length (\d+)", log)]
    return bad, status, log, dt, max(steps) if steps else 0


def cmd_prove(name):
    p = PROOFS[name]
    bad, status, log, dt, k = run_proof(name)
    params = ", ".join(f"{a}={b}" for a, b in p["params"].items())
    for out in bad:
        print(f"formal {name}: FAIL structural check: {out} has a combinational path from an input")
    if status == "proven":
        print(f"formal {name} ({params}): every assertion proven by {k}-induction in {dt:.1f} s; "
              f"outputs from registers only: {', '.join(p['comb_free']) or '(none claimed)'}")
    elif status == "cex":
        print(f"formal {name}: FAIL, an assertion fails in step {k + 1} (step 1: reset); counterexample:")
        print(counterexample(log))
    else:
        print(f"formal {name}: FAIL, not inductive within {p['maxsteps']} steps (add a strengthening invariant)")
    return 0 if status == "proven" and not bad else 1


def cmd_mutant(name, mname):
    proof = PROOFS[name]
    mut = proof["mutants"][mname]
    with tempfile.TemporaryDirectory(prefix="formal_mut_") as tmp:
        rtl = os.path.join(tmp, "rtl")
        shutil.copytree(RTL, rtl)
        path = os.path.join(rtl, mut["file"])
        text = open(path).read()
        n = text.count(mut["old"])
        if n != 1:
            print(f"formal mutant {name}/{mname}: the text to mutate occurs {n} times in rtl/{mut['file']} "
                  f"(expected once): {mut['old']!r}", file=sys.stderr)
            return 2
        open(path, "w").write(text.replace(mut["old"], mut["new"]))
        bad, status, log, dt, k = run_proof(name, rtl)
    print(f"formal mutant {name}/{mname} ({mut['why']}):")
    print(f"  rtl/{mut['file']}: {mut['old']!r} -> {mut['new']!r}")
    caught = False
    if bad:
        print(f"  caught by the structural check: {', '.join(bad)} reaches an input combinationally")
        caught = True
    if status == "cex":
        print(f"  caught by the SAT proof ({dt:.1f} s): an assertion fails in step {k + 1} (step 1: reset):")
        print("  " + counterexample(log).replace("\n", "\n  "))
        caught = True
    elif status == "open":
        print(f"  the induction is no longer closed within {proof['maxsteps']} steps, but no counterexample "
              "from reset was found: that is not a catch")
    if not caught:
        print(f"  NOT CAUGHT ({dt:.1f} s)")
    return 0 if caught else 1


def main(argv):
    try:
        if len(argv) >= 2 and argv[1] == "list":
            for n, p in PROOFS.items():
                print(n, " ".join(p["mutants"]))
            return 0
        if len(argv) == 3 and argv[1] == "prove" and argv[2] in PROOFS:
            return cmd_prove(argv[2])
        if len(argv) == 4 and argv[1] == "mutant" and argv[2] in PROOFS and argv[3] in PROOFS[argv[2]]["mutants"]:
            return cmd_mutant(argv[2], argv[3])
        if len(argv) == 2 and argv[1] == "all":
            rc = 0
            for n, p in PROOFS.items():
                rc |= cmd_prove(n)
                for m in p["mutants"]:
                    rc |= cmd_mutant(n, m)
            return rc
    except ToolError as e:
        print(f"formal: error: {e}", file=sys.stderr)
        return 2
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
