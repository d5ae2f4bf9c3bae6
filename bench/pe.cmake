# bench_pe: PE array utilization / cycle bound (model) and Verilator speed.
add_executable(bench_pe ${CMAKE_CURRENT_SOURCE_DIR}/bench_pe.cpp)
target_link_libraries(bench_pe PRIVATE vpe_array_l3p8 specvla_tb_common CLI11::CLI11)
if(SPECVLA_LONG)
  target_link_libraries(bench_pe PRIVATE vpe_array_full)
  target_compile_definitions(bench_pe PRIVATE SPECVLA_BENCH_PE_FULL)
endif()
