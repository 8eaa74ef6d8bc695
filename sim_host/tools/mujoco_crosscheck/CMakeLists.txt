# mujoco_crosscheck: the passive cross-check of the MuJoCo plant against the planar plant
# (sim_host/mujoco/README.md). Built only with MuJoCo.
if(TWIP_MUJOCO_ENABLED)
  add_executable(mujoco_crosscheck main.cpp)
  target_link_libraries(mujoco_crosscheck PRIVATE twip_sim)
  target_compile_definitions(mujoco_crosscheck PRIVATE TWIP_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
  twip_warnings(mujoco_crosscheck)
endif()
