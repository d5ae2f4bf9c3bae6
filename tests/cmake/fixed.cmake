add_executable(test_fixed ${CMAKE_CURRENT_SOURCE_DIR}/test_fixed.cpp)
target_link_libraries(test_fixed PRIVATE specvla_model GTest::gtest_main)
gtest_discover_tests(test_fixed PROPERTIES LABELS "quick;model")
