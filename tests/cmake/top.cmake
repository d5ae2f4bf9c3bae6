# Accelerator top: RTL vs golden model (bit-exact Y_t, counters), RTL cycles vs
# the performance model, multi-layer multi-frame sequences; the performance
# model's own tests; the workload command's error handling.
add_executable(test_top ${CMAKE_CURRENT_SOURCE_DIR}/test_top.cpp)
target_link_libraries(test_top PRIVATE specvla_tb_top specvla_vtop_l2p4 specvla_vtop_l2p10 GTest::gtest_main)
specvla_gtest(test_top LABELS quick rtl top TIMEOUT 900 DISCOVERY_TIMEOUT 60)

add_executable(test_top_sequence ${CMAKE_CURRENT_SOURCE_DIR}/test_top_sequence.cpp)
target_link_libraries(test_top_sequence PRIVATE specvla_tb_top specvla_vtop_l2p4 GTest::gtest_main)
target_compile_definitions(test_top_sequence PRIVATE SPECVLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
specvla_gtest(test_top_sequence LABELS quick rtl top TIMEOUT 900 DISCOVERY_TIMEOUT 60)

add_executable(test_perf_model ${CMAKE_CURRENT_SOURCE_DIR}/test_perf_model.cpp)
target_link_libraries(test_perf_model PRIVATE specvla_model GTest::gtest_main)
target_compile_definitions(test_perf_model PRIVATE SPECVLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
specvla_gtest(test_perf_model LABELS quick model top)

# The workload command: bad input gives a clear error and a non-zero exit.
foreach(_case "unknown;no_such_workload" "malformed;${PROJECT_SOURCE_DIR}/tests/data/top_malformed.json"
              "missing_file;/nonexistent/w.json" "bad_option;rtl_small;--frobnicate")
  list(GET _case 0 _n)
  list(SUBLIST _case 1 -1 _args)
  add_test(NAME workload_bad_${_n} COMMAND specvla_workload ${_args})
  set_tests_properties(workload_bad_${_n} PROPERTIES WILL_FAIL TRUE LABELS "quick;top")
endforeach()
# Configurations the hardware cannot run: the message names the limit (and a non-zero exit).
add_test(NAME workload_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_workload_cli.sh $<TARGET_FILE:specvla_workload>
         ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(workload_cli PROPERTIES LABELS "quick;top")
# Exit status and output both checked (tests/expect_run.py).
set(_expect /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/expect_run.py)
add_test(NAME workload_rtl_small COMMAND ${_expect} 0 "bit-exact with the golden model.*exact, to the cycle"
  $<TARGET_FILE:specvla_workload> rtl_small --rtl)
set_tests_properties(workload_rtl_small PROPERTIES LABELS "quick;rtl;top")
add_test(NAME workload_rtl_ksplit COMMAND ${_expect} 0 "fc1 +1 +300 +12 +2 .*bit-exact with the golden model.*exact, to the cycle"
  $<TARGET_FILE:specvla_workload> rtl_ksplit --rtl)
set_tests_properties(workload_rtl_ksplit PROPERTIES LABELS "quick;rtl;top")
add_test(NAME workload_openvla7b COMMAND ${_expect} 0 "TOTAL" $<TARGET_FILE:specvla_workload> openvla7b)
set_tests_properties(workload_openvla7b PROPERTIES LABELS "quick;top")

if(SPECVLA_LONG)
  add_executable(test_top_full ${CMAKE_CURRENT_SOURCE_DIR}/test_top_full.cpp)
  target_link_libraries(test_top_full PRIVATE specvla_tb_top specvla_vtop_full GTest::gtest_main)
  specvla_gtest(test_top_full LABELS long rtl top TIMEOUT 7200 DISCOVERY_TIMEOUT 120)
endif()

add_executable(test_perf_model_sw ${CMAKE_CURRENT_SOURCE_DIR}/test_perf_model_sw.cpp)
target_link_libraries(test_perf_model_sw PRIVATE specvla_sw GTest::gtest_main)
specvla_gtest(test_perf_model_sw LABELS quick model top)
