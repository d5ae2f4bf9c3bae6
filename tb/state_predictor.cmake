# State predictor (rtl/state_predictor.v): one Verilated configuration (the paper's:
# 7 lanes, 3-level tree; small enough for the quick suite) and the harness library.
specvla_verilate(specvla_vstate_predictor TOP state_predictor PREFIX Vstate_predictor
  SOURCES ${PROJECT_SOURCE_DIR}/rtl/state_predictor.v PARAMS +define+SPECVLA_ASSERT)

add_library(specvla_tb_state_predictor STATIC ${CMAKE_CURRENT_SOURCE_DIR}/state_predictor_harness.cpp)
target_link_libraries(specvla_tb_state_predictor PUBLIC specvla_tb_common specvla_vstate_predictor)
