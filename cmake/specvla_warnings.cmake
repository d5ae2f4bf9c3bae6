# Warnings fail the build on all project code (DEVELOPERS.md: "warnings fail the
# build"). specvla_warnings carries the flags; specvla_apply_warnings() links it
# into every executable and library defined under the source tree, so a target a
# fragment adds later is covered without remembering to opt in. Verilator's
# generated C++ is not project code: specvla_verilate() marks its libraries with
# SPECVLA_GENERATED (skipped here) and exports their include directories as
# SYSTEM, so warnings inside Verilator headers do not fail harness builds either.
add_library(specvla_warnings INTERFACE)
target_compile_options(specvla_warnings INTERFACE -Wall -Wextra -Werror)

# Every target defined in `dir` and below.
function(specvla_project_targets dir out)
  get_property(_t DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(_subs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(_s IN LISTS _subs)
    specvla_project_targets("${_s}" _st)
    list(APPEND _t ${_st})
  endforeach()
  set(${out} ${_t} PARENT_SCOPE)
endfunction()

# Call once, at the end of the top-level CMakeLists.txt, with specvla_project_targets().
function(specvla_apply_warnings targets)
  foreach(_t IN LISTS targets)
    get_target_property(_type ${_t} TYPE)
    if(NOT _type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      continue()
    endif()
    get_target_property(_gen ${_t} SPECVLA_GENERATED)
    if(_gen)
      continue()
    endif()
    target_link_libraries(${_t} PRIVATE specvla_warnings)
  endforeach()
endfunction()
