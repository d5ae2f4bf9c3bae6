# PE array: model tests, quick RTL cross-checks on small configurations, and the
# full paper configuration (8 x 32 x 32) as a "long" test (configure with
# -DSPECVLA_LONG=ON, i.e. `make test-long`).
add_executable(test_pe_model ${CMAKE_CURRENT_SOURCE_DIR}/test_pe_model.cpp)
target_link_libraries(test_pe_model PRIVATE specvla_tb_seeds specvla_model GTest::gtest_main)
specvla_gtest(test_pe_model LABELS quick model pe)

add_executable(test_pe_array ${CMAKE_CURRENT_SOURCE_DIR}/test_pe_array.cpp)
target_link_libraries(test_pe_array PRIVATE vpe_array_l2p4 vpe_array_l3p8 vpe_array_l2p3a32
  vpe_array_l3p8r4 vpe_array_l2p3r2
  specvla_tb_common GTest::gtest_main)
specvla_gtest(test_pe_array LABELS quick rtl pe DISCOVERY_TIMEOUT 60)

if(SPECVLA_LONG)
  add_executable(test_pe_array_full ${CMAKE_CURRENT_SOURCE_DIR}/test_pe_array_full.cpp)
  target_link_libraries(test_pe_array_full PRIVATE vpe_array_full specvla_tb_common GTest::gtest_main)
  specvla_gtest(test_pe_array_full LABELS long rtl pe DISCOVERY_TIMEOUT 120)
endif()
