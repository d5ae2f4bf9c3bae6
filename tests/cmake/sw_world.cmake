# Host software: robot task environment, features, VLA/sVLA models, traces (owner: world).
foreach(_t test_env test_policy test_trace)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_t}.cpp)
    add_executable(${_t} ${CMAKE_CURRENT_SOURCE_DIR}/${_t}.cpp)
    target_link_libraries(${_t} PRIVATE specvla_sw GTest::gtest_main)
    gtest_discover_tests(${_t} PROPERTIES LABELS "quick;sw" DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
