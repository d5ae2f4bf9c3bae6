# PE array harness configurations (rtl/pe_unit.v, pe_line.v, pe_array.v).
# Quick ones are small to keep Verilator builds short on 2 cores; the full paper
# configuration (8 lines x 32 PEs x 32 multipliers) is only used by long tests.
set(SPECVLA_PE_RTL
  "${PROJECT_SOURCE_DIR}/rtl/pe_array.v"
  "${PROJECT_SOURCE_DIR}/rtl/pe_line.v"
  "${PROJECT_SOURCE_DIR}/rtl/pe_unit.v"
  "${PROJECT_SOURCE_DIR}/rtl/prim_fifo_sync.v")
# 2 lines x 4 PEs, default depth.
specvla_verilate(vpe_array_l2p4 TOP pe_array PREFIX Vpe_array_l2p4 SOURCES ${SPECVLA_PE_RTL}
  PARAMS -DSPECVLA_ASSERT -GLines=2 -GPePerLine=4)
# 3 lines x 8 PEs with a 2-row result FIFO: admission stalls happen often.
specvla_verilate(vpe_array_l3p8 TOP pe_array PREFIX Vpe_array_l3p8 SOURCES ${SPECVLA_PE_RTL}
  PARAMS -DSPECVLA_ASSERT -GLines=3 -GPePerLine=8 -GResDepth=2)
# 2 lines x 3 PEs with a 32-bit accumulator: rows reach and pass the bound in small tests.
specvla_verilate(vpe_array_l2p3a32 TOP pe_array PREFIX Vpe_array_l2p3a32 SOURCES ${SPECVLA_PE_RTL}
  PARAMS -DSPECVLA_ASSERT -GLines=2 -GPePerLine=3 -GAccW=32)
# 3 lines x 8 PEs with 4 row accumulators per PE and room for two groups
# (ResDepth 8): grouped feed, weight reuse, admission stalls.
specvla_verilate(vpe_array_l3p8r4 TOP pe_array PREFIX Vpe_array_l3p8r4 SOURCES ${SPECVLA_PE_RTL}
  PARAMS -DSPECVLA_ASSERT -GLines=3 -GPePerLine=8 -GRows=4 -GResDepth=8)
# 2 lines x 3 PEs with 2 row accumulators and room for one group (ResDepth 2).
specvla_verilate(vpe_array_l2p3r2 TOP pe_array PREFIX Vpe_array_l2p3r2 SOURCES ${SPECVLA_PE_RTL}
  PARAMS -DSPECVLA_ASSERT -GLines=2 -GPePerLine=3 -GRows=2 -GResDepth=2)
# Full paper configuration (long tests and bench only: its build takes minutes).
if(SPECVLA_LONG)
  specvla_verilate(vpe_array_full TOP pe_array PREFIX Vpe_array_full SOURCES ${SPECVLA_PE_RTL} PAPER_SIZE
    PARAMS -DSPECVLA_ASSERT)
endif()
