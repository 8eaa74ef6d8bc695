# twip_scenario: scenario and robot files, their validation (terrain, sensor and fault
# parameters), the run-log format and the scenario -> firmware configuration: what twip-fw
# needs, without the simulator. twip_sim: the plant simulator, the in-process and bus runs,
# reports, sweeps. Each subfolder adds its sources with target_sources(twip_scenario|twip_sim ...).
add_library(twip_scenario STATIC)
target_include_directories(twip_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twip_scenario PUBLIC twip_firmware Eigen3::Eigen PkgConfig::TOMLPLUSPLUS)
twip_warnings(twip_scenario)
add_library(twip_sim STATIC)
target_include_directories(twip_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twip_sim PUBLIC twip_scenario)
twip_warnings(twip_sim)

foreach(part plant mujoco scenario report sil bus pil sweep)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
# twip-plant (plant_cli/) links platform/linux's CAN backends, defined after this folder.
add_subdirectory(plant_cli)
# Host tools, one folder each (e.g. tools/lqr_design).
file(GLOB twip_tool_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/tools/*)
foreach(d ${twip_tool_dirs})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
