# Benchmarks (Google Benchmark): built with TWIP_BUILD_BENCH, run by hand, never by ctest.
if(TWIP_BUILD_BENCH)
  add_executable(bench_plant bench_plant.cpp)
  target_link_libraries(bench_plant PRIVATE twip_sim benchmark::benchmark)
  twip_warnings(bench_plant)

  add_executable(bench_scenario_run bench_scenario_run.cpp)
  target_link_libraries(bench_scenario_run PRIVATE twip_sim benchmark::benchmark)
  twip_warnings(bench_scenario_run)

  add_executable(bench_control_loop bench_control_loop.cpp)
  target_link_libraries(bench_control_loop PRIVATE twip_firmware benchmark::benchmark)
  twip_warnings(bench_control_loop)
endif()
