# The MuJoCo plant (sim_host/mujoco/README.md), optional: without libmujoco (Debian
# libmujoco-dev) the seam still builds, the "mujoco" model is a one-line error and the
# MuJoCo tests report themselves skipped.
option(TWIP_WITH_MUJOCO "Build the MuJoCo plant when libmujoco is found" ON)
find_path(TWIP_MUJOCO_INCLUDE mujoco/mujoco.h)
find_library(TWIP_MUJOCO_LIB mujoco)
if(TWIP_WITH_MUJOCO AND TWIP_MUJOCO_INCLUDE AND TWIP_MUJOCO_LIB)
  set(TWIP_MUJOCO_ENABLED ON CACHE INTERNAL "the MuJoCo plant is built")
else()
  set(TWIP_MUJOCO_ENABLED OFF CACHE INTERNAL "the MuJoCo plant is built")
endif()
target_sources(twip_sim PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/sim_plant.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ground_grid.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mjcf_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/passive_release.cpp
)
if(TWIP_MUJOCO_ENABLED)
  message(STATUS "MuJoCo plant: ${TWIP_MUJOCO_LIB}")
  target_sources(twip_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_plant.cpp)
  target_include_directories(twip_sim SYSTEM PRIVATE ${TWIP_MUJOCO_INCLUDE})
  target_link_libraries(twip_sim PUBLIC ${TWIP_MUJOCO_LIB})
  target_compile_definitions(twip_sim PUBLIC TWIP_HAVE_MUJOCO=1)
else()
  message(STATUS "MuJoCo plant: off (libmujoco not found: install libmujoco-dev; or TWIP_WITH_MUJOCO=OFF); its tests will skip")
  target_compile_definitions(twip_sim PUBLIC TWIP_HAVE_MUJOCO=0)
endif()
