# specvla_gtest(<target> LABELS <l1> [<l2> ...] [TIMEOUT <s>] [DISCOVERY_TIMEOUT <s>])
#
# gtest_discover_tests() with every label applied. Passing a list-valued
# `PROPERTIES LABELS "a;b"` to gtest_discover_tests keeps only "a" (CMake 3.25
# flattens the list), so the labels are set by a TEST_INCLUDE_FILES script that
# runs after the discovered test list is loaded.
function(specvla_gtest target)
  cmake_parse_arguments(A "" "TIMEOUT;DISCOVERY_TIMEOUT" "LABELS" ${ARGN})
  if(NOT A_LABELS)
    message(FATAL_ERROR "specvla_gtest(${target}): LABELS is required (quick or long, plus areas)")
  endif()
  set(_dt 60)
  if(A_DISCOVERY_TIMEOUT)
    set(_dt ${A_DISCOVERY_TIMEOUT})
  endif()
  if(A_TIMEOUT)
    gtest_discover_tests(${target} TEST_LIST ${target}_TESTS DISCOVERY_TIMEOUT ${_dt}
                         PROPERTIES TIMEOUT ${A_TIMEOUT})
  else()
    gtest_discover_tests(${target} TEST_LIST ${target}_TESTS DISCOVERY_TIMEOUT ${_dt})
  endif()
  set(_f "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
  file(WRITE "${_f}"
       "foreach(_t IN LISTS ${target}_TESTS)\n  set_tests_properties(\"\${_t}\" PROPERTIES LABELS \"${A_LABELS}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_f}")
endfunction()
