# hal/ is a leaf: nothing under it includes firmware/, sim_host/ or platform/ (issue 13).
add_test(NAME hal_includes_no_upper_layer
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/hal
                 -DFORBIDDEN=firmware,sim_host,platform
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(hal_includes_no_upper_layer PROPERTIES LABELS unit)

# The same check on a fixture folder that breaks the rule each way must flag each file, and
# leave alone the file whose only mentions are a comment and a look-alike module name.
add_test(NAME hal_includes_detects_violations
         COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/fixture
                 -DFORBIDDEN=firmware,sim_host,platform
                 "-DEXPECT=quoted_firmware.hpp,angled_sim_host.hpp,spaced_platform.cpp"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(hal_includes_detects_violations PROPERTIES LABELS unit)

# twip-fw is the firmware on Linux: it links the scenario library (scenario and robot files,
# the scenario -> firmware configuration) but not the simulator (issue 13).
if(TARGET twip-fw)
  set(twip_sim_symbols "twip::sim::TwipPlant,twip::sim::MujocoPlant,twip::sim::PlantBusNode,twip::sim::BusController,twip::sim::run_scenario")
  add_test(NAME twip_fw_links_no_simulator
           COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:twip-fw> -DNM=${CMAKE_NM} -DPATTERNS=${twip_sim_symbols}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_symbols.cmake)
  # The same check on twip-plant, which does link the simulator, must fail.
  add_test(NAME twip_fw_links_no_simulator_detects
           COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:twip-plant> -DNM=${CMAKE_NM} -DPATTERNS=${twip_sim_symbols}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_symbols.cmake)
  set_tests_properties(twip_fw_links_no_simulator twip_fw_links_no_simulator_detects PROPERTIES LABELS unit)
  set_tests_properties(twip_fw_links_no_simulator_detects PROPERTIES WILL_FAIL TRUE)
endif()
