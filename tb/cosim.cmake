# RTL co-simulation (docs/cosim.md): the engine (Verilated state predictor,
# preprocessing LANES=2 -> PE array 2x4, golden-model checks, host-software
# adapters, live and replay runs) and the specvla_cosim command. It reuses the
# quick Verilated configurations of the blocks' own fragments (no extra
# Verilator build): specvla_vstate_predictor, specvla_vpreproc_l2, vpe_array_l2p4.
add_library(specvla_tb_cosim STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/cosim_rtl.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cosim_engine.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cosim_run.cpp)
target_link_libraries(specvla_tb_cosim PUBLIC specvla_tb_common specvla_sw specvla_vstate_predictor
  specvla_vpreproc_l2 vpe_array_l2p4)

add_executable(specvla_cosim ${CMAKE_CURRENT_SOURCE_DIR}/specvla_cosim.cpp)
target_link_libraries(specvla_cosim PRIVATE specvla_tb_cosim CLI11::CLI11)
