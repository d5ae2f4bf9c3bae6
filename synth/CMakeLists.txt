# Synthesis flow (docs/synth.md). Targets:
#   synth          the paper's table: synth/run_synth.sh into <build>/synth
#   synth_small    small configurations only (quick look, hierarchical scaling check)
#   synth_selftest the flow's own test blocks (synth/tests/rtl)
# LIBERTY (cache variable, or environment variable at build time) selects the
# cell library; default: the shipped synth/lib/specvla_generic45.lib.
set(LIBERTY "" CACHE FILEPATH "Liberty file for the synthesis flow (empty: synth/lib/specvla_generic45.lib)")
set(SPECVLA_SYNTH_PY /usr/bin/python3)
if(LIBERTY)
  set(_synth_env env LIBERTY=${LIBERTY})
else()
  set(_synth_env "")
endif()
add_custom_target(synth
  COMMAND ${_synth_env} bash ${CMAKE_CURRENT_SOURCE_DIR}/run_synth.sh ${PROJECT_BINARY_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  USES_TERMINAL
  COMMENT "Synthesis flow: area / power / timing table")
foreach(_cfg small selftest)
  add_custom_target(synth_${_cfg}
    COMMAND ${_synth_env} ${SPECVLA_SYNTH_PY} ${CMAKE_CURRENT_SOURCE_DIR}/flow.py
            --config ${CMAKE_CURRENT_SOURCE_DIR}/config/${_cfg}.json
            --out ${PROJECT_BINARY_DIR}/synth/${_cfg}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    USES_TERMINAL
    COMMENT "Synthesis flow: ${_cfg} configuration")
endforeach()
