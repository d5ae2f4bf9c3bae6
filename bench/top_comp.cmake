# bench_top_comp: where the accelerator top's COMP cycles go and the ResDepth
# sweep (exact performance model; docs/arch.md "Where COMP's cycles go").
add_executable(bench_top_comp ${CMAKE_CURRENT_SOURCE_DIR}/bench_top_comp.cpp)
target_link_libraries(bench_top_comp PRIVATE specvla_model)
