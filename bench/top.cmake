# bench_top: Verilator speed of the accelerator top (cycles per CPU-second).
add_executable(bench_top ${CMAKE_CURRENT_SOURCE_DIR}/bench_top.cpp)
target_link_libraries(bench_top PRIVATE specvla_tb_top specvla_vtop_l2p4 CLI11::CLI11)
target_compile_options(bench_top PRIVATE -Wall -Wextra)
if(SPECVLA_LONG)
  target_link_libraries(bench_top PRIVATE specvla_vtop_full)
  target_compile_definitions(bench_top PRIVATE SPECVLA_BENCH_TOP_FULL)
endif()
