# The MuJoCo plant's ground and MJCF text build everywhere; the plant itself needs
# libmujoco: without it the suite is registered as a test that reports itself skipped.
twip_add_test(mujoco_ground_tests LABEL unit SOURCES ground_grid_test.cpp LIBS twip_sim)
if(TWIP_MUJOCO_ENABLED)
  twip_add_test(mujoco_plant_tests LABEL integration
    SOURCES mujoco_model_test.cpp mujoco_crosscheck_test.cpp mujoco_closed_loop_test.cpp mujoco_imu_test.cpp
    LIBS twip_sim)
  target_compile_definitions(mujoco_plant_tests PRIVATE TWIP_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
else()
  add_test(NAME mujoco_plant_tests COMMAND sh -c
    "echo 'SKIPPED: the MuJoCo plant is not in this build (libmujoco not found at configure time: apt-get install libmujoco-dev; or TWIP_WITH_MUJOCO=OFF)'; exit 77")
  set_tests_properties(mujoco_plant_tests PROPERTIES LABELS "integration" SKIP_RETURN_CODE 77)
endif()
