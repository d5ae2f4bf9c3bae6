# Host software, dataflow half (issue 7 items 4-6, 8): GPU model, HW timing
# stand-in, SpecVLA decisions, discrete-event simulation, and the CLI.
foreach(_t test_gpu_model test_controller test_dataflow)
  add_executable(${_t} ${CMAKE_CURRENT_SOURCE_DIR}/${_t}.cpp)
  target_link_libraries(${_t} PRIVATE specvla_sw GTest::gtest_main)
  gtest_discover_tests(${_t} PROPERTIES LABELS "quick;sw")
endforeach()

# The CLI: every bad option (thresholds, L, names, config file, output dir) exits
# non-zero with a clear message; outputs of an earlier run survive a failing one.
add_test(NAME sw_cli_options
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh" "$<TARGET_FILE:specvla_eval>"
          "${PROJECT_BINARY_DIR}/test_cli_scratch")
set_tests_properties(sw_cli_options PROPERTIES LABELS "quick;sw;cli" TIMEOUT 300)
