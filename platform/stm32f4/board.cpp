#include "platform/stm32f4/board.hpp"

#include <algorithm>

#include "firmware/config/compiled_config.hpp"
#include "platform/stm32f4/board_config.hpp"
#include "platform/stm32f4/text_line.hpp"

namespace twip::stm32f4 {

app::FirmwareAppParams board_app_params() {
  const config::CompiledConfig c = config::compiled_config();
  app::FirmwareAppParams p = config::firmware_app_params(c.config, ControlLoop::kDefaultDt);
  p.build_config_error = c.error;  // a refused header never arms (the console says which field)
  return p;
}

namespace {

// Each of these holds a FirmwareAppParams temporary in its own frame, never beside the boot's
// validation (main's stack is 4 KiB).
[[gnu::noinline]] void set_base(app::FirmwareAppParams& out, const app::FirmwareAppParams* base) {
  out = base != nullptr ? *base : board_app_params();
}
// The store's copy in `out`'s table settings; a refused robot header stays refused (a build
// error: the board never arms until reflashed).
[[gnu::noinline]] void set_stored(app::FirmwareAppParams& out, const config::FirmwareConfig& stored) {
  const char* header_error = out.build_config_error;
  out = app::with_settings(out, stored);
  out.build_config_error = header_error;
}

const char* source_name(config::StoreSource s) {
  switch (s) {
    case config::StoreSource::kSectorA: return "flash sector A";
    case config::StoreSource::kSectorB: return "flash sector B";
    case config::StoreSource::kDefaults: break;
  }
  return "compiled-in";
}

}  // namespace

Board::Board(const BoardRegs& regs) : Board(regs, bmi088, nullptr) {}
Board::Board(const BoardRegs& regs, hal::Imu& imu) : Board(regs, imu, nullptr) {}
Board::Board(const BoardRegs& regs, const app::FirmwareAppParams& base) : Board(regs, bmi088, &base) {}
Board::Board(const BoardRegs& regs, hal::Imu& imu, const app::FirmwareAppParams& base) : Board(regs, imu, &base) {}

Board::Board(const BoardRegs& regs, hal::Imu& imu, const app::FirmwareAppParams* base)
    : console(regs.console),
      spi(regs.spi),
      can(regs.can),
      bmi088(spi, ChipSelect{regs.accel_cs_port, board::kAccelCs.pin}, ChipSelect{regs.gyro_cs_port, board::kGyroCs.pin},
             bmi088::MountingParams{}),
      watchdog(regs.watchdog),
      flash(regs.flash, regs.param_flash, InternalFlash::Params{}),
      param_flash(flash, watchdog, {board::kWatchdogTimeoutMs, board::kEraseWatchdogTimeoutMs}),
      param_server(param_flash, config::compiled_config().config),
      app(can, boot_params(base), imu),
      timer(regs.timer),
      loop_error_(app.params().build_config_error != nullptr ? app.params().build_config_error
                                                             : app.params().loop.validate()) {
  app.serve_params(param_server);
}

const app::FirmwareAppParams& Board::boot_params(const app::FirmwareAppParams* base) {
  set_base(boot_params_, base);
  if (param_server.boot() != config::StoreSource::kDefaults) set_stored(boot_params_, param_server.booted());
  return boot_params_;
}

void Board::report(const char* what, bool ok) {
  console.write(TextLine{}.text(what).text(ok ? " ok\r\n" : " FAILED\r\n").c_str());
}

void Board::report_config() {
  TextLine line;
  line.text("params ").text(source_name(param_server.source()));
  if (param_server.stored_rejected()) line.text(" (a stored copy failed validation)");
  if (app.config_error() == nullptr) {
    console.write(line.text(" ok\r\n").c_str());
    return;
  }
  line.text(" INVALID: ").text(app.config_error());
  if (loop_error_ != nullptr) line.text(".").text(loop_error_);
  console.write(line.text(": the robot will not arm\r\n").c_str());
}

bool Board::bring_up(const ClockTreeParams& clocks, const CycleDelay& delay, bool clock_ok) {
  console.init(clocks.apb2_hz(), board::kConsoleBaud);
  report("clock 168 MHz", clock_ok);
  report_config();

  spi.init(board::kSpiBrCode);
  const bool imu_ok = bmi088.init(delay);
  report("bmi088", imu_ok);

  BxCanParams can_params;
  can_params.timing.pclk_hz = clocks.apb1_hz();
  can_params.filters = board::kCanFilters.data();
  can_params.filter_count = board::kCanFilters.size();
  const bool can_ok = can.init(can_params) == hal::CanResult::kOk;
  report("can1 1 Mbit/s", can_ok);

  const bool timer_ok =
      timer.init(compute_timer_setup(clocks.apb1_timer_hz(), static_cast<uint32_t>(TWIP_CONTROL_RATE_HZ)));
  report("tim2", timer_ok);
  const bool watchdog_ok = watchdog.start(board::kWatchdogTimeoutMs);
  report("iwdg", watchdog_ok);

  app.start();  // closed loop at zero torque; an invalid configuration leaves them idle
  timer.start();
  return clock_ok && imu_ok && can_ok && timer_ok && watchdog_ok && app.config_error() == nullptr;
}

void Board::status_line(uint32_t updates, const ControlOutput& out) {
  const Telemetry& t = out.telemetry;
  console.write(TextLine{}
                    .text("t ").u32(updates)
                    .text(" mode ").u32(static_cast<uint32_t>(t.mode))
                    .text(" fault ").u32(static_cast<uint32_t>(t.fault))
                    .text(t.arm_ready ? " ready" : "")
                    .text(t.disarming ? " disarming" : "")
                    .text(t.tracking_hold ? " hold" : "")
                    .text(app.link().fresh() ? " link" : " nolink")
                    .text(" pitch_mrad ").milli(t.theta_b_rad)
                    .text(" v_mmps ").milli(t.vel_mps)
                    .text(" tau_mNm ").milli(t.tau_cmd_nm)
                    .text("\r\n")
                    .c_str());
}

ControlOutput Board::tick(uint32_t updates) {
  const bool overrun = updates - seen_ > 1;
  seen_ = updates;
  app.drain();    // parameter requests are answered here, a save included (STANDBY only)
  flash.lock();  // after a save: no stray write can program the store
  const ControlOutput out = app.step(hal::LoopTiming{}, overrun);
  can.poll_errors();
  watchdog.kick();
  if (ticks_ % 100 == 0) status_line(updates, out);  // 10 Hz at 1 kHz
  ++ticks_;
  return out;
}

}  // namespace twip::stm32f4
