// The board's entry: clocks, pins and interrupt vectors, then one control tick
// (platform/stm32f4/board.hpp, Board::tick: the FirmwareApp tick every runner runs) per TIM2
// update. The interrupt only counts; the tick runs in thread mode, so a slow tick shows up
// as a skipped count (an overrun) instead of a nested interrupt. A parameter save (STANDBY
// only) runs in that tick too, never in an interrupt: its sector erase blocks thread mode and
// every interrupt for 1-2 s under a lengthened watchdog (board.hpp).

#include <cstdint>

#include "platform/stm32f4/board.hpp"
#include "platform/stm32f4/board_config.hpp"
#include "platform/stm32f4/clock_tree.hpp"
#include "platform/stm32f4/nvic.hpp"

using namespace twip;
using namespace twip::stm32f4;

namespace {

Board* g_board = nullptr;                // for the interrupt handlers; set once before they are enabled
volatile uint32_t g_timer_updates = 0;   // TIM2 updates since start, written by the interrupt only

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

}  // namespace

extern "C" void TIM2_IRQHandler() {
  if (g_board->timer.acknowledge()) g_timer_updates = g_timer_updates + 1;
}
extern "C" void CAN1_RX0_IRQHandler() { g_board->can.on_rx_interrupt(); }
extern "C" void USART1_IRQHandler() { g_board->console.on_interrupt(); }

int main() {
  const ClockTreeParams clocks{};
  const bool clock_ok = configure_clock_tree(rcc_regs(), flash_regs(), pwr_regs(), clocks) ==
                        ClockResult::kOk;
  enable_clocks_and_pins();

  static Board board(BoardRegs{usart1_regs(), spi1_regs(), gpio_regs('A'), gpio_regs('B'), can1_regs(),
                               tim2_regs(), iwdg_regs(), flash_regs(),
                               reinterpret_cast<volatile uint32_t*>(board::kParamFlashAddress)});
  g_board = &board;
  for (Irq irq : {Irq::kTim2, Irq::kCan1Rx0, Irq::kUsart1}) {
    nvic_enable(nvic_regs(), irq, board::kIrqPriority);
  }
  board.bring_up(clocks, CycleDelay{dwt_regs(), demcr_reg(), clocks.sysclk_hz()}, clock_ok);

  uint32_t seen = 0;
  for (;;) {
    while (g_timer_updates == seen) __asm volatile("wfi");
    seen = g_timer_updates;
    board.tick(seen);
  }
}
