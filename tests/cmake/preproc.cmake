# Preprocessing module: golden model vs plain reference, RTL vs golden model.
#
# Labels are attached after discovery (a TEST_INCLUDE_FILES script over the
# discovered test list): gtest_discover_tests(... PROPERTIES LABELS "a;b")
# splits the list into separate arguments (CMake 3.25), which keeps only "a".
function(specvla_preproc_labels target labels)
  set(_f "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
  file(WRITE "${_f}" "foreach(_t IN LISTS ${target}_TESTS)\n  set_tests_properties(\"\${_t}\" PROPERTIES LABELS \"${labels}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_f}")
endfunction()

add_executable(test_preproc ${CMAKE_CURRENT_SOURCE_DIR}/test_preproc.cpp)
# specvla_vpreproc_l2 only for the Verilator include path of tb_common.hpp (seeds())
target_link_libraries(test_preproc PRIVATE specvla_tb_preproc specvla_vpreproc_l2 GTest::gtest_main)
gtest_discover_tests(test_preproc)
specvla_preproc_labels(test_preproc "quick;model;preproc")

add_executable(test_preproc_rtl ${CMAKE_CURRENT_SOURCE_DIR}/test_preproc_rtl.cpp)
target_link_libraries(test_preproc_rtl PRIVATE specvla_tb_preproc specvla_vpreproc_l2 specvla_vpreproc_l8
  GTest::gtest_main)
gtest_discover_tests(test_preproc_rtl PROPERTIES TIMEOUT 600)
specvla_preproc_labels(test_preproc_rtl "quick;rtl;preproc")

if(SPECVLA_LONG)
  # LANES = 8, 20 seeds x 10^5 random blocks and 20 reset seeds.
  add_executable(test_preproc_rtl_long ${CMAKE_CURRENT_SOURCE_DIR}/test_preproc_rtl.cpp)
  target_compile_definitions(test_preproc_rtl_long PRIVATE SPECVLA_PREPROC_LONG)
  target_link_libraries(test_preproc_rtl_long PRIVATE specvla_tb_preproc specvla_vpreproc_l2 specvla_vpreproc_l8
    GTest::gtest_main)
  gtest_discover_tests(test_preproc_rtl_long PROPERTIES TIMEOUT 3600)
  specvla_preproc_labels(test_preproc_rtl_long "long;rtl;preproc")
endif()
