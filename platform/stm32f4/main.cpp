// The board's composition root: clocks, pins, drivers, then one control tick per TIM2
// update. The interrupt only counts; the tick runs in thread mode, so a slow tick shows up
// as a skipped count (SensorFrame::overrun) instead of a nested interrupt.

#include <cstdint>

#include "platform/stm32f4/bmi088_imu.hpp"
#include "platform/stm32f4/board_config.hpp"
#include "platform/stm32f4/bxcan.hpp"
#include "platform/stm32f4/cansimple_motors.hpp"
#include "platform/stm32f4/clock_tree.hpp"
#include "platform/stm32f4/control_timer.hpp"
#include "platform/stm32f4/firmware_core.hpp"
#include "platform/stm32f4/iwdg.hpp"
#include "platform/stm32f4/nvic.hpp"
#include "platform/stm32f4/text_line.hpp"
#include "platform/stm32f4/usart.hpp"

using namespace twip;
using namespace twip::stm32f4;

namespace {

struct Board {
  Usart console{usart1_regs()};
  SpiMaster spi{spi1_regs()};
  Bmi088Imu imu{spi, {gpio_regs('A'), board::kAccelCs.pin}, {gpio_regs('B'), board::kGyroCs.pin},
                bmi088::MountingParams{}};
  BxCan can{can1_regs()};
  CanSimpleMotors<BxCan> motors{can, CanSimpleMotorsParams{}};
  ControlTimer timer{tim2_regs()};
  Iwdg watchdog{iwdg_regs()};
  FirmwareCore core;
  volatile uint32_t ticks = 0;  // TIM2 updates since start, written by the interrupt only
};

Board* g_board = nullptr;  // for the interrupt handlers; set once before they are enabled

void enable_clocks_and_pins() {
  auto& rcc = rcc_regs();
  rcc.AHB1ENR = rcc.AHB1ENR | rcc::kAhb1GpioA | rcc::kAhb1GpioB | rcc::kAhb1GpioD;
  rcc.APB1ENR = rcc.APB1ENR | rcc::kApb1Tim2 | rcc::kApb1Can1;
  rcc.APB2ENR = rcc.APB2ENR | rcc::kApb2Usart1 | rcc::kApb2Spi1;
  (void)rcc.APB2ENR;  // RM0090 7.3: read back so the clock is on before the first access
  set_pin(gpio_regs('A'), board::kAccelCs.pin, true);
  set_pin(gpio_regs('B'), board::kGyroCs.pin, true);
  for (const auto& pin : board::kPins) configure_pin(gpio_regs(pin.port), pin);
}

void report(Usart& console, const char* what, bool ok) {
  console.write(TextLine{}.text(what).text(ok ? " ok\r\n" : " FAILED\r\n").c_str());
}

}  // namespace

extern "C" void TIM2_IRQHandler() {
  if (g_board->timer.acknowledge()) g_board->ticks = g_board->ticks + 1;
}
extern "C" void CAN1_RX0_IRQHandler() { g_board->can.on_rx_interrupt(); }
extern "C" void USART1_IRQHandler() { g_board->console.on_interrupt(); }

int main() {
  const ClockTreeParams clocks{};
  const bool clock_ok = configure_clock_tree(rcc_regs(), flash_regs(), pwr_regs(), clocks) ==
                        ClockResult::kOk;
  enable_clocks_and_pins();

  static Board board;
  g_board = &board;
  for (Irq irq : {Irq::kTim2, Irq::kCan1Rx0, Irq::kUsart1}) {
    nvic_enable(nvic_regs(), irq, board::kIrqPriority);
  }
  board.console.init(clocks.apb2_hz(), board::kConsoleBaud);
  report(board.console, "clock 168 MHz", clock_ok);

  board.spi.init(board::kSpiBrCode);
  const bool imu_ok = board.imu.init(CycleDelay{dwt_regs(), demcr_reg(), clocks.sysclk_hz()});
  report(board.console, "bmi088", imu_ok);

  BxCanParams can_params;
  can_params.timing.pclk_hz = clocks.apb1_hz();
  can_params.filters = board::kCanFilters.data();
  can_params.filter_count = board::kCanFilters.size();
  report(board.console, "can1 1 Mbit/s", board.can.init(can_params) == hal::CanResult::kOk);

  const bool timer_ok = board.timer.init(
      compute_timer_setup(clocks.apb1_timer_hz(), static_cast<uint32_t>(TWIP_CONTROL_RATE_HZ)));
  report(board.console, "tim2", timer_ok);
  report(board.console, "iwdg", board.watchdog.start(board::kWatchdogTimeoutMs));

  board.motors.arm();
  board.timer.start();

  // Balance as soon as the supervisor's entry conditions hold; a remote command source
  // (CAN or console) replaces this fixed command.
  Command command;
  command.request = ModeRequest::kArm;
  uint32_t seen = 0;
  for (uint32_t n = 0;; ++n) {
    while (board.ticks == seen) __asm volatile("wfi");
    const uint32_t now = board.ticks;
    SensorFrame frame;
    frame.overrun = now - seen > 1;
    seen = now;

    frame.imu = board.imu.read();
    frame.wheel = board.motors.read();
    const ControlOutput out = board.core.step(frame, command);
    board.motors.write(out.actuator);
    board.can.poll_errors();
    board.watchdog.kick();

    if (n % 100 == 0) {  // 10 Hz status line
      const Telemetry& t = out.telemetry;
      board.console.write(TextLine{}
                              .text("t ").u32(now)
                              .text(" mode ").u32(static_cast<uint32_t>(t.mode))
                              .text(" fault ").u32(static_cast<uint32_t>(t.fault))
                              .text(" pitch_mrad ").milli(t.theta_b_rad)
                              .text(" tau_mNm ").milli(t.tau_cmd_nm)
                              .text("\r\n")
                              .c_str());
    }
  }
}
