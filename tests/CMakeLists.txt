# Tests. Each block owns one fragment tests/cmake/<block>.cmake.
# Labels: "quick" runs by default (`make test` = `ctest -LE long`);
# "long" are the long regressions (`make test-long`).
include(GoogleTest)
include(${PROJECT_SOURCE_DIR}/cmake/specvla_gtest.cmake)
file(GLOB SPECVLA_TEST_FRAGMENTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmake/*.cmake")
list(SORT SPECVLA_TEST_FRAGMENTS)
foreach(_f IN LISTS SPECVLA_TEST_FRAGMENTS)
  include(${_f})
endforeach()
# Sanitizer build: the model / host-software script tests also carry label sanitize.
specvla_sanitize_script_tests()
