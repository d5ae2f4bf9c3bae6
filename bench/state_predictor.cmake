# bench_state_predictor: host entry points (ns/call) and Verilator throughput.
add_executable(bench_state_predictor ${CMAKE_CURRENT_SOURCE_DIR}/bench_state_predictor.cpp)
target_link_libraries(bench_state_predictor PRIVATE specvla_tb_state_predictor CLI11::CLI11)
