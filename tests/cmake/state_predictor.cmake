# State predictor: model tests (encodings, float references, epsilon bound) and
# the RTL-vs-model cross-check (tb/state_predictor_harness.*).
add_executable(test_state_predictor_model ${CMAKE_CURRENT_SOURCE_DIR}/test_state_predictor_model.cpp)
# tb_common.hpp (seeds) includes verilated.h: link a Verilated library for its include path.
target_link_libraries(test_state_predictor_model PRIVATE specvla_tb_common specvla_vstate_predictor GTest::gtest_main)
target_compile_options(test_state_predictor_model PRIVATE -Wall -Wextra)
gtest_discover_tests(test_state_predictor_model PROPERTIES LABELS "quick;model;state_predictor")
