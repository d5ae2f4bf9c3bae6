# Accelerator top (rtl/specvla_top.v): Verilated configurations and the
# specvla_workload command. Quick configurations are small (Verilator build
# time on 2 cores); the paper's configuration exists only with SPECVLA_LONG.
# Included by tb/CMakeLists.txt's glob and first by the fragments that use its
# targets before the glob reaches it (cosim.cmake): the guard skips the rest.
include_guard(GLOBAL)
set(SPECVLA_TOP_RTL
  ${PROJECT_SOURCE_DIR}/rtl/specvla_top.v
  ${PROJECT_SOURCE_DIR}/rtl/top_regfile.v
  ${PROJECT_SOURCE_DIR}/rtl/top_rd_arb.v
  ${PROJECT_SOURCE_DIR}/rtl/top_pair_reg.v
  ${PROJECT_SOURCE_DIR}/rtl/top_perf_cnt.v
  ${PROJECT_SOURCE_DIR}/rtl/top_phase_ctrl.v
  ${PROJECT_SOURCE_DIR}/rtl/top_row_admit.v
  ${PROJECT_SOURCE_DIR}/rtl/top_feat_agen.v
  ${PROJECT_SOURCE_DIR}/rtl/top_w_agen.v
  ${PROJECT_SOURCE_DIR}/rtl/top_y_agen.v
  ${PROJECT_SOURCE_DIR}/rtl/top_block_buffer.v
  ${PROJECT_SOURCE_DIR}/rtl/top_weight_buffer.v
  ${PROJECT_SOURCE_DIR}/rtl/top_out_acc.v
  ${PROJECT_SOURCE_DIR}/rtl/preproc.v
  ${PROJECT_SOURCE_DIR}/rtl/preproc_lane.v
  ${PROJECT_SOURCE_DIR}/rtl/preproc_adder_tree.v
  ${PROJECT_SOURCE_DIR}/rtl/pe_array.v
  ${PROJECT_SOURCE_DIR}/rtl/pe_line.v
  ${PROJECT_SOURCE_DIR}/rtl/pe_unit.v
  ${PROJECT_SOURCE_DIR}/rtl/state_predictor.v
  ${PROJECT_SOURCE_DIR}/rtl/prim_fifo_sync.v)
# The Verilated configurations (targets specvla_vtop_<name>, classes Vtop_<name>):
# rtl/specvla_top_spec.toml's list, generated into tb/top_configs.cmake (their
# TopConfigs into tb/top_configs.hpp) by scripts/top_spec.py.
include(${CMAKE_CURRENT_LIST_DIR}/top_configs.cmake)

add_library(specvla_tb_top STATIC ${CMAKE_CURRENT_SOURCE_DIR}/top_mem.cpp)
target_link_libraries(specvla_tb_top PUBLIC specvla_tb_common)


add_executable(specvla_workload ${CMAKE_CURRENT_SOURCE_DIR}/specvla_workload.cpp)
target_link_libraries(specvla_workload PRIVATE specvla_tb_top specvla_vtop_l2p4 CLI11::CLI11)
target_compile_definitions(specvla_workload PRIVATE SPECVLA_WORKLOAD_DIR="${PROJECT_SOURCE_DIR}/workloads")

# Every port assertion of the top can fire: one planted bug per assertion (and
# clean runs where none may fire), Icarus Verilog on a small layer
# (tb/icarus/top_assert_mutants.py; about 2.5 CPU-minutes, so label long).
add_test(NAME top_assert_mutants COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tb/icarus/top_assert_mutants.py)
set_tests_properties(top_assert_mutants PROPERTIES LABELS "long;rtl;top;icarus" TIMEOUT 3600)
