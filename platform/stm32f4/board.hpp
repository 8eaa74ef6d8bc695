#pragma once
// The board's composition: its peripherals' drivers and the firmware app they feed, and the
// control tick the board runs (platform/stm32f4/main.cpp only adds clocks, pins, interrupt
// vectors and the wait for TIM2). The host test (tests/stm32f4/board_test.cpp) builds this
// very class against fake register blocks and drives it through power-up, arm, drive and a
// fault, so the tick the tests cover is the tick the board runs.
//
// The robot is armed and driven from the CAN bus only (drive-command frames at 0x090, e.g.
// twip-teleop through a USB-CAN adapter); the console reports bring-up, where the parameters
// came from, a parameter set that fails validation (the robot then never arms), and a 10 Hz
// status line.
//
// Parameters: a ParamServer (firmware/config/param_server.hpp) over the chip's flash sectors
// 10 and 11 (InternalFlash) answers the parameter protocol at 0x130 (twip-param). The board
// boots the newest stored copy that validates, else the compiled-in robot header
// (config::compiled_config(), also the server's reset target); the status frame's config
// source says which. A save runs where every request does: in app.drain(), inside tick(), in
// thread mode (main.cpp's TIM2 interrupt only counts), and only in STANDBY with the torque off
// (the server refuses it otherwise). It blocks: the sector erase stalls the CPU 1-2 s (up to
// 4 s), so the watchdog is lengthened for the erase (watchdog_stretched_flash.hpp) and the
// flash controller is locked again after the tick's drain. Interrupts wait out the stall too
// (their vectors are in flash): CAN frames past FIFO0's three are lost, and the tick after it
// may see one overrun (the supervisor faults on three in a row).

#include <cstdint>

#include "firmware/app/firmware_app.hpp"
#include "firmware/config/param_server.hpp"
#include "platform/stm32f4/bmi088_imu.hpp"
#include "platform/stm32f4/bxcan.hpp"
#include "platform/stm32f4/clock_tree.hpp"
#include "platform/stm32f4/control_timer.hpp"
#include "platform/stm32f4/cycle_delay.hpp"
#include "platform/stm32f4/internal_flash.hpp"
#include "platform/stm32f4/iwdg.hpp"
#include "platform/stm32f4/registers.hpp"
#include "platform/stm32f4/spi.hpp"
#include "platform/stm32f4/usart.hpp"
#include "platform/stm32f4/watchdog_stretched_flash.hpp"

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
  FlashRegs& flash;
  volatile uint32_t* param_flash;  // where the store's first sector (device sector 10) is mapped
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

  // The app runs board_app_params() when the store holds no valid copy, else that with the
  // copy's table settings (app::with_settings).
  explicit Board(const BoardRegs& regs);
  // `imu` stands in for the BMI088 as the app's sensor; bring_up still initialises the chip.
  Board(const BoardRegs& regs, hal::Imu& imu);
  // `base` in place of board_app_params() (tests: a set that fails validation).
  Board(const BoardRegs& regs, const app::FirmwareAppParams& base);
  Board(const BoardRegs& regs, hal::Imu& imu, const app::FirmwareAppParams& base);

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
  Iwdg watchdog;
  InternalFlash flash;
  WatchdogStretchedFlash param_flash;  // `flash` with the watchdog lengthened for each erase
  config::ParamServer param_server;    // booted in the constructor, before `app` is built

 private:
  // The app's Params at boot, built here rather than on main's stack (no room there beside the
  // boot's validation); unused once `app` holds its copy.
  app::FirmwareAppParams boot_params_{};

 public:
  App app;
  ControlTimer timer;

 private:
  Board(const BoardRegs& regs, hal::Imu& imu, const app::FirmwareAppParams* base);
  // Boots the parameter server, then fills boot_params_ from `base` (nullptr: board_app_params())
  // and the stored copy it chose.
  const app::FirmwareAppParams& boot_params(const app::FirmwareAppParams* base);
  void report(const char* what, bool ok);
  void report_config();
  void status_line(uint32_t updates, const ControlOutput& out);

  uint32_t seen_ = 0;       // TIM2 updates at the previous tick
  uint32_t ticks_ = 0;      // ticks run
  const char* loop_error_;  // the refused field of the compiled robot header, else the loop component
                            // that failed validation, or nullptr
};

}  // namespace twip::stm32f4
