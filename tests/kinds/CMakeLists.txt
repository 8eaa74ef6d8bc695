# The controller-kind table against every consumer (issue 13): the firmware, the scenario
# loader, twip-sim's and twip-fw's flags, sweeps, the study, the PIL configuration, the DBC
# and the README.
twip_add_test(controller_kinds_tests LABEL unit
  SOURCES controller_kinds_test.cpp ${PROJECT_SOURCE_DIR}/platform/linux/fw_args.cpp
  LIBS twip_sim_cli twip_pil_host twip_platform_linux)
target_include_directories(controller_kinds_tests PRIVATE ${PROJECT_SOURCE_DIR})
