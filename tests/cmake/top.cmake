# Accelerator top: RTL vs golden model (bit-exact Y_t, counters), RTL cycles vs
# the performance model, multi-layer multi-frame sequences; the performance
# model's own tests; the workload command's error handling.
add_executable(test_top ${CMAKE_CURRENT_SOURCE_DIR}/test_top.cpp)
target_link_libraries(test_top PRIVATE specvla_tb_top specvla_tb_state_predictor GTest::gtest_main)
specvla_link_vtops(test_top PRIVATE)  # every quick configuration of rtl/specvla_top_spec.toml (tb/top_configs.cmake)
specvla_gtest(test_top LABELS quick rtl top TIMEOUT 900 DISCOVERY_TIMEOUT 60)

add_executable(test_top_sequence ${CMAKE_CURRENT_SOURCE_DIR}/test_top_sequence.cpp)
target_link_libraries(test_top_sequence PRIVATE specvla_tb_top specvla_vtop_l2p4 GTest::gtest_main)
target_compile_definitions(test_top_sequence PRIVATE SPECVLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
specvla_gtest(test_top_sequence LABELS quick rtl top TIMEOUT 900 DISCOVERY_TIMEOUT 60)

add_executable(test_perf_model ${CMAKE_CURRENT_SOURCE_DIR}/test_perf_model.cpp)
target_link_libraries(test_perf_model PRIVATE specvla_model GTest::gtest_main)
target_compile_definitions(test_perf_model PRIVATE SPECVLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
specvla_gtest(test_perf_model LABELS quick model top)

add_executable(test_top_plan ${CMAKE_CURRENT_SOURCE_DIR}/test_top_plan.cpp)
target_link_libraries(test_top_plan PRIVATE specvla_model specvla_tb_seeds GTest::gtest_main)  # tb/top_configs.hpp
target_compile_definitions(test_top_plan PRIVATE SPECVLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
specvla_gtest(test_top_plan LABELS quick model top)

# The workload command: bad input gives exit status 2 and a message naming the problem
# (tests/expect_run.py checks both; WILL_FAIL alone would also pass on a crash).
set(_expect /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/expect_run.py)
foreach(_case "unknown|error: unknown workload 'no_such_workload': cannot open .*no_such_workload.json|no_such_workload"
              "malformed|error: .*top_malformed.json: malformed JSON|${PROJECT_SOURCE_DIR}/tests/data/top_malformed.json"
              "missing_file|error: unknown workload '/nonexistent/w.json': cannot open /nonexistent/w.json|/nonexistent/w.json"
              "number_overflow|top_number_overflow.json: malformed JSON: .*number overflow|${PROJECT_SOURCE_DIR}/tests/data/top_number_overflow.json"
              "bad_option|argument was not expected: --frobnicate|rtl_small;--frobnicate")
  string(REPLACE "|" ";" _case "${_case}")
  list(GET _case 0 _n)
  list(GET _case 1 _re)
  list(SUBLIST _case 2 -1 _args)
  add_test(NAME workload_bad_${_n} COMMAND ${_expect} 2 "${_re}" $<TARGET_FILE:specvla_workload> ${_args})
  set_tests_properties(workload_bad_${_n} PROPERTIES LABELS "quick;top")
endforeach()
# Configurations the hardware cannot run: the message names the limit (and a non-zero exit).
add_test(NAME workload_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_workload_cli.sh $<TARGET_FILE:specvla_workload>
         ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(workload_cli PROPERTIES LABELS "quick;top")
# Exit status and output both checked (tests/expect_run.py).
add_test(NAME workload_rtl_small COMMAND ${_expect} 0 "bit-exact with the golden model.*exact, to the cycle"
  $<TARGET_FILE:specvla_workload> rtl_small --rtl)
set_tests_properties(workload_rtl_small PROPERTIES LABELS "quick;rtl;top")
add_test(NAME workload_rtl_ksplit COMMAND ${_expect} 0 "fc1 +1 +300 +12 +[2-9] +[GT][O-][CW] .*bit-exact with the golden model.*exact, to the cycle"
  $<TARGET_FILE:specvla_workload> rtl_ksplit --rtl)
set_tests_properties(workload_rtl_ksplit PROPERTIES LABELS "quick;rtl;top")
add_test(NAME workload_openvla7b COMMAND ${_expect} 0 "TOTAL" $<TARGET_FILE:specvla_workload> openvla7b)
set_tests_properties(workload_openvla7b PROPERTIES LABELS "quick;top")

if(SPECVLA_LONG)
  add_executable(test_top_full ${CMAKE_CURRENT_SOURCE_DIR}/test_top_full.cpp)
  target_link_libraries(test_top_full PRIVATE specvla_tb_top GTest::gtest_main)
  specvla_link_vtops(test_top_full PRIVATE LONG_ONLY)  # its typed suite: the spec's long configurations
  specvla_gtest(test_top_full LABELS long rtl top TIMEOUT 7200 DISCOVERY_TIMEOUT 120)
endif()

add_executable(test_perf_model_sw ${CMAKE_CURRENT_SOURCE_DIR}/test_perf_model_sw.cpp)
target_link_libraries(test_perf_model_sw PRIVATE specvla_sw GTest::gtest_main)
specvla_gtest(test_perf_model_sw LABELS quick model top)
