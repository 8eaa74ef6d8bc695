# Host unit tests of the STM32F4 board port's driver logic, run against fake register
# blocks (structs in RAM standing in for the peripherals). The driver sources compile for
# the host unchanged; only board code (main.cpp, startup.cpp) touches real addresses.
set(twip_stm32f4_dir ${PROJECT_SOURCE_DIR}/platform/stm32f4)
twip_add_test(stm32f4_driver_tests LABEL unit
  SOURCES
    bxcan_test.cpp
    bmi088_test.cpp
    peripherals_test.cpp
    cansimple_motors_test.cpp
    internal_flash_test.cpp
    watchdog_stretched_flash_test.cpp
    board_test.cpp
    ${twip_stm32f4_dir}/board.cpp
    ${twip_stm32f4_dir}/bmi088_imu.cpp
    ${twip_stm32f4_dir}/spi.cpp
    ${twip_stm32f4_dir}/bmi088.cpp
    ${twip_stm32f4_dir}/bxcan.cpp
    ${twip_stm32f4_dir}/can_bit_timing.cpp
    ${twip_stm32f4_dir}/can_bus_off_recovery.cpp
    ${twip_stm32f4_dir}/can_filter_banks.cpp
    ${twip_stm32f4_dir}/clock_tree.cpp
    ${twip_stm32f4_dir}/control_timer.cpp
    ${twip_stm32f4_dir}/internal_flash.cpp
    ${twip_stm32f4_dir}/iwdg.cpp
    ${twip_stm32f4_dir}/usart.cpp
  LIBS twip_firmware)
