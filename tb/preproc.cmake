# Preprocessing module (rtl/preproc.v): Verilated configurations, stimulus
# library, and the demo executable.
set(SPECVLA_PREPROC_RTL
  ${PROJECT_SOURCE_DIR}/rtl/preproc.v
  ${PROJECT_SOURCE_DIR}/rtl/preproc_lane.v
  ${PROJECT_SOURCE_DIR}/rtl/preproc_adder_tree.v
  ${PROJECT_SOURCE_DIR}/rtl/prim_fifo_sync.v)

# LANES = 2: the quick regression configuration.
specvla_verilate(specvla_vpreproc_l2 TOP preproc PREFIX Vpreproc_l2
  SOURCES ${SPECVLA_PREPROC_RTL} PARAMS -GLanes=2 +define+SPECVLA_ASSERT)
# LANES = 8: the paper's configuration (demo, benchmark, one quick run, long regression).
specvla_verilate(specvla_vpreproc_l8 TOP preproc PREFIX Vpreproc_l8
  SOURCES ${SPECVLA_PREPROC_RTL} PARAMS -GLanes=8 +define+SPECVLA_ASSERT)

add_library(specvla_tb_preproc STATIC ${CMAKE_CURRENT_SOURCE_DIR}/preproc_stim.cpp)
target_link_libraries(specvla_tb_preproc PUBLIC specvla_tb_common)

add_executable(preproc_demo ${CMAKE_CURRENT_SOURCE_DIR}/preproc_demo.cpp)
target_link_libraries(preproc_demo PRIVATE specvla_tb_preproc specvla_vpreproc_l8 CLI11::CLI11 nlohmann_json::nlohmann_json)
