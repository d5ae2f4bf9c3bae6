# Fuzz targets (docs/cpp_verification.md): the trace reader, the workload JSON parser and
# specvla_eval's config file / command line. Each fuzz_<name>.cpp defines
# LLVMFuzzerTestOneInput.
#
# Every build: fuzz_<name>_replay runs the seed corpus (fuzz/corpus/<name>) and
# every input that once crashed (fuzz/regress/<name>) through the target
# without libFuzzer (test fuzz_<name>_replay, labels quick;fuzz).
# Sanitizer build with Clang (SPECVLA_FUZZ, `make test-sanitize`): fuzz_<name>
# is a libFuzzer binary under ASan + UBSan; fuzz_<name>_short runs it briefly
# (label fuzz, default suite), fuzz_<name>_long for 10^6 executions (label long).
set(SPECVLA_FUZZ_SHORT_RUNS 4000 CACHE STRING "libFuzzer executions per target in the default suite")
set(SPECVLA_FUZZ_LONG_RUNS 1000000 CACHE STRING "libFuzzer executions per target in the long suite")
set(_fuzz_libs_trace specvla_sw)
set(_fuzz_libs_workload specvla_model)
set(_fuzz_libs_config specvla_sw)
set(_fuzz_area_trace sw)
set(_fuzz_area_workload model)
set(_fuzz_area_config sw)

foreach(_n trace workload config)
  set(_src "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${_n}.cpp")
  set(_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_n}")
  set(_regress "${CMAKE_CURRENT_SOURCE_DIR}/regress/${_n}")
  add_executable(fuzz_${_n}_replay "${_src}" "${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp")
  target_link_libraries(fuzz_${_n}_replay PRIVATE ${_fuzz_libs_${_n}})
  add_test(NAME fuzz_${_n}_replay COMMAND fuzz_${_n}_replay "${_seeds}" "${_regress}")
  set_tests_properties(fuzz_${_n}_replay PROPERTIES LABELS "quick;fuzz;${_fuzz_area_${_n}}" TIMEOUT 300)
  if(SPECVLA_SANITIZE)
    set_tests_properties(fuzz_${_n}_replay PROPERTIES ENVIRONMENT "${SPECVLA_SANITIZE_ENV}")
  endif()

  if(SPECVLA_FUZZ)
    add_executable(fuzz_${_n} "${_src}")
    target_compile_options(fuzz_${_n} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${_n} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${_n} PRIVATE ${_fuzz_libs_${_n}})
    # New corpus entries go to the build tree; crashes to fuzz-artifacts/ (copy
    # them to fuzz/regress/<name>/ and fix the bug: docs/cpp_verification.md).
    set(_work "${PROJECT_BINARY_DIR}/fuzz-corpus/${_n}")
    set(_art "${PROJECT_BINARY_DIR}/fuzz-artifacts/")
    file(MAKE_DIRECTORY "${_work}" "${_art}")
    set(_common -timeout=10 -rss_limit_mb=2048 -close_fd_mask=1 -print_final_stats=1
                -artifact_prefix=${_art}${_n}- "${_work}" "${_seeds}" "${_regress}")
    add_test(NAME fuzz_${_n}_short COMMAND fuzz_${_n} -seed=1 -runs=${SPECVLA_FUZZ_SHORT_RUNS} ${_common})
    set_tests_properties(fuzz_${_n}_short PROPERTIES LABELS "fuzz;${_fuzz_area_${_n}}" TIMEOUT 600
      ENVIRONMENT "${SPECVLA_SANITIZE_ENV}")
    add_test(NAME fuzz_${_n}_long COMMAND fuzz_${_n} -runs=${SPECVLA_FUZZ_LONG_RUNS} ${_common})
    set_tests_properties(fuzz_${_n}_long PROPERTIES LABELS "long;fuzz;${_fuzz_area_${_n}}" TIMEOUT 7200
      ENVIRONMENT "${SPECVLA_SANITIZE_ENV}")
  endif()
endforeach()

# Seed writer of the trace corpus (run once; its output is committed in fuzz/corpus/trace).
add_executable(fuzz_make_trace_seeds "${CMAKE_CURRENT_SOURCE_DIR}/make_trace_seeds.cpp")
target_link_libraries(fuzz_make_trace_seeds PRIVATE specvla_sw)
