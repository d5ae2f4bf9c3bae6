# Host software, dataflow half (issue 7 items 4-6, 8): GPU model, HW timing
# stand-in, SpecVLA decisions, discrete-event simulation, and the CLI.
foreach(_t test_gpu_model test_controller test_dataflow)
  add_executable(${_t} ${CMAKE_CURRENT_SOURCE_DIR}/${_t}.cpp)
  target_link_libraries(${_t} PRIVATE specvla_sw GTest::gtest_main)
  gtest_discover_tests(${_t} PROPERTIES LABELS "quick;sw")
endforeach()
