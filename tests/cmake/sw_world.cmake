# Host software, environment half (issue 7 items 1-3, 7; owner: world): robot
# task environment and scene features, VLA/sVLA models, traces.
foreach(_t test_env test_policy test_policy_net test_trace)
  add_executable(${_t} ${CMAKE_CURRENT_SOURCE_DIR}/${_t}.cpp)
  target_link_libraries(${_t} PRIVATE specvla_sw specvla_tb_seeds GTest::gtest_main)
  # gtest_discover_tests flattens a list-valued LABELS property, so the labels
  # are set by an include file that runs after the discovered list is loaded.
  gtest_discover_tests(${_t} TEST_LIST ${_t}_TESTS PROPERTIES LABELS quick DISCOVERY_TIMEOUT 60)
  set(_labels "${CMAKE_CURRENT_BINARY_DIR}/${_t}_labels.cmake")
  file(WRITE "${_labels}" "foreach(_n IN LISTS ${_t}_TESTS)\n  set_tests_properties(\"\${_n}\" PROPERTIES LABELS \"quick;sw\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_labels}")
endforeach()

# trace_dump CLI: exit status and messages for valid / malformed traces and bad options.
if(TARGET trace_dump)
  set(_eval "")
  if(TARGET specvla_eval)
    set(_eval "$<TARGET_FILE:specvla_eval>")
  endif()
  add_test(NAME sw_trace_dump_cli
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_trace_dump.sh" "$<TARGET_FILE:trace_dump>"
            "${PROJECT_BINARY_DIR}/test_trace_dump_scratch" ${_eval})
  set_tests_properties(sw_trace_dump_cli PROPERTIES LABELS "quick;sw;cli" TIMEOUT 300)
endif()
