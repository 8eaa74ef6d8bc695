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
