# Host software. Every sw/src/*.cpp is part of the library specvla_sw; every
# sw/apps/<name>.cpp becomes the executable <name> (in build/bin), linked with it.
file(GLOB SPECVLA_SW_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(specvla_sw STATIC ${SPECVLA_SW_SOURCES})
target_include_directories(specvla_sw PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(specvla_sw PUBLIC specvla_model Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
# The shipped policy weights (sw/data/policy.bin) are found from the source tree.
target_compile_definitions(specvla_sw PRIVATE SPECVLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(specvla_sw PRIVATE CLI11::CLI11)  # sw/src/cli.cpp

# Optional MuJoCo physics backend (docs/sw.md "MuJoCo backend"; Debian libmujoco-dev,
# which scripts/setup.sh installs). AUTO: built when found; ON: required; OFF: never.
# Without it the kinematic backend is the only one and --env mujoco is a clear error.
set(SPECVLA_MUJOCO AUTO CACHE STRING "Build the MuJoCo environment backend: AUTO, ON or OFF")
set_property(CACHE SPECVLA_MUJOCO PROPERTY STRINGS AUTO ON OFF)
if(NOT SPECVLA_MUJOCO MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "SPECVLA_MUJOCO must be AUTO, ON or OFF (got '${SPECVLA_MUJOCO}')")
endif()
set(SPECVLA_HAVE_MUJOCO OFF)
if(NOT SPECVLA_MUJOCO STREQUAL "OFF")
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(MUJOCO_LIBRARY NAMES mujoco)
  if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
    set(SPECVLA_HAVE_MUJOCO ON)
  elseif(SPECVLA_MUJOCO STREQUAL "ON")
    message(FATAL_ERROR "SPECVLA_MUJOCO=ON but MuJoCo was not found (install libmujoco-dev: scripts/setup.sh as root)")
  endif()
endif()
set(SPECVLA_HAVE_MUJOCO ${SPECVLA_HAVE_MUJOCO} PARENT_SCOPE)
if(SPECVLA_HAVE_MUJOCO)
  message(STATUS "MuJoCo backend: ON (${MUJOCO_LIBRARY})")
  target_sources(specvla_sw PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src/mujoco/mujoco_env.cpp")
  target_include_directories(specvla_sw SYSTEM PRIVATE "${MUJOCO_INCLUDE_DIR}")
  target_link_libraries(specvla_sw PUBLIC "${MUJOCO_LIBRARY}")
  target_compile_definitions(specvla_sw PUBLIC SPECVLA_HAVE_MUJOCO=1)
else()
  message(STATUS "MuJoCo backend: OFF (SPECVLA_MUJOCO=${SPECVLA_MUJOCO}; --env mujoco will report it)")
endif()

file(GLOB SPECVLA_SW_APPS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp")
foreach(_app IN LISTS SPECVLA_SW_APPS)
  get_filename_component(_name "${_app}" NAME_WE)
  add_executable(${_name} "${_app}")
  target_link_libraries(${_name} PRIVATE specvla_sw CLI11::CLI11)
endforeach()
