add_executable(test_fixed ${CMAKE_CURRENT_SOURCE_DIR}/test_fixed.cpp)
target_link_libraries(test_fixed PRIVATE specvla_model GTest::gtest_main)
specvla_gtest(test_fixed LABELS quick model)
