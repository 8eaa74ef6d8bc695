# twip_platform_linux: host-only CAN backends behind hal::CanBus (SocketCAN, cannelloni UDP,
# in-process loopback), the --bus URL factory and the candump -L logger. Host code: the
# standard library and exceptions are allowed here, unlike firmware/.
add_library(twip_platform_linux STATIC
  async_file_sink.cpp
  can_bus_url.cpp
  candump_log.cpp
  cannelloni_codec.cpp
  file_flash_sectors.cpp
  loopback_can_bus.cpp
  socketcan_can_bus.cpp
  socketcan_error_frame.cpp
  slcan_serial_bus.cpp
  udp_can_bus.cpp)
target_include_directories(twip_platform_linux PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(twip_platform_linux PUBLIC twip_hal twip_firmware Threads::Threads)
twip_warnings(twip_platform_linux)

# The real-time tick and its statistics (twip-fw, twip-plant's free-running mode).
add_library(twip_platform_linux_rt STATIC rt_clock.cpp timing_stats.cpp)
target_link_libraries(twip_platform_linux_rt PUBLIC twip_hal)
target_include_directories(twip_platform_linux_rt PUBLIC ${PROJECT_SOURCE_DIR})
twip_warnings(twip_platform_linux_rt)

# twip-fw: the firmware app as a Linux process (lockstep or real time).
add_executable(twip-fw twip_fw_main.cpp fw_args.cpp fw_log.cpp)
target_link_libraries(twip-fw PRIVATE twip_platform_linux twip_platform_linux_rt twip_scenario)  # not the simulator
twip_warnings(twip-fw)
add_subdirectory(teleop)
add_subdirectory(param)
