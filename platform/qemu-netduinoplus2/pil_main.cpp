// Processor-in-the-loop image (QEMU netduinoplus2): the firmware app (firmware/app
// FirmwareApp over ControlLoop, configured by pil_config.hpp) on a CAN bus carried over
// USART1 in SLCAN framing to the host plant (sim_host/pil, twip-pil), which is the time
// master: one tick per SYNC, as twip-fw --lockstep runs on Linux. The run ends when the
// plant sends NMT Stop; the image then idles the drivers, prints its counters and the
// instruction cost of each tick (FirmwareApp::step: frames in, ControlLoop::step, frames
// out; exact under -icount shift=0) over semihosting, and exits 0. Exit 3: the plant went
// silent.

#include <cstdint>

#include "firmware/app/firmware_app.hpp"
#include "platform/qemu-netduinoplus2/pil_config.hpp"
#include "platform/qemu-netduinoplus2/semihosting.hpp"
#include "platform/qemu-netduinoplus2/systick_clock.hpp"
#include "platform/qemu-netduinoplus2/tick_cost_histogram.hpp"
#include "platform/qemu-netduinoplus2/usart_serial_port.hpp"
#include "platform/stm32f4/nvic.hpp"
#include "platform/stm32f4/registers.hpp"
#include "platform/stm32f4/slcan_can_bus.hpp"
#include "platform/stm32f4/text_line.hpp"

using namespace twip;
using twip::stm32f4::TextLine;

namespace {

constexpr uint32_t kWaitChunkUs = 100000;     // re-arm period while the plant is not there yet
constexpr uint32_t kStartTimeoutUs = 30000000; // QEMU starts before the harness connects
constexpr uint32_t kPeerTimeoutUs = 1000000;   // silence that means the plant is gone

struct Pil {
  qemu::UsartSerialPort port{stm32f4::usart1_regs()};
  qemu::SysTickClock clock{stm32f4::systick_regs()};
  stm32f4::SlcanCanBus<qemu::UsartSerialPort> bus{port, clock};
  app::FirmwareApp app{bus, qemu::pil_app_params()};
  qemu::PilParams params{app.params()};
  qemu::TickCostHistogram cost;
};

Pil* g_pil = nullptr;  // for the interrupt handlers; set before they are enabled

void finish(const Pil& pil, const char* why, Mode mode, uint32_t status) {
  const auto& c = pil.app.counters();
  const hal::CanErrorStatus bus = pil.bus.error_status();
  qemu::semihost_write(TextLine{}
                           .text("pil: ").text(why)
                           .text("; ticks ").u32(c.ticks)
                           .text(" mode ").u32(static_cast<uint32_t>(mode))
                           .text(" lost_sync ").u32(c.lost_sync_ticks)
                           .text(" malformed ").u32(c.malformed_frames + pil.app.motors().malformed_frames() +
                                                    pil.app.imu().malformed_frames())
                           .text(" unknown ").u32(c.unknown_frames)
                           .text(" rx_dropped ").u32(bus.rx_dropped + pil.port.rx_dropped())
                           .text("\n")
                           .c_str());
  qemu::semihost_write(TextLine{}
                           .text("pil: tick instructions median ").u32(pil.cost.median())
                           .text(" max ").u32(pil.cost.max())
                           .text(" over ").u32(pil.cost.count())
                           .text(" ticks\n")
                           .c_str());
  qemu::semihost_exit(status);
}

}  // namespace

extern "C" void HardFault_Handler() {
  qemu::semihost_write("pil: HardFault\n");
  qemu::semihost_exit(4);
}
extern "C" void USART1_IRQHandler() { g_pil->port.on_interrupt(); }
extern "C" void SysTick_Handler() { g_pil->clock.on_wrap(); }

int main() {
  static Pil pil;
  g_pil = &pil;
  pil.port.init();
  stm32f4::nvic_enable(stm32f4::nvic_regs(), stm32f4::Irq::kUsart1, 1);

  hal::LoopTiming timing;
  ControlOutput out;
  uint32_t silent_us = 0;
  bool first = true;
  pil.params.server.boot();  // an empty RAM store: the defaults, which the app was built from
  pil.app.serve_params(pil.params.server);
  pil.app.start();
  for (;;) {
    uint32_t tick = 0;
    const app::SyncWait w = pil.app.wait_sync(kWaitChunkUs, tick);
    if (w == app::SyncWait::kStopped) {
      pil.app.stop();
      finish(pil, "stopped by the time master", out.telemetry.mode, 0);
    }
    if (w != app::SyncWait::kSync) {
      silent_us += kWaitChunkUs;
      if (first && silent_us < kStartTimeoutUs) {
        pil.app.start();  // the plant may not have been listening yet
        continue;
      }
      if (!first && silent_us < kPeerTimeoutUs) continue;
      pil.app.stop();
      finish(pil, "lost the time master", out.telemetry.mode, 3);
    }
    first = false;
    silent_us = 0;
    // Masked, so the count is the tick's own work: a byte arriving meanwhile waits in the
    // USART (QEMU holds it and the rest in the socket) and its interrupt runs afterwards.
    __asm volatile("cpsid i" ::: "memory");
    const uint32_t start = pil.clock.counts();
    out = pil.app.step(timing, false);
    const uint32_t end = pil.clock.counts();
    __asm volatile("cpsie i" ::: "memory");
    pil.cost.add(qemu::SysTickClock::instructions(qemu::SysTickClock::span(start, end)));
  }
}
