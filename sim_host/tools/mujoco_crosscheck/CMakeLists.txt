# mujoco_crosscheck: the passive cross-check of the MuJoCo plant against the planar plant
# (sim_host/mujoco/README.md). Built only with MuJoCo.
if(TWIP_MUJOCO_INCLUDE AND TWIP_MUJOCO_LIB)
  add_executable(mujoco_crosscheck main.cpp)
  target_link_libraries(mujoco_crosscheck PRIVATE twip_sim)
  twip_warnings(mujoco_crosscheck)
endif()
