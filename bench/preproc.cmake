# bench_preproc: golden-model and Verilator throughput of the preprocessing module.
add_executable(bench_preproc ${CMAKE_CURRENT_SOURCE_DIR}/bench_preproc.cpp)
target_link_libraries(bench_preproc PRIVATE specvla_tb_preproc specvla_vpreproc_l2 specvla_vpreproc_l8 CLI11::CLI11)
