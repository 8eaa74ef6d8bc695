twip_add_test(animate_tests LABEL integration SOURCES animate_test.cpp)
add_dependencies(animate_tests twip-sim)
target_include_directories(animate_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(animate_tests PRIVATE
  TWIP_SIM_EXE="$<TARGET_FILE:twip-sim>"
  TWIP_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios")
