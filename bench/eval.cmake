# bench_eval_mechanisms: measurements behind docs/sw.md's explanations of the evaluation's gaps
# (Dadu-Corki-like streaming variants, the quantized sVLA's error per action dimension).
add_executable(bench_eval_mechanisms ${CMAKE_CURRENT_SOURCE_DIR}/bench_eval_mechanisms.cpp)
target_link_libraries(bench_eval_mechanisms PRIVATE specvla_sw CLI11::CLI11)
