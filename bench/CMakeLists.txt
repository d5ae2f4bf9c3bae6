# Benchmarks (`make bench` runs every bin/bench_*). Each block owns one fragment
# bench/<block>.cmake, so blocks can be added without touching this file.
# Benchmarks print figures; they never assert timings.
file(GLOB SPECVLA_BENCH_FRAGMENTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
list(SORT SPECVLA_BENCH_FRAGMENTS)
foreach(_f IN LISTS SPECVLA_BENCH_FRAGMENTS)
  include(${_f})
endforeach()
