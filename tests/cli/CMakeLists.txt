twip_add_test(cli_tests LABEL integration SOURCES twip_sim_cli_test.cpp)
add_dependencies(cli_tests twip-sim)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_tests PRIVATE
  TWIP_SIM_EXE="$<TARGET_FILE:twip-sim>"
  TWIP_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios"
  TWIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
