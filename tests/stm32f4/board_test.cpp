// The board's composition (platform/stm32f4/board.hpp: the drivers main.cpp wires and the
// tick it runs) on fake register blocks: CAN frames enter through bxCAN's FIFO0 registers
// and its receive interrupt. The BMI088 driver runs over a SPI block that always reports
// TXE/RXNE and echoes each byte, so that sensor reads the same zeros every time: the IMU check
// refuses it as stuck and the board never gets ready to arm. For the rest a still, level sensor
// stands in for it (Board's hal::Imu seam). Driven through power-up, an operator's arm, a
// drive command, and a driver fault.
#include <doctest/doctest.h>

#include <string>

#include "firmware/config/compiled_config.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/drive_command.hpp"
#include "firmware/loop/sensor_scaling.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "platform/stm32f4/board.hpp"

using namespace twip;
using namespace twip::stm32f4;
namespace od = twip::protocol::odrive;

namespace {

struct FakeRegs {
  UsartRegs console{};
  SpiRegs spi{};
  GpioRegs port_a{};
  GpioRegs port_b{};
  CanRegs can{};
  TimRegs timer{};
  IwdgRegs watchdog{};
  FakeRegs() {
    spi.SR = spi::kSrTxe | spi::kSrRxne;
    can.TSR = can::kTsrTme0 | can::kTsrTme0 << 1 | can::kTsrTme0 << 2;  // every mailbox free
  }
  BoardRegs board() { return {console, spi, port_a, port_b, can, timer, watchdog}; }
};

// One frame into FIFO0, taken by the receive interrupt as on the board.
void deliver(FakeRegs& r, Board& b, const hal::CanFrame& f) {
  r.can.rx[0].RIR = f.id << 21;
  r.can.rx[0].RDTR = f.dlc;
  r.can.rx[0].RDLR = static_cast<uint32_t>(f.data[0] | f.data[1] << 8 | f.data[2] << 16 | f.data[3] << 24);
  r.can.rx[0].RDHR = static_cast<uint32_t>(f.data[4] | f.data[5] << 8 | f.data[6] << 16 | f.data[7] << 24);
  r.can.RF0R = 1;
  b.can.on_rx_interrupt();
}

// The two drivers (ODrive 0.6) standing still, in closed loop; `error` sets the left axis' error bits.
void drivers_report(FakeRegs& r, Board& b, uint32_t tick, uint32_t error = 0) {
  for (uint8_t node : {protocol::kLeftMotorNodeId, protocol::kRightMotorNodeId}) {
    if (tick % 100 == 0 || error != 0) {
      const uint32_t e = node == protocol::kLeftMotorNodeId ? error : 0u;
      deliver(r, b, od::encode(node, od::Heartbeat{.axis_error = e, .axis_state = od::AxisState::kClosedLoopControl},
                               od::Generation::k06));
    }
    deliver(r, b, od::encode(node, od::EncoderEstimates{0.0f, 0.0f}));  // ODrive 0.6, the board's default
  }
}

// A BMI088 standing level and still: gravity on z at the driver's resolution and one LSB of
// noise on the pitch gyro (a real one's is several; an exactly repeated sample reads as
// stuck), a fresh sample every read.
class StillImu final : public hal::Imu {
 public:
  ImuSample read() override {
    ImuSample s;
    s.gyro_radps = {0.0f, gyro_from_raw(static_cast<int16_t>(n_++ % 2)), 0.0f};
    s.accel_mps2 = {accel_from_raw(0), accel_from_raw(0), accel_from_raw(5460)};
    s.fresh = true;
    return s;
  }

 private:
  uint32_t n_ = 0;
};

hal::CanFrame drive_frame(uint8_t counter, protocol::OperatorRequest r, float speed_mps = 0.0f) {
  return protocol::encode_drive_command(protocol::DriveCommand{speed_mps, 0.0f, r, counter});
}

}  // namespace

