# Host software, dataflow half (issue 7 items 4-6, 8): GPU model, HW timing
# stand-in, SpecVLA decisions, discrete-event simulation, and the CLI.
foreach(_t test_gpu_model test_controller test_dataflow)
  add_executable(${_t} ${CMAKE_CURRENT_SOURCE_DIR}/${_t}.cpp)
  target_link_libraries(${_t} PRIVATE specvla_sw specvla_tb_seeds GTest::gtest_main)
  # gtest_discover_tests flattens a list-valued LABELS property ("quick;sw"
  # becomes LABELS=quick plus a bogus property "sw"), so the labels are set by a
  # small include file that runs after the discovered test list is loaded.
  gtest_discover_tests(${_t} TEST_LIST ${_t}_TESTS PROPERTIES LABELS quick)
  set(_labels "${CMAKE_CURRENT_BINARY_DIR}/${_t}_labels.cmake")
  file(WRITE "${_labels}" "foreach(_n IN LISTS ${_t}_TESTS)\n  set_tests_properties(\"\${_n}\" PROPERTIES LABELS \"quick;sw\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_labels}")
endforeach()

# The CLI: every bad option (thresholds, L, names, config file, output dir) exits
# non-zero with a clear message; outputs of an earlier run survive a failing one.
add_test(NAME sw_cli_options
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh" "$<TARGET_FILE:specvla_eval>"
          "${PROJECT_BINARY_DIR}/test_cli_scratch")
set_tests_properties(sw_cli_options PROPERTIES LABELS "quick;sw;cli" TIMEOUT 300)

# docs/sw.md's CLI tables list exactly the options --help prints, and every --config key.
if(TARGET specvla_train)
  add_test(NAME sw_cli_docs
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_cli_docs.sh" "$<TARGET_FILE:specvla_eval>"
            "$<TARGET_FILE:specvla_train>" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(sw_cli_docs PROPERTIES LABELS "quick;sw;cli" TIMEOUT 60)
endif()

# Long: the whole evaluation (`--full`, one episode per point) and every output.
add_test(NAME sw_cli_full
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_cli_full.sh" "$<TARGET_FILE:specvla_eval>"
          "${PROJECT_BINARY_DIR}/test_cli_full_out")
set_tests_properties(sw_cli_full PROPERTIES LABELS "long;sw;cli" TIMEOUT 1800)

# docs/sw.md's evaluation tables: the generator (make eval-tables) on a 1-episode configuration.
add_test(NAME sw_eval_tables
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_eval_tables.sh" "$<TARGET_FILE:specvla_eval>"
          "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/test_eval_tables_scratch")
set_tests_properties(sw_eval_tables PROPERTIES LABELS "quick;sw;cli" TIMEOUT 600)
