# The plant's side of the CAN bus (emulated ODrive drivers, IMU, lockstep SYNC) and the
# lockstep run that twip-plant drives; transport-agnostic (any hal::CanBus).
target_sources(twip_scenario PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bus_faults.cpp)  # [[fault]] entries
target_sources(twip_sim PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/bus_controller.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/in_process_bus.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plant_bus_node.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/timeline_player.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bus_run.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fault_campaign.cpp)
