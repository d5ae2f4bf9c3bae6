# Accelerator top: RTL vs golden model (bit-exact Y_t, counters), RTL cycles vs
# the performance model, multi-layer multi-frame sequences; the performance
# model's own tests; the workload command's error handling.
add_executable(test_top ${CMAKE_CURRENT_SOURCE_DIR}/test_top.cpp)
target_link_libraries(test_top PRIVATE specvla_tb_top specvla_vtop_l2p4 specvla_vtop_l2p10 GTest::gtest_main)
gtest_discover_tests(test_top PROPERTIES LABELS "quick;rtl;top" TIMEOUT 900 DISCOVERY_TIMEOUT 60)

add_executable(test_top_sequence ${CMAKE_CURRENT_SOURCE_DIR}/test_top_sequence.cpp)
target_link_libraries(test_top_sequence PRIVATE specvla_tb_top specvla_vtop_l2p4 GTest::gtest_main)
target_compile_definitions(test_top_sequence PRIVATE SPECVLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_top_sequence PROPERTIES LABELS "quick;rtl;top" TIMEOUT 900 DISCOVERY_TIMEOUT 60)
