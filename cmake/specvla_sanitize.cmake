# Sanitizer configuration (-DSPECVLA_SANITIZE=ON, `make test-sanitize`, build dir
# build-asan): AddressSanitizer + UndefinedBehaviorSanitizer on all project code,
# any finding aborts the test. Only the model and host-software tests are built
# (no Verilator models: specvla_verilate() defines empty placeholders, and every
# target that links one is left out of the build). With Clang the same tree also
# defines the libFuzzer binaries (fuzz/); the default build's fuzz tests build and
# run them in <build>/fuzz-asan.
#
# Label "sanitize": one ctest per test executable that needs no RTL (the whole
# GoogleTest binary under the sanitizers) plus the host-software CLI scripts.
option(SPECVLA_SANITIZE "ASan + UBSan build of the model and host-software tests (no RTL)" OFF)
set(SPECVLA_FUZZ OFF)
if(SPECVLA_SANITIZE)
  set(SPECVLA_NO_RTL ON)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(SPECVLA_FUZZ ON)  # fuzz/: the libFuzzer binaries (their own sources carry the coverage hooks)
  else()
    message(STATUS "SPECVLA_SANITIZE with ${CMAKE_CXX_COMPILER_ID}: no libFuzzer targets (configure with clang++-14 for them)")
  endif()
  # Sanitizer reports: stack traces, and a non-zero exit on any finding (leaks included).
  set(SPECVLA_SANITIZE_ENV
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# True if target `t` links (directly or transitively) a placeholder RTL model.
function(_specvla_needs_rtl t out)
  set(_todo ${t})
  set(_seen "")
  while(_todo)
    list(POP_FRONT _todo _x)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" _x "${_x}")
    if(NOT TARGET "${_x}" OR "${_x}" IN_LIST _seen)
      continue()
    endif()
    list(APPEND _seen "${_x}")
    get_target_property(_ph ${_x} SPECVLA_RTL_PLACEHOLDER)
    if(_ph)
      set(${out} ON PARENT_SCOPE)
      return()
    endif()
    get_target_property(_imp ${_x} IMPORTED)
    if(_imp)
      continue()
    endif()
    get_target_property(_l ${_x} LINK_LIBRARIES)
    get_target_property(_il ${_x} INTERFACE_LINK_LIBRARIES)
    foreach(_d IN LISTS _l _il)
      if(_d)
        list(APPEND _todo "${_d}")
      endif()
    endforeach()
  endwhile()
  set(${out} OFF PARENT_SCOPE)
endfunction()

# Called once after every target is defined (top-level CMakeLists.txt).
function(specvla_sanitize_targets targets)
  if(NOT SPECVLA_SANITIZE)
    return()
  endif()
  set(_n 0)
  foreach(_t IN LISTS targets)
    get_target_property(_type ${_t} TYPE)
    if(NOT _type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY)$")
      continue()
    endif()
    _specvla_needs_rtl(${_t} _rtl)
    if(_rtl)
      set_target_properties(${_t} PROPERTIES EXCLUDE_FROM_ALL ON)
      continue()
    endif()
    get_target_property(_dir ${_t} SOURCE_DIR)
    if(_type STREQUAL "EXECUTABLE" AND _t MATCHES "^test_" AND _dir STREQUAL "${PROJECT_SOURCE_DIR}/tests")
      add_test(NAME sanitize_${_t} COMMAND ${_t})
      set_tests_properties(sanitize_${_t} PROPERTIES LABELS "sanitize" TIMEOUT 1200
        ENVIRONMENT "${SPECVLA_SANITIZE_ENV}")
      math(EXPR _n "${_n} + 1")
    endif()
  endforeach()
  message(STATUS "SPECVLA_SANITIZE: ${_n} test executables under ASan + UBSan (label sanitize)")
endfunction()

# Called at the end of tests/CMakeLists.txt: the add_test() script tests of the
# model and host software (labels model or sw, neither rtl nor long) also run
# under the sanitizers, except those that run an executable linking an RTL
# model (test property SPECVLA_RUNS: the targets a script test runs; such a
# target is not built in this tree). GoogleTest cases registered one by one
# (names with a '.') are already covered by their executable's sanitize_ test.
function(specvla_sanitize_script_tests)
  if(NOT SPECVLA_SANITIZE)
    return()
  endif()
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_t IN LISTS _tests)
    if(_t MATCHES "\\.")
      continue()
    endif()
    get_test_property(${_t} LABELS _l)
    if(NOT _l)
      continue()
    endif()
    get_test_property(${_t} SPECVLA_RUNS _runs)
    if(NOT _runs)
      set(_runs "")
    endif()
    set(_rtl OFF)
    foreach(_r IN LISTS _runs)
      if(NOT TARGET "${_r}")
        message(FATAL_ERROR "test ${_t}: SPECVLA_RUNS names ${_r}, which is not a target")
      endif()
      _specvla_needs_rtl(${_r} _r_rtl)
      if(_r_rtl)
        set(_rtl ON)
      endif()
    endforeach()
    if(("model" IN_LIST _l OR "sw" IN_LIST _l) AND NOT "rtl" IN_LIST _l AND NOT "long" IN_LIST _l AND NOT _rtl)
      list(APPEND _l sanitize)
      set_tests_properties(${_t} PROPERTIES LABELS "${_l}" ENVIRONMENT "${SPECVLA_SANITIZE_ENV}")
    endif()
  endforeach()
endfunction()
