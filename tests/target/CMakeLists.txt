# The firmware core's doctest suites, cross-compiled and run under qemu-system-arm
# (netduinoplus2, the board's Cortex-M4F) as ctest label `target`: the host's test cases,
# unchanged, on the target's float pipeline. doctest runs without exceptions (a failed
# REQUIRE aborts, a HardFault ends the run) and prints over semihosting (newlib rdimon).
# Test images may use the heap (doctest's strings); the firmware images may not.
#
# Not built for the target, and why:
#   tests/control/lqr_design_test.cpp       the CARE design tool is host code (sim_host/tools, double)
#   tests/protocol/dbc_consistency_test.cpp parses firmware/protocol/twip.dbc from the build host's disk
#   tests/app/firmware_app_test.cpp         drives the app through the Linux loopback bus and sim_host's plant node
#   tests/plant, scenario, sensors, cli, closed_loop, platform_linux, stm32f4 (fake registers): host-only by design
if(TWIP_TARGET STREQUAL "host")
  return()
endif()

find_file(TWIP_DOCTEST_HEADER doctest/doctest.h PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
if(NOT TWIP_DOCTEST_HEADER OR NOT TWIP_QEMU_SYSTEM_ARM)
  message(STATUS "twip: target tests not registered (need doctest-dev and qemu-system-arm)")
  return()
endif()
# Only doctest's header on the cross include path, not the host's /usr/include.
configure_file(${TWIP_DOCTEST_HEADER} ${CMAKE_CURRENT_BINARY_DIR}/doctest_include/doctest/doctest.h COPYONLY)

set(tests_dir ${PROJECT_SOURCE_DIR}/tests)
add_test(NAME target_images_build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target twip_target_tests)
set_tests_properties(target_images_build PROPERTIES LABELS target FIXTURES_SETUP target_images
                     RESOURCE_LOCK twip_cross_build)
add_custom_target(twip_target_tests)

# twip_target_test(<name> SOURCES <test sources...> [LIBS <libs...>])
function(twip_target_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} target_main.cpp ${T_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf"
                        LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/target_test.ld)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/doctest_include)
  # _GNU_SOURCE: what g++ defines on Linux, so newlib's math.h declares M_PI as glibc's does.
  target_compile_definitions(${name} PRIVATE DOCTEST_CONFIG_NO_EXCEPTIONS_BUT_WITH_ALL_ASSERTS
                             DOCTEST_CONFIG_NO_POSIX_SIGNALS DOCTEST_CONFIG_NO_MULTITHREADING _GNU_SOURCE)
  # The host build holds the tests to the project's warnings; -Wno-psabi silences GCC's
  # note on an ABI change of 2017 that concerns only code linked across that change.
  target_compile_options(${name} PRIVATE -Wall -Wno-psabi)
  target_link_libraries(${name} PRIVATE twip_stm32f4_startup ${T_LIBS} twip_firmware)
  # -u _printf_float: newlib-nano leaves float formatting out unless asked, and doctest's
  # float messages then crash (a HardFault inside vfprintf).
  target_link_options(${name} PRIVATE --specs=rdimon.specs -u _printf_float -T${CMAKE_CURRENT_SOURCE_DIR}/target_test.ld
                      -L${PROJECT_SOURCE_DIR}/platform/stm32f4)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${TWIP_ARM_SIZE} $<TARGET_FILE:${name}> > $<TARGET_FILE_DIR:${name}>/${name}.size.txt
    VERBATIM)
  add_dependencies(twip_target_tests ${name})
  add_test(NAME ${name}
           COMMAND ${TWIP_QEMU_SYSTEM_ARM} -M netduinoplus2 -nodefaults -display none
                   -semihosting-config enable=on,target=native -kernel $<TARGET_FILE:${name}>)
  set_tests_properties(${name} PROPERTIES LABELS target TIMEOUT 300 FIXTURES_REQUIRED target_images
                       PASS_REGULAR_EXPRESSION "Status: SUCCESS"
                       FAIL_REGULAR_EXPRESSION "Status: FAILURE;HardFault")
endfunction()

# Split by module, each image well inside the netduinoplus2's 1 MiB of flash (the .size.txt
# next to each image; about 280 KiB of it is libstdc++'s iostreams under doctest).
twip_target_test(target_model_estimation_tests
  SOURCES ${tests_dir}/model/robot_params_test.cpp
          ${tests_dir}/estimation/attitude_estimator_test.cpp
          ${tests_dir}/estimation/equilibrium_point_estimator_test.cpp
          ${tests_dir}/estimation/rate_differentiator_test.cpp
          ${tests_dir}/estimation/slope_ekf_test.cpp
          ${tests_dir}/estimation/wheel_odometry_test.cpp
          ${tests_dir}/estimation/traction_hold_test.cpp
          ${tests_dir}/estimation/heading_estimator_test.cpp)
twip_target_test(target_control_tests
  SOURCES ${tests_dir}/control/twip_model_test.cpp
          ${tests_dir}/control/smc_test.cpp
          ${tests_dir}/control/lqr_test.cpp
          ${tests_dir}/control/reference_generator_test.cpp
          ${tests_dir}/control/torque_allocator_test.cpp
          ${tests_dir}/control/closed_loop_test.cpp
          ${tests_dir}/control/lqr_epe_test.cpp
          ${tests_dir}/control/wheel_disturbance_observer_test.cpp
          ${tests_dir}/control/yaw_rate_controller_test.cpp)
twip_target_test(target_loop_supervisor_tests
  SOURCES ${tests_dir}/loop/control_loop_test.cpp
          ${tests_dir}/supervisor/supervisor_test.cpp)
twip_target_test(target_protocol_tests
  SOURCES ${tests_dir}/protocol/odrive_cansimple_test.cpp
          ${tests_dir}/protocol/motor_mapping_test.cpp
          ${tests_dir}/protocol/project_frames_test.cpp
          ${tests_dir}/protocol/param_frames_test.cpp
          ${tests_dir}/protocol/slcan_codec_test.cpp
          ${tests_dir}/pil/slcan_line_reader_test.cpp
          ${tests_dir}/pil/slcan_can_bus_test.cpp)
# The parameter server (commit's whole-config check, the store's payload) on the target's floats.
twip_target_test(target_config_tests
  SOURCES ${tests_dir}/config/param_server_test.cpp)
