#pragma once
// The board's composition: its peripherals' drivers and the firmware app they feed, and the
// control tick the board runs (platform/stm32f4/main.cpp only adds clocks, pins, interrupt
// vectors and the wait for TIM2). The host test (tests/stm32f4/board_test.cpp) builds this
// very class against fake register blocks and drives it through power-up, arm, drive and a
// fault, so the tick the tests cover is the tick the board runs.
//
// The robot is armed and driven from the CAN bus only (drive-command frames at 0x090, e.g.
// twip-teleop through a USB-CAN adapter); the console reports bring-up, a parameter set that
// fails validation (the robot then never arms), and a 10 Hz status line.

#include <cstdint>

#include "firmware/app/firmware_app.hpp"
#include "platform/stm32f4/bmi088_imu.hpp"
#include "platform/stm32f4/bxcan.hpp"
#include "platform/stm32f4/clock_tree.hpp"
#include "platform/stm32f4/control_timer.hpp"
#include "platform/stm32f4/cycle_delay.hpp"
#include "platform/stm32f4/iwdg.hpp"
#include "platform/stm32f4/registers.hpp"
#include "platform/stm32f4/spi.hpp"
#include "platform/stm32f4/usart.hpp"

namespace twip::stm32f4 {

// The register blocks the board's drivers use (the real ones, or a test's fakes).
struct BoardRegs {
  UsartRegs& console;
  SpiRegs& spi;
  GpioRegs& accel_cs_port;
  GpioRegs& gyro_cs_port;
  CanRegs& can;
  TimRegs& timer;
  IwdgRegs& watchdog;
};

// The paper's robot at the build's control rate, 19 Nm motors, the default ODrive nodes,
// smc-epe following the operator's remote speed and yaw rate.
app::FirmwareAppParams board_app_params();

class Board {
 public:
  // The app reads its IMU through hal::Imu (one virtual call per tick): the board's BMI088,
  // or the sensor a host test stands in for it (a still, level one: the BMI088 on the fake
  // SPI block reads zeros, which the IMU calibration rightly refuses).
  using App = app::FirmwareAppT<BxCan, hal::Imu&>;

  explicit Board(const BoardRegs& regs, const app::FirmwareAppParams& params = board_app_params());
  // `imu` stands in for the BMI088 as the app's sensor; bring_up still initialises the chip.
  Board(const BoardRegs& regs, hal::Imu& imu, const app::FirmwareAppParams& params = board_app_params());

  // Peripheral bring-up after the clock tree, each step reported on the console; then the
  // drivers are put in closed loop (zero torque) and TIM2 starts. False if any step failed.
  bool bring_up(const ClockTreeParams& clocks, const CycleDelay& delay, bool clock_ok);

  // One control tick. `updates` is the TIM2 update count now: more than one since the
  // previous tick is an overrun (a skipped period).
  ControlOutput tick(uint32_t updates);

  Usart console;
  SpiMaster spi;
  BxCan can;
  Bmi088Imu bmi088;
  App app;
  ControlTimer timer;
  Iwdg watchdog;

 private:
  void report(const char* what, bool ok);
  void report_config();
  void status_line(uint32_t updates, const ControlOutput& out);

  uint32_t seen_ = 0;       // TIM2 updates at the previous tick
  uint32_t ticks_ = 0;      // ticks run
  const char* loop_error_;  // the refused field of the compiled robot header, else the loop component
                            // that failed validation, or nullptr
};

}  // namespace twip::stm32f4
