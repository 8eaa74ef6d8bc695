twip_add_test(sweep_tests LABEL integration
  SOURCES sweep_spec_test.cpp sweep_case_test.cpp sweep_run_test.cpp
  LIBS twip_sim TIMEOUT 600)
twip_add_test(run_failure_tests LABEL integration
  SOURCES run_failure_test.cpp slope_health_test.cpp plant_robot_test.cpp
  LIBS twip_sim TIMEOUT 600)
target_compile_definitions(run_failure_tests PRIVATE TWIP_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
target_compile_definitions(sweep_tests PRIVATE TWIP_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
