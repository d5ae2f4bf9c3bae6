// The accelerator top's state-predictor side (docs/arch.md "Register map": the
// predictor has its own sp_* stream ports and takes C[k], T_s and T_d from the
// register file), as a driver uses it: the configuration over the register
// port, then one transaction at a time with the output always ready and the
// memory port idle. Shared by the co-simulation (tb/cosim_rtl.cpp) and the top
// tests; the predictor's own stream protocol (bubbles, backpressure, resets) is
// tested on the module (tests/test_state_predictor_rtl.cpp).
#pragma once
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "specvla/params.hpp"
#include "specvla/state_predictor.hpp"
#include "state_predictor_harness.hpp"
#include "tb_bits.hpp"
#include "top_harness.hpp"

namespace specvla::top::tb {

// One input beat of the predictor's stream (numerics.md §9.7), as the module's
// harness has it.
using SpBeat = specvla::tb::sp::Beat;

// One transaction's result as the sp_out_* ports carry it, and how it came.
struct SpResult {
  bool state = false, accept = false, active = false;
  int count = 0;
  uint64_t dist = 0;
  int terminate_pulses = 0;        // sp_terminate_o pulses seen during the transaction
  bool terminate_outside = false;  // sp_terminate_o high in a cycle without a valid result
  int64_t cycles = 0;              // first input beat .. result handshake, inclusive
  int beats = 0;
};

// Writes the predictor's configuration: SP_COEF0..6, SP_TS_LO/HI, SP_TD_LO/HI.
template <class V>
void program_sp(TopHarness<V>& h, const specvla::sp::Config& c) {
  for (int k = 0; k < specvla::sp::DIMS; ++k) h.reg_write(reg::SP_COEF0 + k, c.coef[k]);
  h.reg_write(reg::SP_TS_LO, static_cast<uint32_t>(c.ts));
  h.reg_write(reg::SP_TS_HI, static_cast<uint32_t>(c.ts >> 32));
  h.reg_write(reg::SP_TD_LO, static_cast<uint32_t>(c.td));
  h.reg_write(reg::SP_TD_HI, static_cast<uint32_t>(c.td >> 32));
}

// Presents the beats back to back with the output always ready, until the
// transaction's one result has been taken; throws on a hang.
template <class V>
SpResult run_sp(TopHarness<V>& h, const std::vector<SpBeat>& beats, int64_t limit = 100000) {
  namespace p = specvla::param;
  auto& dut = h.dut();
  auto& v = dut.m();
  v.rd_req_ready_i = 0;
  v.rd_rsp_valid_i = 0;
  v.wr_ready_i = 0;
  SpResult r;
  r.beats = static_cast<int>(beats.size());
  size_t bi = 0;
  bool got = false;
  for (int64_t cyc = 0; cyc < limit && !got; ++cyc) {
    const bool valid = bi < beats.size();
    if (valid) {
      const SpBeat& b = beats[bi];
      v.sp_in_mode_i = b.mode;
      v.sp_in_hdr_i = b.hdr;
      v.sp_in_last_i = b.last;
      v.sp_in_gs_i = b.gs;
      for (int k = 0; k < specvla::sp::DIMS; ++k) {
        specvla::tb::set_bits(v.sp_in_a_i, p::SP_IN_W * k, p::SP_IN_W, static_cast<uint16_t>(b.a[k]));
        specvla::tb::set_bits(v.sp_in_b_i, p::SP_IN_W * k, p::SP_IN_W, static_cast<uint16_t>(b.b[k]));
      }
    }
    v.sp_in_valid_i = valid;
    v.sp_out_ready_i = 1;
    dut.eval();
    const bool fire = valid && v.sp_in_ready_o;
    if (v.sp_terminate_o) {
      ++r.terminate_pulses;
      if (!v.sp_out_valid_o) r.terminate_outside = true;
    }
    if (v.sp_out_valid_o) {
      r.state = v.sp_out_mode_o;
      r.accept = v.sp_out_accept_o;
      r.active = v.sp_out_active_o;
      r.count = v.sp_out_count_o;
      r.dist = v.sp_out_dist_o;
      r.cycles = cyc + 1;
      got = true;
    }
    dut.tick();
    if (fire) ++bi;
  }
  v.sp_in_valid_i = 0;
  dut.eval();
  if (!got)
    throw std::runtime_error(
        fmt::format("state predictor RTL (specvla_top sp_* ports): no result within {} cycles (hang)", limit));
  return r;
}

}  // namespace specvla::top::tb
