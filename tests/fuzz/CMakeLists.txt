# libFuzzer targets, one file per decoder or loader (tests/fuzz/README.md). Built only by
# the fuzz preset (clang-14, TWIP_BUILD_FUZZ); the host preset's test glob skips this folder.
if(NOT TWIP_BUILD_FUZZ)
  return()
endif()

add_custom_target(twip_fuzzers)
set(twip_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(twip_fuzz_smoke_s 10 CACHE STRING "seconds each fuzz target runs under ctest (fuzz_run_<target>)")

# twip_add_fuzzer(<target> [SOURCES <extra sources>] [LIBS <libs>]): builds fuzz_<target>
# from <target>.cpp and registers two ctest tests: fuzz_replay_<target> runs every input
# of corpus/<target>/ and crashes/<target>/ once (regressions), fuzz_run_<target> fuzzes
# from the corpus for twip_fuzz_smoke_s seconds, writing nothing into the tree.
function(twip_add_fuzzer target)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  set(exe fuzz_${target})
  add_executable(${exe} ${target}.cpp ${F_SOURCES})
  target_link_libraries(${exe} PRIVATE ${F_LIBS})
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR} ${twip_fuzz_dir})
  target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  twip_warnings(${exe})
  add_dependencies(twip_fuzzers ${exe})
  add_test(NAME fuzz_replay_${target}
           COMMAND ${twip_fuzz_dir}/replay.sh $<TARGET_FILE:${exe}> ${twip_fuzz_dir}/corpus/${target}
                   ${twip_fuzz_dir}/crashes/${target})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/smoke/${target})
  add_test(NAME fuzz_run_${target}
           COMMAND ${CMAKE_COMMAND} -E env TWIP_FUZZ_WORK=${work}
                   ${twip_fuzz_dir}/smoke.sh $<TARGET_FILE:${exe}> ${twip_fuzz_dir}/corpus/${target} ${twip_fuzz_smoke_s})
  set_tests_properties(fuzz_replay_${target} fuzz_run_${target} PROPERTIES
                       LABELS fuzz TIMEOUT 300 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

set(linux ${PROJECT_SOURCE_DIR}/platform/linux)
set(plant_cli ${PROJECT_SOURCE_DIR}/sim_host/plant_cli)

twip_add_fuzzer(odrive_cansimple LIBS twip_firmware)
twip_add_fuzzer(cansimple_motors LIBS twip_firmware)
twip_add_fuzzer(imu_frames LIBS twip_firmware)
twip_add_fuzzer(sync_frame LIBS twip_firmware)
twip_add_fuzzer(drive_command LIBS twip_firmware)
twip_add_fuzzer(nmt_frame LIBS twip_firmware)
twip_add_fuzzer(trace_frames LIBS twip_firmware)
twip_add_fuzzer(telemetry_frames LIBS twip_firmware)
twip_add_fuzzer(param_frames LIBS twip_firmware)
twip_add_fuzzer(param_server LIBS twip_firmware)
twip_add_fuzzer(cannelloni LIBS twip_platform_linux)
twip_add_fuzzer(slcan LIBS twip_firmware)
twip_add_fuzzer(slcan_serial_bus LIBS twip_firmware)
twip_add_fuzzer(scenario_loader LIBS twip_sim)
twip_add_fuzzer(command_timeline LIBS twip_sim)
twip_add_fuzzer(robot_file LIBS twip_sim)
twip_add_fuzzer(cli_args LIBS twip_sim_cli)
twip_add_fuzzer(fw_args SOURCES ${linux}/fw_args.cpp LIBS twip_platform_linux twip_sim)
twip_add_fuzzer(plant_args SOURCES ${plant_cli}/plant_args.cpp LIBS twip_platform_linux twip_sim)

# The seed generator: valid frames of every decoder (make_seeds.cpp; tests/fuzz/README.md).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE twip_platform_linux)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR} ${twip_fuzz_dir})
twip_warnings(fuzz_make_seeds)
add_dependencies(twip_fuzzers fuzz_make_seeds)
