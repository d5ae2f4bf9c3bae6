# Golden model: every .cpp in model/src is part of the library.
file(GLOB SPECVLA_MODEL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(specvla_model STATIC ${SPECVLA_MODEL_SOURCES})
target_include_directories(specvla_model PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}/include" "${SPECVLA_GEN_DIR}")
target_link_libraries(specvla_model PUBLIC Eigen3::Eigen fmt::fmt)
