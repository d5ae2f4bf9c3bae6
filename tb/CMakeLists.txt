# Verilator harnesses. Each block owns one fragment tb/<block>.cmake, so blocks
# can be added without touching this file.
# Seeds only (tb_seeds.hpp): model and host-software tests, no Verilator.
add_library(specvla_tb_seeds INTERFACE)
target_include_directories(specvla_tb_seeds INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(specvla_tb_seeds INTERFACE fmt::fmt)
add_library(specvla_tb_common INTERFACE)
target_include_directories(specvla_tb_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(specvla_tb_common INTERFACE specvla_tb_seeds specvla_model fmt::fmt)
target_compile_definitions(specvla_tb_common INTERFACE SPECVLA_BUILD_DIR="${PROJECT_BINARY_DIR}")
if(SPECVLA_COVERAGE)
  target_compile_definitions(specvla_tb_common INTERFACE SPECVLA_COVERAGE=1)
endif()
file(GLOB SPECVLA_TB_FRAGMENTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
list(SORT SPECVLA_TB_FRAGMENTS)
foreach(_f IN LISTS SPECVLA_TB_FRAGMENTS)
  include(${_f})
endforeach()
