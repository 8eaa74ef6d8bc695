# twip-sim: the simulator's command line (built as <build>/sim_host/cli/twip-sim). Everything
# but main() is the library twip_sim_cli, so tests/study can run a study in process.
find_package(Threads REQUIRED)
add_library(twip_sim_cli STATIC
  cli_args.cpp
  study.cpp
  study_report.cpp
  plant_demo.cpp
  sweep_command.cpp
  fault_campaign_command.cpp
)
target_link_libraries(twip_sim_cli PUBLIC twip_sim Threads::Threads)
target_compile_definitions(twip_sim_cli PUBLIC
  TWIP_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim_host/scenarios"
  TWIP_PLOTS_SCRIPT="${PROJECT_SOURCE_DIR}/sim_host/report/plots.py"
  TWIP_ANIMATE_SCRIPT="${PROJECT_SOURCE_DIR}/sim_host/report/animate.py"
  TWIP_SWEEP_PLOTS_SCRIPT="${PROJECT_SOURCE_DIR}/sim_host/report/sweep_plots.py")
twip_warnings(twip_sim_cli)

add_executable(twip-sim main.cpp)
target_link_libraries(twip-sim PRIVATE twip_sim_cli)
set_target_properties(twip-sim PROPERTIES TWIP_LTO ON)  # link-time optimised (top CMakeLists.txt)
twip_warnings(twip-sim)
