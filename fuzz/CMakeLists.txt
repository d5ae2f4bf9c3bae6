# Fuzz targets (docs/cpp_verification.md "Fuzzing"): the trace reader, the workload JSON
# parser and specvla_eval's config file / command line. Each fuzz_<name>.cpp defines
# LLVMFuzzerTestOneInput.
#
# Every build: fuzz_<name>_replay runs the seed corpus (fuzz/corpus/<name>) and every
# input that once crashed (fuzz/regress/<name>) through the target without libFuzzer
# (test fuzz_<name>_replay, labels quick;fuzz; under ASan + UBSan in the sanitizer build).
#
# libFuzzer binaries need Clang. The default (GCC) build gets them from a second,
# Clang build tree inside its own: test fuzz_build (fuzz/fuzz_build.sh) configures
# <build>/fuzz-asan with clang++-14 and -DSPECVLA_SANITIZE=ON and builds only the three
# fuzz_<name> binaries (ASan + UBSan + libFuzzer; the sources they need, not the whole
# libraries); fuzz_<name>_short runs each briefly (default suite) and fuzz_<name>_long
# for 10^6 executions (label long). Both require fuzz_build (CTest fixture).
# Executions per run. Short (default suite, about 10 s each on one core under ASan): the
# config target is ~7x slower per input (CLI11 builds specvla_eval's 35 options per call).
set(SPECVLA_FUZZ_SHORT_RUNS_trace 10000)
set(SPECVLA_FUZZ_SHORT_RUNS_workload 10000)
set(SPECVLA_FUZZ_SHORT_RUNS_config 1500)
set(SPECVLA_FUZZ_LONG_RUNS 1000000 CACHE STRING "libFuzzer executions per target in the long suite")
set(_fuzz_libs_trace specvla_sw)
set(_fuzz_libs_workload specvla_model)
set(_fuzz_libs_config specvla_sw)
set(_fuzz_area_trace sw)
set(_fuzz_area_workload model)
set(_fuzz_area_config sw)

foreach(_n trace workload config)
  set(_src "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${_n}.cpp")
  add_executable(fuzz_${_n}_replay "${_src}" "${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp")
  target_link_libraries(fuzz_${_n}_replay PRIVATE ${_fuzz_libs_${_n}})
  add_test(NAME fuzz_${_n}_replay COMMAND fuzz_${_n}_replay
    "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_n}" "${CMAKE_CURRENT_SOURCE_DIR}/regress/${_n}")
  set_tests_properties(fuzz_${_n}_replay PROPERTIES LABELS "quick;fuzz;${_fuzz_area_${_n}}" TIMEOUT 300)
  if(SPECVLA_SANITIZE)
    set_tests_properties(fuzz_${_n}_replay PROPERTIES ENVIRONMENT "${SPECVLA_SANITIZE_ENV}")
  endif()
endforeach()

# Seed writer of the trace corpus (run once; its output is committed in fuzz/corpus/trace).
add_executable(fuzz_make_trace_seeds "${CMAKE_CURRENT_SOURCE_DIR}/make_trace_seeds.cpp")
target_link_libraries(fuzz_make_trace_seeds PRIVATE specvla_sw)

