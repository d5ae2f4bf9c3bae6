# Preprocessing module: golden model vs plain reference, RTL vs golden model.


add_executable(test_preproc ${CMAKE_CURRENT_SOURCE_DIR}/test_preproc.cpp)
target_link_libraries(test_preproc PRIVATE specvla_tb_preproc GTest::gtest_main)
specvla_gtest(test_preproc LABELS quick model preproc)

add_executable(test_preproc_rtl ${CMAKE_CURRENT_SOURCE_DIR}/test_preproc_rtl.cpp)
target_link_libraries(test_preproc_rtl PRIVATE specvla_tb_preproc specvla_vpreproc_l2 specvla_vpreproc_l8
  GTest::gtest_main)
specvla_gtest(test_preproc_rtl LABELS quick rtl preproc TIMEOUT 600)

if(SPECVLA_LONG)
  # LANES = 8, 20 seeds x 10^5 random blocks and 20 reset seeds.
  add_executable(test_preproc_rtl_long ${CMAKE_CURRENT_SOURCE_DIR}/test_preproc_rtl.cpp)
  target_compile_definitions(test_preproc_rtl_long PRIVATE SPECVLA_PREPROC_LONG)
  target_link_libraries(test_preproc_rtl_long PRIVATE specvla_tb_preproc specvla_vpreproc_l2 specvla_vpreproc_l8
    GTest::gtest_main)
  specvla_gtest(test_preproc_rtl_long LABELS long rtl preproc TIMEOUT 3600)
endif()

# Second simulator: Icarus Verilog (4-state) on golden-model vectors, 3 seeds.
add_test(NAME preproc_icarus COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/run_icarus.py preproc
  $<TARGET_FILE:specvla_icarus_vectors> ${PROJECT_BINARY_DIR}/icarus)
set_tests_properties(preproc_icarus PROPERTIES LABELS "quick;rtl;preproc;icarus" TIMEOUT 900)
