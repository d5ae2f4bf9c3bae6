# bench_env: host-software environment, scene features, sVLA forward passes and trace I/O (owner: world).
add_executable(bench_env ${CMAKE_CURRENT_SOURCE_DIR}/bench_env.cpp)
target_link_libraries(bench_env PRIVATE specvla_sw CLI11::CLI11)
