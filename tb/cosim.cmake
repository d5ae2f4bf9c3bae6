# RTL co-simulation (docs/cosim.md): the engine (the Verilated accelerator top
# 2 lanes x 4 PEs behind a DRAM model, programmed through its registers;
# golden-model and performance-model checks, host-software adapters, live and
# replay runs) and the specvla_cosim command. It reuses the top's quick
# Verilated configuration (tb/top.cmake: specvla_vtop_l2p4, no extra Verilator build).
add_library(specvla_tb_cosim STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/cosim_rtl.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cosim_engine.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cosim_run.cpp)
target_link_libraries(specvla_tb_cosim PUBLIC specvla_tb_top specvla_sw specvla_vtop_l2p4)

add_executable(specvla_cosim ${CMAKE_CURRENT_SOURCE_DIR}/specvla_cosim.cpp)
target_link_libraries(specvla_cosim PRIVATE specvla_tb_cosim CLI11::CLI11)
