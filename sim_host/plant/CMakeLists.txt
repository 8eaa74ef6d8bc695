# Terrain and its validation belong to the scenario; the dynamics to the simulator.
target_sources(twip_scenario PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/terrain.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contact_path.cpp
)
target_sources(twip_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/twip_plant.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sensors/CMakeLists.txt)
  add_subdirectory(sensors)
endif()
