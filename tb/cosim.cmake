# RTL co-simulation (docs/cosim.md): the engine (the Verilated accelerator top
# behind a DRAM model, programmed through its registers; golden-model and
# performance-model checks, host-software adapters, live and replay runs) and
# the specvla_cosim command. It runs on any Verilated top configuration of
# rtl/specvla_top_spec.toml (default the quick l2p4; the quick ones are built for
# the top's tests anyway; the long ones, e.g. the paper-size full, are linked
# only with SPECVLA_LONG: tb/top_configs.cmake's specvla_link_vtops).
include(${CMAKE_CURRENT_LIST_DIR}/top.cmake)  # specvla_link_vtops (the glob reaches top.cmake later)
add_library(specvla_tb_cosim STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/cosim_rtl.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cosim_engine.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cosim_host.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cosim_run.cpp)
target_link_libraries(specvla_tb_cosim PUBLIC specvla_tb_top specvla_sw)
specvla_link_vtops(specvla_tb_cosim PUBLIC WITH_LONG)

add_executable(specvla_cosim ${CMAKE_CURRENT_SOURCE_DIR}/specvla_cosim.cpp)
target_link_libraries(specvla_cosim PRIVATE specvla_tb_cosim CLI11::CLI11)