if(SPECVLA_FUZZ)
  # The Clang sanitizer tree: the libFuzzer binaries. specvla_fuzz_code holds the sources
  # the three targets reach, compiled with coverage instrumentation: every model source
  # (the same glob as specvla_model, so a new model file cannot be missed: 0c439e4 fixed
  # a link failure of exactly that kind) and the 9 of sw/'s 18 that the targets reach
  # (found with nm on the libraries; a new dependency shows up as an undefined reference
  # at link time), so the default suite builds 17 files, not all 26 of model/ and sw/.
  file(GLOB _fuzz_model_src CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/model/src/*.cpp")
  set(_s "${PROJECT_SOURCE_DIR}/sw/src")
  # Built only on request (fuzz/fuzz_build.sh names the targets), not by `make sanitize-build`.
  add_library(specvla_fuzz_code STATIC EXCLUDE_FROM_ALL ${_fuzz_model_src}
    ${_s}/trace.cpp ${_s}/config.cpp ${_s}/cli.cpp ${_s}/controller.cpp ${_s}/dataflow.cpp
    ${_s}/env.cpp ${_s}/features.cpp ${_s}/gpu_model.cpp ${_s}/tasks.cpp)
  target_include_directories(specvla_fuzz_code PUBLIC
    "${PROJECT_SOURCE_DIR}/model/include" "${PROJECT_SOURCE_DIR}/sw/include" "${SPECVLA_GEN_DIR}")
  target_compile_definitions(specvla_fuzz_code PRIVATE SPECVLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(specvla_fuzz_code PUBLIC -fsanitize=fuzzer-no-link)
  target_link_libraries(specvla_fuzz_code PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
                        PRIVATE CLI11::CLI11)
  foreach(_n trace workload config)
    add_executable(fuzz_${_n} EXCLUDE_FROM_ALL "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${_n}.cpp")
    target_link_options(fuzz_${_n} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${_n} PRIVATE specvla_fuzz_code)
  endforeach()
elseif(NOT SPECVLA_SANITIZE)
  # The default build: short and long libFuzzer runs through the Clang tree.
  find_program(SPECVLA_FUZZ_CXX NAMES clang++-14 DOC "Clang for the libFuzzer targets (fuzz/)")
  if(NOT SPECVLA_FUZZ_CXX)
    message(STATUS "libFuzzer runs: OFF (clang++-14 not found: Debian clang-14 and libclang-rt-14-dev, scripts/setup.sh)")
    return()
  endif()
  set(_fb "${PROJECT_BINARY_DIR}/fuzz-asan")
  add_test(NAME fuzz_build COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_build.sh"
    "${PROJECT_SOURCE_DIR}" "${_fb}" "${SPECVLA_FUZZ_CXX}")
  set_tests_properties(fuzz_build PROPERTIES LABELS "quick;fuzz" TIMEOUT 1800 FIXTURES_SETUP specvla_fuzz_bin)
  # New corpus entries go to <build>/fuzz-corpus/<name>; a crash, leak or hang is written
  # to <build>/fuzz-artifacts/<name>-crash-<sha1> (copy it to fuzz/regress/<name>/ and fix
  # the bug: docs/cpp_verification.md).
  set(_art "${PROJECT_BINARY_DIR}/fuzz-artifacts/")
  # Leaks are findings. Allocation stacks of 2 frames and a 16 MB free-memory quarantine make
  # the config target 2.5x faster (CLI11 allocates a lot per call); a finding's input is saved,
  # and replaying it (fuzz_<name>_replay, or the binary on the file) gives the full report.
  set(_fuzz_asan "detect_leaks=1:malloc_context_size=2:quarantine_size_mb=16")
  foreach(_n trace workload config)
    set(_work "${PROJECT_BINARY_DIR}/fuzz-corpus/${_n}")
    file(MAKE_DIRECTORY "${_work}" "${_art}")
    set(_common -timeout=10 -rss_limit_mb=2048 -close_fd_mask=1 -print_final_stats=1
                -artifact_prefix=${_art}${_n}- "${_work}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_n}"
                "${CMAKE_CURRENT_SOURCE_DIR}/regress/${_n}")
    foreach(_kind short long)
      if(_kind STREQUAL "short")
        set(_seed -seed=1)  # the default suite is reproducible
        set(_runs ${SPECVLA_FUZZ_SHORT_RUNS_${_n}})
        set(_labels "quick;fuzz;${_fuzz_area_${_n}}")
      else()
        set(_seed "")       # a new random seed each time (printed as "INFO: Seed:")
        set(_runs ${SPECVLA_FUZZ_LONG_RUNS})
        set(_labels "long;fuzz;${_fuzz_area_${_n}}")
      endif()
      add_test(NAME fuzz_${_n}_${_kind} COMMAND "${_fb}/bin/fuzz_${_n}" ${_seed} -runs=${_runs} ${_common})
      set_tests_properties(fuzz_${_n}_${_kind} PROPERTIES LABELS "${_labels}" TIMEOUT 14400
        FIXTURES_REQUIRED specvla_fuzz_bin
        ENVIRONMENT "ASAN_OPTIONS=${_fuzz_asan};UBSAN_OPTIONS=print_stacktrace=1")
    endforeach()
  endforeach()
endif()
