cmake_minimum_required(VERSION 3.16)
project(specvla LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

# Every dependency is a Debian package; scripts/setup.sh installs them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT})
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(benchmark QUIET)

include(cmake/specvla_params.cmake)
include(cmake/specvla_verilate.cmake)
include(cmake/specvla_warnings.cmake)
include(cmake/specvla_sanitize.cmake)

enable_testing()
# Default suite: `ctest -LE long`. Long regressions carry the label "long"; their
# (slow to verilate) targets exist only with -DSPECVLA_LONG=ON (`make test-long`),
# so `make test` never pays for building them.
option(SPECVLA_LONG "Build the long regressions (full-size configurations)" OFF)

add_subdirectory(model)
add_subdirectory(tb)
foreach(_d sw bench synth fuzz)
  if(EXISTS "${PROJECT_SOURCE_DIR}/${_d}/CMakeLists.txt")
    add_subdirectory(${_d})
  endif()
endforeach()
add_subdirectory(tests)

# -Wall -Wextra -Werror on every project target (not on Verilator's output);
# in the sanitizer build, the sanitize tests and the targets left out.
specvla_project_targets("${PROJECT_SOURCE_DIR}" _specvla_targets)
specvla_apply_warnings("${_specvla_targets}")
specvla_sanitize_targets("${_specvla_targets}")
