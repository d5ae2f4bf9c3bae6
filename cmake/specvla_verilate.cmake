# specvla_verilate(<target> TOP <module> SOURCES <files...> [PARAMS -GX=1 ...] [PREFIX V...] [PAPER_SIZE])
# Verilates one RTL configuration into a static library target that harnesses link.
# FST tracing is always compiled in, so any failing test can dump a waveform.
# The eval ("fast") files are compiled at -O2 (was -O1; the README performance
# table has the speed before and after, together with the RTL changes).
# PAPER_SIZE marks the paper's configurations: they get SPECVLA_VERILATOR_THREADS threads.
set(SPECVLA_VERILATOR_THREADS 1 CACHE STRING "Verilator --threads for the paper-size configurations (1 = single-threaded)")
# The coverage build (make coverage, its own build directory build-cov): every
# configuration Verilated with --coverage (line, toggle, user cover points) and
# +define+SPECVLA_COVER (the PRIM_COVER points of rtl/prim_assert.vh); the
# harnesses write the counts (tb/tb_common.hpp, SPECVLA_COVERAGE_DIR).
option(SPECVLA_COVERAGE "Verilate with --coverage and the cover points (make coverage)" OFF)
# -Wall without -Wno-fatal: any Verilator warning on a tested configuration fails
# the build (scripts/lint_rtl.sh checks the same configurations without building).
function(specvla_verilate target)
  cmake_parse_arguments(A "PAPER_SIZE" "TOP;PREFIX" "SOURCES;PARAMS" ${ARGN})
  set(_threads)
  if(A_PAPER_SIZE AND SPECVLA_VERILATOR_THREADS GREATER 1)
    set(_threads THREADS ${SPECVLA_VERILATOR_THREADS})
  endif()
  if(NOT A_PREFIX)
    set(A_PREFIX "V${A_TOP}")
  endif()
  if(SPECVLA_NO_RTL)
    # Sanitizer build (cmake/specvla_sanitize.cmake): no Verilator run; targets
    # that link this placeholder are left out of the build.
    add_library(${target} INTERFACE)
    set_target_properties(${target} PROPERTIES SPECVLA_RTL_PLACEHOLDER ON)
    return()
  endif()
  set(_cov)
  set(_cov_args)
  if(SPECVLA_COVERAGE)
    set(_cov COVERAGE)
    set(_cov_args +define+SPECVLA_COVER)
  endif()
  add_library(${target} STATIC)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  verilate(${target}
    SOURCES ${A_SOURCES}
    TOP_MODULE ${A_TOP}
    PREFIX ${A_PREFIX}
    INCLUDE_DIRS "${PROJECT_SOURCE_DIR}/rtl"
    TRACE_FST
    ${_cov}
    VERILATOR_ARGS -Wall --x-assign unique --x-initial unique -O3 ${A_PARAMS} ${_cov_args}
    OPT_FAST -O2
    ${_threads})
  target_link_libraries(${target} PUBLIC Threads::Threads)
  # Generated code: no project warning flags (cmake/specvla_warnings.cmake), and
  # its headers are system headers for the harnesses that include them.
  set_target_properties(${target} PROPERTIES SPECVLA_GENERATED ON)
  get_target_property(_inc ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set_property(TARGET ${target} APPEND PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${_inc})
endfunction()
