# The STM32F407 board port: startup + linker script, register-level drivers, the image.
include(${CMAKE_CURRENT_SOURCE_DIR}/TwipImage.cmake)

# Reset handler and vector table; an object library so the table is never left in an archive.
add_library(twip_stm32f4_startup OBJECT startup.cpp)
target_link_libraries(twip_stm32f4_startup PUBLIC twip_hal)
twip_warnings(twip_stm32f4_startup)
twip_firmware_flags(twip_stm32f4_startup)

add_library(twip_stm32f4_drivers STATIC
  board.cpp bmi088.cpp bmi088_imu.cpp bxcan.cpp can_bit_timing.cpp can_bus_off_recovery.cpp
  can_filter_banks.cpp clock_tree.cpp control_timer.cpp internal_flash.cpp iwdg.cpp spi.cpp
  usart.cpp)
target_link_libraries(twip_stm32f4_drivers PUBLIC twip_firmware twip_hal)
twip_warnings(twip_stm32f4_drivers)
twip_firmware_flags(twip_stm32f4_drivers)

twip_firmware_image(twip-fw-stm32f4
  LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/stm32f407.ld
  SOURCES main.cpp
  LIBS twip_stm32f4_startup twip_stm32f4_drivers twip_firmware
  # Board reads its IMU through hal::Imu (board.hpp); the parameter store writes through
  # hal::FlashSectors (WatchdogStretchedFlash over InternalFlash), which starts hal::Watchdog (Iwdg).
  INDIRECT_CALLEES Bmi088Imu::read WatchdogStretchedFlash InternalFlash Iwdg::)

# `cmake --build --preset stm32f4 --target flash`: program over an ST-Link with Debian's
# openocd (not run in CI). toolchain/openocd-stm32f4.cfg holds the interface and target.
find_program(TWIP_OPENOCD openocd)
add_custom_target(flash
  COMMAND ${CMAKE_COMMAND} -E echo "flashing $<TARGET_FILE:twip-fw-stm32f4>"
  COMMAND $<IF:$<BOOL:${TWIP_OPENOCD}>,${TWIP_OPENOCD},openocd>
          -f ${PROJECT_SOURCE_DIR}/toolchain/openocd-stm32f4.cfg
          -c "program $<TARGET_FILE:twip-fw-stm32f4> verify reset exit"
  DEPENDS twip-fw-stm32f4
  USES_TERMINAL VERBATIM)

# Proof of the heap ban: an image that calls malloc must not link (ctest expects failure).
add_executable(twip-heap-probe EXCLUDE_FROM_ALL heap_probe.cpp)
set_target_properties(twip-heap-probe PROPERTIES SUFFIX ".elf")
target_link_libraries(twip-heap-probe PRIVATE twip_stm32f4_startup)
target_link_options(twip-heap-probe PRIVATE
  -T${CMAKE_CURRENT_SOURCE_DIR}/stm32f407.ld -L${CMAKE_CURRENT_SOURCE_DIR}
  -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free
  -Wl,--wrap=_malloc_r,--wrap=_calloc_r,--wrap=_realloc_r,--wrap=_free_r)
add_test(NAME stm32f4_heap_use_fails_link
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target twip-heap-probe)
# Passes only on the heap ban's own message, not on any other build failure.
set_tests_properties(stm32f4_heap_use_fails_link PROPERTIES LABELS target
                     PASS_REGULAR_EXPRESSION "undefined reference to `__wrap_malloc'")
