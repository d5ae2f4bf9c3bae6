add_test(NAME rtl_lint_three_tools COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/lint_rtl.sh")
set_tests_properties(rtl_lint_three_tools PROPERTIES LABELS "quick;lint")
