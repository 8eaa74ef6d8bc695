# The firmware in the loop, in process: motor-driver bus conversions, the ControlLoop
# adapter and the scenario run loop (twip-sim; the HIL twip-plant reuses the conversions).
# The scenario -> firmware configuration (for_scenario) and the drivers' conversions it checks.
target_sources(twip_scenario PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/motor_drivers.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/firmware_configuration.cpp)
target_sources(twip_sim PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/firmware_in_the_loop.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario_run.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/run_failure_monitor.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/measured_run.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/parallel_runs.cpp
)
target_link_libraries(twip_scenario PUBLIC twip_lqr_design)  # robot files and for_scenario design the LQR for the firmware robot
