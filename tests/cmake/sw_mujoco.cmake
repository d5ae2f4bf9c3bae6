# MuJoCo environment backend (issue 13 item 5): tests/test_mujoco_env.cpp runs in
# every build (without MuJoCo it checks the clear error), labels sw and mujoco.
add_executable(test_mujoco_env ${CMAKE_CURRENT_SOURCE_DIR}/test_mujoco_env.cpp)
target_link_libraries(test_mujoco_env PRIVATE specvla_sw specvla_tb_seeds GTest::gtest_main)
specvla_gtest(test_mujoco_env LABELS quick sw mujoco TIMEOUT 300)

# specvla_eval --env: errors, and a short MuJoCo run where it is compiled in.
if(TARGET specvla_eval)
  if(SPECVLA_HAVE_MUJOCO)
    set(_have 1)
  else()
    set(_have 0)
  endif()
  add_test(NAME sw_cli_env_mujoco
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_cli_mujoco.sh" "$<TARGET_FILE:specvla_eval>" ${_have})
  set_tests_properties(sw_cli_env_mujoco PROPERTIES LABELS "quick;sw;mujoco;cli" TIMEOUT 300)
endif()
