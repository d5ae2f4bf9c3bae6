# Synthesis flow tests (tests/test_synth_flow.py, docs/synth.md "Tests").
# synth_run_flow is the fixture: it runs the flow on the self-test and small
# configurations; the other quick checks read its results.
set(_synth_work ${PROJECT_BINARY_DIR}/synth-test)
set(_synth_py /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/test_synth_flow.py)
# The simulated-activity power (synth/power_sim.py) takes its streams from this tool.
set(_synth_env "SPECVLA_STREAM_TOOL=$<TARGET_FILE:specvla_icarus_vectors>")
add_test(NAME synth_run_flow COMMAND ${_synth_py} run_flow ${_synth_work})
# Timeouts: about 1.5x the wall times measured fresh on the shared 2-core machine at load
# average 14 (2026-12-15: synth_run_flow 958 s, synth_gls_real 439 s, synth_sky130 474 s,
# the other fixture checks <= 11 s), i.e. about 10x an unloaded CI run; they catch a hang.
set_tests_properties(synth_run_flow PROPERTIES LABELS "quick;synth" FIXTURES_SETUP synth_results TIMEOUT 1500
                     ENVIRONMENT "${_synth_env}")
foreach(_c hand_count gls_tiny gls_real liberty_sync report scaling power_sim)
  add_test(NAME synth_${_c} COMMAND ${_synth_py} ${_c} ${_synth_work})
  set_tests_properties(synth_${_c} PROPERTIES LABELS "quick;synth" FIXTURES_REQUIRED synth_results TIMEOUT 120)
endforeach()
set_tests_properties(synth_gls_real PROPERTIES TIMEOUT 700)
# The same equivalence with more seeds and cycles (5 x 2000; quick: 2 x 300).
add_test(NAME synth_gls_real_long COMMAND ${_synth_py} gls_real_long ${_synth_work})
set_tests_properties(synth_gls_real_long PROPERTIES LABELS "long;synth" FIXTURES_REQUIRED synth_results TIMEOUT 3600)
add_test(NAME synth_reuse COMMAND ${_synth_py} reuse ${PROJECT_BINARY_DIR}/synth-test-reuse)
set_tests_properties(synth_reuse PROPERTIES LABELS "quick;synth" TIMEOUT 120)
# OpenSTA 2.0's report_power crash on cells with a constant input, and the cleanup before STA.
add_test(NAME synth_const_simplify COMMAND ${_synth_py} const_simplify ${PROJECT_BINARY_DIR}/synth-test-const)
set_tests_properties(synth_const_simplify PROPERTIES LABELS "quick;synth" TIMEOUT 60)
add_test(NAME synth_models COMMAND ${_synth_py} models ${_synth_work})
set_tests_properties(synth_models PROPERTIES LABELS "quick;synth" TIMEOUT 60)
add_test(NAME synth_full_table COMMAND ${_synth_py} full ${PROJECT_BINARY_DIR}/synth-long)
set_tests_properties(synth_full_table PROPERTIES ENVIRONMENT "${_synth_env}")
set_tests_properties(synth_full_table PROPERTIES LABELS "long;synth" TIMEOUT 7200)
add_test(NAME synth_liberty_reader COMMAND ${_synth_py} liberty_reader ${PROJECT_BINARY_DIR}/synth-test-lib)
set_tests_properties(synth_liberty_reader PROPERTIES LABELS "quick;synth" TIMEOUT 120)
# Real libraries: sky130 from ../shared beside the source tree (skipped if absent),
# osu018 from scripts/setup.sh osu018 (skipped if not fetched).
foreach(_lib sky130 osu018)
  add_test(NAME synth_${_lib} COMMAND ${_synth_py} ${_lib} ${PROJECT_BINARY_DIR}/synth-test-${_lib})
  set_tests_properties(synth_${_lib} PROPERTIES LABELS "quick;synth" SKIP_RETURN_CODE 77 TIMEOUT 1200
                       ENVIRONMENT "${_synth_env}")
endforeach()
# CACTI 7 (third_party/cacti): built only when needed, by this fixture (not by the default build).
add_test(NAME synth_cacti_build COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target cacti specvla_buffer_access)
set_tests_properties(synth_cacti_build PROPERTIES LABELS "quick;synth" TIMEOUT 900 FIXTURES_SETUP synth_cacti_bin)
add_test(NAME synth_cacti COMMAND ${_synth_py} cacti ${PROJECT_BINARY_DIR}/synth-test-cacti)
set_tests_properties(synth_cacti PROPERTIES LABELS "quick;synth" TIMEOUT 300 FIXTURES_REQUIRED synth_cacti_bin
                     ENVIRONMENT "SPECVLA_CACTI=${PROJECT_BINARY_DIR}/bin/cacti")
# A library in several liberty files: ASAP7 from ../shared beside the source tree (skipped if absent).
add_test(NAME synth_asap7 COMMAND ${_synth_py} asap7 ${PROJECT_BINARY_DIR}/synth-test-asap7)
set_tests_properties(synth_asap7 PROPERTIES LABELS "quick;synth" SKIP_RETURN_CODE 77 TIMEOUT 900)
add_test(NAME synth_range COMMAND ${_synth_py} range ${PROJECT_BINARY_DIR}/synth-test-range)
add_test(NAME synth_energy COMMAND ${_synth_py} energy ${PROJECT_BINARY_DIR}/synth-test-energy)
set_tests_properties(synth_energy PROPERTIES LABELS "quick;synth" TIMEOUT 60)
set_tests_properties(synth_range PROPERTIES LABELS "quick;synth" TIMEOUT 60)
