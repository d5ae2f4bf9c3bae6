# State predictor: model tests (encodings, float references, epsilon bound) and
# the RTL-vs-model cross-check (tb/state_predictor_harness.*).
add_executable(test_state_predictor_model ${CMAKE_CURRENT_SOURCE_DIR}/test_state_predictor_model.cpp)
target_link_libraries(test_state_predictor_model PRIVATE specvla_tb_seeds specvla_model GTest::gtest_main)
# gtest_add_tests (static scan of TEST()) so that several labels can be set:
# gtest_discover_tests(... PROPERTIES LABELS "a;b") keeps only the first one.
gtest_add_tests(TARGET test_state_predictor_model TEST_LIST _sp_model_tests)
set_tests_properties(${_sp_model_tests} PROPERTIES LABELS "quick;model;state_predictor")

add_executable(test_state_predictor_rtl ${CMAKE_CURRENT_SOURCE_DIR}/test_state_predictor_rtl.cpp)
target_link_libraries(test_state_predictor_rtl PRIVATE specvla_tb_state_predictor GTest::gtest_main)
gtest_add_tests(TARGET test_state_predictor_rtl TEST_LIST _sp_rtl_tests)
set_tests_properties(${_sp_rtl_tests} PROPERTIES LABELS "quick;rtl;state_predictor")
# Long regression: the same random cross-checks over 500 seeds (no extra Verilation).
add_test(NAME state_predictor_rtl_long_random
  COMMAND test_state_predictor_rtl --gtest_filter=StatePredictorRandom.*)
set_tests_properties(state_predictor_rtl_long_random PROPERTIES LABELS "long;rtl;state_predictor"
  ENVIRONMENT "SPECVLA_SEEDS=500")

# Second simulator: Icarus Verilog (4-state) on golden-model vectors, 3 seeds.
add_test(NAME state_predictor_icarus COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/run_icarus.py
  state_predictor $<TARGET_FILE:specvla_icarus_vectors> ${PROJECT_BINARY_DIR}/icarus)
set_tests_properties(state_predictor_icarus PROPERTIES LABELS "quick;rtl;state_predictor;icarus" TIMEOUT 900)
