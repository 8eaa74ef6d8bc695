set(twip_linux_libs twip_platform_linux)
twip_add_test(platform_linux_cannelloni_test LABEL unit SOURCES cannelloni_codec_test.cpp LIBS ${twip_linux_libs})
twip_add_test(platform_linux_url_test LABEL unit SOURCES can_bus_url_test.cpp LIBS ${twip_linux_libs})
twip_add_test(platform_linux_loopback_test LABEL unit SOURCES loopback_can_bus_test.cpp LIBS ${twip_linux_libs})
twip_add_test(platform_linux_candump_test LABEL unit SOURCES candump_log_test.cpp LIBS ${twip_linux_libs})
twip_add_test(platform_linux_socketcan_error_test LABEL unit SOURCES socketcan_error_frame_test.cpp
              LIBS ${twip_linux_libs})
twip_add_test(platform_linux_udp_test LABEL integration SOURCES udp_can_bus_test.cpp LIBS ${twip_linux_libs}
              TIMEOUT 60)

# SocketCAN needs AF_CAN and a (v)can interface: the test exits 77 (skipped) without them.
add_executable(platform_linux_socketcan_test socketcan_test.cpp)
target_link_libraries(platform_linux_socketcan_test PRIVATE doctest::doctest ${twip_linux_libs})
twip_warnings(platform_linux_socketcan_test)
add_test(NAME platform_linux_socketcan_test COMMAND platform_linux_socketcan_test)
set_tests_properties(platform_linux_socketcan_test PROPERTIES LABELS "unit" TIMEOUT 60 SKIP_RETURN_CODE 77
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
twip_add_test(platform_linux_rt_ticker_test LABEL unit SOURCES rt_ticker_test.cpp LIBS twip_platform_linux_rt)
twip_add_test(platform_linux_async_sink_test LABEL unit SOURCES async_file_sink_test.cpp LIBS ${twip_linux_libs})
target_include_directories(platform_linux_async_sink_test PRIVATE ${PROJECT_SOURCE_DIR})

# can-utils' log2asc / log2long convert a lockstep candump log: exits 77 (skipped) without them.
add_executable(platform_linux_can_utils_test can_utils_test.cpp)
target_link_libraries(platform_linux_can_utils_test PRIVATE doctest::doctest ${twip_linux_libs})
twip_warnings(platform_linux_can_utils_test)
add_test(NAME platform_linux_can_utils_test COMMAND platform_linux_can_utils_test)
set_tests_properties(platform_linux_can_utils_test PROPERTIES LABELS "unit" TIMEOUT 60 SKIP_RETURN_CODE 77
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
twip_add_test(platform_linux_slcan_serial_test LABEL unit SOURCES slcan_serial_bus_test.cpp LIBS ${twip_linux_libs})
twip_add_test(platform_linux_file_flags_test LABEL unit
              SOURCES file_flags_test.cpp ${PROJECT_SOURCE_DIR}/platform/linux/fw_args.cpp
                      ${PROJECT_SOURCE_DIR}/sim_host/plant_cli/plant_args.cpp
              LIBS ${twip_linux_libs} twip_sim)
target_include_directories(platform_linux_file_flags_test PRIVATE ${PROJECT_SOURCE_DIR})
twip_add_test(platform_linux_file_flash_test LABEL unit SOURCES file_flash_sectors_test.cpp LIBS ${twip_linux_libs})
# A loop rate the configuration cannot be held at is one line naming the field (333 Hz: the
# slope EKF's 20 ms window is not a whole number of ticks).
add_test(NAME twip_fw_rejects_rate COMMAND twip-fw --rate 333 --bus loop:)
set_tests_properties(twip_fw_rejects_rate PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "^twip-fw: firmware configuration rejected at --rate 333 Hz: loop\\.slope\\.window_s\n$")
