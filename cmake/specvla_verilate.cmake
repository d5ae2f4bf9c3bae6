# specvla_verilate(<target> TOP <module> SOURCES <files...> [PARAMS -GX=1 ...] [PREFIX V...])
# Verilates one RTL configuration into a static library target that harnesses link.
# FST tracing is always compiled in, so any failing test can dump a waveform.
function(specvla_verilate target)
  cmake_parse_arguments(A "" "TOP;PREFIX" "SOURCES;PARAMS" ${ARGN})
  if(NOT A_PREFIX)
    set(A_PREFIX "V${A_TOP}")
  endif()
  add_library(${target} STATIC)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  verilate(${target}
    SOURCES ${A_SOURCES}
    TOP_MODULE ${A_TOP}
    PREFIX ${A_PREFIX}
    INCLUDE_DIRS "${PROJECT_SOURCE_DIR}/rtl"
    TRACE_FST
    VERILATOR_ARGS -Wall -Wno-fatal --x-assign unique --x-initial unique -O3 ${A_PARAMS}
    OPT_FAST -O1)
  target_link_libraries(${target} PUBLIC Threads::Threads)
endfunction()
