# Host-in-the-loop: twip-plant and twip-fw as two processes over UDP on 127.0.0.1, in lockstep
# and in real time.
if(TARGET twip-fw AND TARGET twip-plant AND TARGET twip-sim)
  twip_add_test(hil_lockstep_test LABEL hil SOURCES lockstep_hil_test.cpp TIMEOUT 600)
  target_compile_definitions(hil_lockstep_test PRIVATE
    TWIP_FW_BIN="$<TARGET_FILE:twip-fw>" TWIP_PLANT_BIN="$<TARGET_FILE:twip-plant>"
    TWIP_SIM_BIN="$<TARGET_FILE:twip-sim>")
  target_include_directories(hil_lockstep_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(hil_lockstep_test twip-fw twip-plant twip-sim)
  twip_add_test(hil_realtime_test LABEL hil SOURCES realtime_hil_test.cpp TIMEOUT 120)
  target_compile_definitions(hil_realtime_test PRIVATE
    TWIP_FW_BIN="$<TARGET_FILE:twip-fw>" TWIP_PLANT_BIN="$<TARGET_FILE:twip-plant>")
  target_include_directories(hil_realtime_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(hil_realtime_test twip-fw twip-plant)
  # candied (npm) decodes a lockstep log with twip.dbc; installs itself into build/<preset>/npm
  # and exits 77 (skipped) without node or a reachable npm registry.
  add_executable(hil_candied_test candied_hil_test.cpp)
  target_link_libraries(hil_candied_test PRIVATE doctest::doctest twip_firmware)
  twip_warnings(hil_candied_test)
  target_compile_definitions(hil_candied_test PRIVATE
    TWIP_FW_BIN="$<TARGET_FILE:twip-fw>" TWIP_PLANT_BIN="$<TARGET_FILE:twip-plant>"
    TWIP_NPM_DIR="${CMAKE_BINARY_DIR}/npm")
  target_include_directories(hil_candied_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(hil_candied_test twip-fw twip-plant)
  add_test(NAME hil_candied_test COMMAND hil_candied_test)
  set_tests_properties(hil_candied_test PROPERTIES LABELS "hil" TIMEOUT 600 SKIP_RETURN_CODE 77
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
if(TARGET twip-fw AND TARGET twip-plant AND TARGET twip-teleop)
  twip_add_test(hil_teleop_test LABEL hil SOURCES teleop_hil_test.cpp LIBS twip_platform_linux TIMEOUT 120)
  target_compile_definitions(hil_teleop_test PRIVATE
    TWIP_FW_BIN="$<TARGET_FILE:twip-fw>" TWIP_PLANT_BIN="$<TARGET_FILE:twip-plant>"
    TWIP_TELEOP_BIN="$<TARGET_FILE:twip-teleop>")
  target_include_directories(hil_teleop_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(hil_teleop_test twip-fw twip-plant twip-teleop)
endif()
# Scheduled bus faults against the in-process firmware (the lockstep plant's bus node).
twip_add_test(hil_bus_fault_test LABEL unit SOURCES bus_fault_test.cpp LIBS twip_sim TIMEOUT 300)
target_include_directories(hil_bus_fault_test PRIVATE ${PROJECT_SOURCE_DIR})
if(TARGET twip-fw AND TARGET twip-plant AND TARGET twip-sim)
  twip_add_test(hil_fault_lockstep_test LABEL hil SOURCES fault_lockstep_hil_test.cpp TIMEOUT 300)
  target_compile_definitions(hil_fault_lockstep_test PRIVATE
    TWIP_FW_BIN="$<TARGET_FILE:twip-fw>" TWIP_PLANT_BIN="$<TARGET_FILE:twip-plant>"
    TWIP_SIM_BIN="$<TARGET_FILE:twip-sim>")
  target_include_directories(hil_fault_lockstep_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(hil_fault_lockstep_test twip-fw twip-plant twip-sim)
endif()
if(TARGET twip-fw AND TARGET twip-plant AND TARGET twip-param)
  twip_add_test(hil_param_test LABEL hil SOURCES param_hil_test.cpp LIBS twip_platform_linux TIMEOUT 180)
  target_compile_definitions(hil_param_test PRIVATE
    TWIP_FW_BIN="$<TARGET_FILE:twip-fw>" TWIP_PLANT_BIN="$<TARGET_FILE:twip-plant>"
    TWIP_PARAM_BIN="$<TARGET_FILE:twip-param>")
  target_include_directories(hil_param_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(hil_param_test twip-fw twip-plant twip-param)
endif()
