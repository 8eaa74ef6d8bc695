twip_add_test(scenario_tests LABEL unit
  SOURCES scenario_loader_test.cpp bad_scenario_test.cpp run_log_test.cpp summary_json_test.cpp
          operator_timeline_test.cpp robot_file_test.cpp
  LIBS twip_sim)
target_compile_definitions(scenario_tests PRIVATE TWIP_ROBOT_DIR="${PROJECT_SOURCE_DIR}/robots")
target_compile_definitions(scenario_tests PRIVATE TWIP_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
