# The main job's report (scripts/report.py) and the Makefile's help.
add_test(NAME demo_report
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_report.sh" "$<TARGET_FILE:specvla_eval>"
          "$<TARGET_FILE:preproc_demo>" "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/test_report_scratch")
# SPECVLA_RUNS: the executables the script runs; preproc_demo links an RTL model,
# so the sanitizer tree (no RTL) leaves demo_report out of label sanitize.
set_tests_properties(demo_report PROPERTIES LABELS "quick;demo;sw" TIMEOUT 600
  SPECVLA_RUNS "specvla_eval;preproc_demo")
add_test(NAME make_help COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_make_help.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(make_help PROPERTIES LABELS "quick;demo" TIMEOUT 60)