TEST_CASE("GIVEN the board's composition on fake registers WHEN powered up, armed over CAN, driven and faulted THEN it runs the firmware app's tick through each step") {
  FakeRegs regs;
  StillImu imu;
  Board board(regs.board(), imu);
  REQUIRE(board.app.config_error() == nullptr);
  uint32_t updates = 0;
  ControlOutput out;
  const auto tick = [&](const hal::CanFrame* op = nullptr, uint32_t error = 0) {
    drivers_report(regs, board, updates, error);
    if (op != nullptr) deliver(regs, board, *op);
    out = board.tick(++updates);
    return out;
  };

  // WHEN powered up with no operator: BOOT, then STANDBY, never torque; ready once the IMU
  // calibration has passed two 1 s windows
  int ready_at = -1;
  for (int i = 0; i < 2500; ++i) {
    REQUIRE_FALSE(tick().actuator.enable);
    if (ready_at < 0 && out.telemetry.arm_ready) ready_at = i;
  }
  CHECK(out.telemetry.mode == Mode::kStandby);
  CHECK(ready_at == static_cast<int>(2 * TWIP_CONTROL_RATE_HZ) - 1);

  // WHEN the operator presses arm (release first, then press) THEN it balances on the press
  uint8_t n = 0;
  const hal::CanFrame released = drive_frame(n++, protocol::OperatorRequest::kNone);
  CHECK_FALSE(tick(&released).actuator.enable);
  const hal::CanFrame press = drive_frame(n++, protocol::OperatorRequest::kArm);
  CHECK(tick(&press).telemetry.mode == Mode::kBalance);
  CHECK(out.actuator.enable);

  // WHEN it is driven at 0.3 m/s, a frame every 20 ticks THEN the reference ramps toward it
  for (int i = 0; i < 400; ++i) {
    const hal::CanFrame f = drive_frame(static_cast<uint8_t>(n % 16), protocol::OperatorRequest::kNone, 0.3f);
    if (i % 20 == 0) ++n;
    tick(i % 20 == 0 ? &f : nullptr);
    REQUIRE(out.telemetry.mode == Mode::kBalance);
  }
  CHECK(out.telemetry.vel_ref_mps > 0.2f);
  CHECK(board.app.link().fresh());
  CHECK(board.app.link().counters().applied == 22u);

  // WHEN the left driver reports an axis error THEN FAULT that tick, zero torque, drivers idle
  tick(nullptr, 0x40);
  CHECK(out.telemetry.mode == Mode::kFault);
  CHECK(out.telemetry.fault == FaultCode::kMotorDriver);
  CHECK_FALSE(out.actuator.enable);
  // AND the tick's last frame (no telemetry on this tick) sent the right driver to IDLE
  REQUIRE(board.app.counters().ticks % 10 != 1);
  CHECK((regs.can.tx[0].TIR >> 21) == od::frame_id(protocol::kRightMotorNodeId, od::Cmd::kSetAxisState));
  CHECK(regs.can.tx[0].TDLR == static_cast<uint32_t>(od::AxisState::kIdle));
  // AND the board's status line went out on the console
  CHECK(board.console.dropped() > 0u);  // the fake USART never empties: lines queue then drop
  // AND the watchdog was fed by the tick
  CHECK(regs.watchdog.KR == iwdg::kKeyReload);
}

TEST_CASE("GIVEN the board built with parameters that fail validation WHEN armed over CAN THEN it never balances and reports the bad part") {
  FakeRegs regs;
  app::FirmwareAppParams bad = board_app_params();
  bad.loop.supervisor.disarm_hold_s = -1.0f;
  Board board(regs.board(), bad);
  CHECK(std::string(board.app.config_error()) == "loop");
  uint32_t updates = 0;
  for (uint8_t n = 0; n < 200; ++n) {
    drivers_report(regs, board, updates);
    const hal::CanFrame f = drive_frame(static_cast<uint8_t>(n % 16),
                                        n % 2 ? protocol::OperatorRequest::kArm : protocol::OperatorRequest::kNone);
    deliver(regs, board, f);
    const ControlOutput out = board.tick(++updates);
    REQUIRE_FALSE(out.actuator.enable);
    REQUIRE(out.telemetry.fault == FaultCode::kConfigInvalid);
  }
}

TEST_CASE("GIVEN the board's default parameters WHEN built THEN they are the compiled-in robot header's, accepted whole") {
  const app::FirmwareAppParams p = board_app_params();
  CHECK(p.build_config_error == nullptr);
  CHECK(p.validate() == nullptr);
  CHECK(p.loop.controllers.lqr.gain == config::compiled_config().config.gains.lqr);
}

TEST_CASE("GIVEN a robot header the firmware refuses WHEN the board is armed over CAN THEN it never balances and names the field") {
  FakeRegs regs;
  app::FirmwareAppParams bad = board_app_params();
  bad.build_config_error = "gains.c2";  // what config::compiled_config reports for a refused header
  Board board(regs.board(), bad);
  CHECK(std::string(board.app.config_error()) == "build_config");
  uint32_t updates = 0;
  for (uint8_t n = 0; n < 200; ++n) {
    drivers_report(regs, board, updates);
    const hal::CanFrame f = drive_frame(static_cast<uint8_t>(n % 16),
                                        n % 2 ? protocol::OperatorRequest::kArm : protocol::OperatorRequest::kNone);
    deliver(regs, board, f);
    const ControlOutput out = board.tick(++updates);
    REQUIRE_FALSE(out.actuator.enable);
    REQUIRE(out.telemetry.fault == FaultCode::kConfigInvalid);
  }
}

TEST_CASE("GIVEN the board's own BMI088 driver on a SPI block that reads zeros WHEN powered up and armed THEN the "
          "constant reading is refused as a stuck IMU: the board never leaves BOOT, never gets ready, a press never balances") {
  FakeRegs regs;
  Board board(regs.board());
  REQUIRE(board.app.config_error() == nullptr);
  uint32_t updates = 0;
  ControlOutput out;
  for (uint32_t i = 0; i < 3000; ++i) {
    drivers_report(regs, board, updates);
    const hal::CanFrame f = drive_frame(static_cast<uint8_t>((i / 20) % 16),
                                        (i / 20) % 2 ? protocol::OperatorRequest::kArm : protocol::OperatorRequest::kNone);
    if (i % 20 == 0) deliver(regs, board, f);
    out = board.tick(++updates);
    REQUIRE_FALSE(out.actuator.enable);
    REQUIRE_FALSE(out.telemetry.arm_ready);
  }
  CHECK(out.telemetry.mode == Mode::kBoot);
  CHECK(board.app.imu_check().stuck_samples() > 2990u);  // every sample after the first two repeats
}
