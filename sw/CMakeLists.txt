# Host software. Every sw/src/*.cpp is part of the library specvla_sw; every
# sw/apps/<name>.cpp becomes the executable <name> (in build/bin), linked with it.
file(GLOB SPECVLA_SW_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(specvla_sw STATIC ${SPECVLA_SW_SOURCES})
target_include_directories(specvla_sw PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(specvla_sw PUBLIC specvla_model Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(specvla_sw PRIVATE -Wall -Wextra)

file(GLOB SPECVLA_SW_APPS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp")
foreach(_app IN LISTS SPECVLA_SW_APPS)
  get_filename_component(_name "${_app}" NAME_WE)
  add_executable(${_name} "${_app}")
  target_link_libraries(${_name} PRIVATE specvla_sw CLI11::CLI11)
endforeach()
