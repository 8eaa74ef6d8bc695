// The board's composition (platform/stm32f4/board.hpp: the drivers main.cpp wires and the
// tick it runs) on fake register blocks: CAN frames enter through bxCAN's FIFO0 registers
// and its receive interrupt. The BMI088 driver runs over a SPI block that always reports
// TXE/RXNE and echoes each byte, so that sensor reads the same zeros every time: the IMU check
// refuses it as stuck and the board never gets ready to arm. For the rest a still, level sensor
// stands in for it (Board's hal::Imu seam). Driven through power-up, an operator's arm, a
// drive command, and a driver fault.
#include <doctest/doctest.h>

#include <bit>
#include <string>
#include <vector>

#include "firmware/config/compiled_config.hpp"
#include "firmware/config/param_table.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/drive_command.hpp"
#include "firmware/loop/sensor_scaling.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "firmware/protocol/param_frames.hpp"
#include "platform/stm32f4/board.hpp"
#include "platform/stm32f4/board_config.hpp"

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
  FlashRegs flash{};  // unlocked, idle: what the hardware shows after the two keys
  // The store's two 128 KiB sectors, erased; plain memory (the fake controller's erase does not
  // touch it, its programming writes the word whole).
  std::vector<uint32_t> param_flash = std::vector<uint32_t>(2 * 32768, ~0u);
  FakeRegs() {
    spi.SR = spi::kSrTxe | spi::kSrRxne;
    can.TSR = can::kTsrTme0 | can::kTsrTme0 << 1 | can::kTsrTme0 << 2;  // every mailbox free
  }
  BoardRegs board() { return {console, spi, port_a, port_b, can, timer, watchdog, flash, param_flash.data()}; }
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

namespace {

// 200 ticks of drivers reporting and arm presses: the motors never enable, the fault is a
// refused configuration on every tick.
void never_balances_when_armed(FakeRegs& regs, Board& board) {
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

}  // namespace

TEST_CASE("GIVEN the board built with parameters that fail validation WHEN armed over CAN THEN it never balances and reports the bad part") {
  FakeRegs regs;
  app::FirmwareAppParams bad = board_app_params();
  bad.loop.supervisor.disarm_hold_s = -1.0f;
  Board board(regs.board(), bad);
  CHECK(std::string(board.app.config_error()) == "loop");
  never_balances_when_armed(regs, board);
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
  never_balances_when_armed(regs, board);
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

namespace {

using protocol::ParamOp;
using protocol::ParamReason;

// A parameter request over CAN and the board's answer. The fake mailboxes never empty, so the
// answer is read from mailbox 0 right after the drain that sent it (the tick's own frames land
// there next); the tick that follows drains nothing more.
protocol::ParamResponse ask(FakeRegs& r, Board& b, ParamOp op, uint16_t index = 0, float value = 0.0f) {
  static uint8_t seq = 0;
  deliver(r, b, protocol::encode_param_request({op, ++seq, index, value}));
  r.can.tx[0].TIR = 0;
  b.app.drain();
  hal::CanFrame f;
  f.id = r.can.tx[0].TIR >> 21;
  f.dlc = static_cast<uint8_t>(r.can.tx[0].TDTR & 0xF);
  for (int i = 0; i < 4; ++i) {
    f.data[i] = static_cast<uint8_t>(r.can.tx[0].TDLR >> (8 * i));
    f.data[4 + i] = static_cast<uint8_t>(r.can.tx[0].TDHR >> (8 * i));
  }
  REQUIRE(f.id == protocol::kParamResponseId);
  const auto d = protocol::decode_param_response(f);
  REQUIRE(d.ok());
  CHECK(d.value.seq == seq);
  return d.value;
}

// A board on `regs` fed by still drivers and a still IMU, ticked as main.cpp does.
struct Running {
  FakeRegs& regs;
  StillImu imu;
  Board board;
  uint32_t updates = 0;
  ControlOutput out;
  explicit Running(FakeRegs& r) : regs(r), board(r.board(), imu) {}
  const ControlOutput& tick() {
    drivers_report(regs, board, updates);
    out = board.tick(++updates);
    return out;
  }
  bool run_to_standby() {
    for (int i = 0; i < 3000; ++i)
      if (tick().telemetry.mode == Mode::kStandby) return true;
    return false;
  }
  uint8_t status_source() const { return board.app.status(out).config_source; }
};

const uint16_t kTilt = static_cast<uint16_t>(config::field_index("supervisor.tilt_limit"));
const uint16_t kTorque = static_cast<uint16_t>(config::field_index("motor.torque_limit"));

// Word `index` of the store's sector `sector` (0: A, device sector 10; 1: B).
uint32_t& stored(FakeRegs& r, uint32_t sector, uint32_t index) { return r.param_flash[sector * 32768 + index]; }

}  // namespace

TEST_CASE("GIVEN the board with an erased parameter store WHEN powered up THEN it boots the compiled-in header, its status "
          "frame says so, and it answers info and get over CAN but refuses a set before STANDBY") {
  FakeRegs regs;
  Running run(regs);
  CHECK(run.board.param_server.source() == config::StoreSource::kDefaults);
  run.tick();
  CHECK(run.out.telemetry.mode == Mode::kBoot);
  CHECK(run.status_source() == static_cast<uint8_t>(config::StoreSource::kDefaults));

  const protocol::ParamResponse info = ask(regs, run.board, ParamOp::kInfo);
  CHECK(info.reason == ParamReason::kOk);
  CHECK(info.index == config::kParamCount);
  CHECK(info.value == static_cast<float>(config::table_schema()));
  const protocol::ParamResponse get = ask(regs, run.board, ParamOp::kGet, kTilt);
  CHECK(get.reason == ParamReason::kOk);
  CHECK(get.value == config::compiled_config().config.tilt_limit_rad);

  const protocol::ParamResponse set = ask(regs, run.board, ParamOp::kSet, kTilt, 0.7f);
  CHECK(set.reason == ParamReason::kNotInStandby);
  CHECK(run.board.param_server.running().tilt_limit_rad == config::compiled_config().config.tilt_limit_rad);
}

TEST_CASE("GIVEN the board in STANDBY WHEN parameters are set, committed, saved and the board rebooted THEN it runs, "
          "stores and boots them, and a corrupt copy is never booted") {
  FakeRegs regs;
  const config::FirmwareConfig compiled = config::compiled_config().config;
  const float tilt = compiled.tilt_limit_rad + 0.1f;
  {
    Running run(regs);
    REQUIRE(run.run_to_standby());

    // WHEN a set and a commit arrive THEN the next tick runs the new value
    CHECK(ask(regs, run.board, ParamOp::kSet, kTilt, tilt).reason == ParamReason::kOk);
    CHECK(ask(regs, run.board, ParamOp::kCommit).reason == ParamReason::kOk);
    run.tick();
    CHECK(run.board.app.params().loop.supervisor.tilt_limit_rad == tilt);
    CHECK(ask(regs, run.board, ParamOp::kGet, kTilt).value == tilt);
    REQUIRE(run.run_to_standby());  // the rebuilt loop calibrates again

    // WHEN saved THEN the fake flash holds the copy in sector A, the watchdog was rewritten
    // (from values no Iwdg::start writes) to the loop's 20 ms, and the controller is locked again
    regs.watchdog.PR = 7;
    regs.watchdog.RLR = 0xFFFF;
    regs.flash.CR = 0;  // as the two keys leave it: the fake cannot clear LOCK, the board set it each tick
    CHECK(ask(regs, run.board, ParamOp::kSave).reason == ParamReason::kOk);
    CHECK(stored(regs, 0, 0) == config::ParamStore::kMagic);
    CHECK(stored(regs, 0, config::ParamStore::kHeaderWords + kTilt) == std::bit_cast<uint32_t>(tilt));
    CHECK(stored(regs, 1, 0) == ~0u);  // sector B untouched
    CHECK(regs.flash.CR == (flash::kCrPsizeX32 | flash::kCrPg));  // the last step programmed a word
    const IwdgSetup loop = compute_iwdg_setup(board::kWatchdogTimeoutMs);
    CHECK(regs.watchdog.PR == loop.pr);
    CHECK(regs.watchdog.RLR == loop.rlr);
    run.tick();
    CHECK((regs.flash.CR & flash::kCrLock) != 0);
  }
  {
    // WHEN rebooted over the same flash THEN it boots sector A's copy and its status frame says so
    Running run(regs);
    CHECK(run.board.param_server.source() == config::StoreSource::kSectorA);
    run.tick();
    CHECK(run.status_source() == static_cast<uint8_t>(config::StoreSource::kSectorA));
    CHECK(run.board.app.params().loop.supervisor.tilt_limit_rad == tilt);
    CHECK(ask(regs, run.board, ParamOp::kGet, kTilt).value == tilt);

    // WHEN a second set is saved THEN it goes to sector B, beside A's
    REQUIRE(run.run_to_standby());
    CHECK(ask(regs, run.board, ParamOp::kSet, kTorque, 15.0f).reason == ParamReason::kOk);
    CHECK(ask(regs, run.board, ParamOp::kCommit).reason == ParamReason::kOk);
    run.tick();
    regs.flash.CR = 0;
    CHECK(ask(regs, run.board, ParamOp::kSave).reason == ParamReason::kOk);
    CHECK(stored(regs, 1, 0) == config::ParamStore::kMagic);
  }
  {
    Running run(regs);
    CHECK(run.board.param_server.source() == config::StoreSource::kSectorB);
    run.tick();
    CHECK(run.status_source() == static_cast<uint8_t>(config::StoreSource::kSectorB));
    CHECK(run.board.app.params().loop.allocator.max_torque_nm == 15.0f);
    CHECK(run.board.app.params().loop.supervisor.tilt_limit_rad == tilt);
  }
  // WHEN a word of sector B's copy flips THEN the board boots A's older copy
  stored(regs, 1, config::ParamStore::kHeaderWords + kTorque) ^= 1u << 20;
  {
    Running run(regs);
    CHECK(run.board.param_server.source() == config::StoreSource::kSectorA);
    CHECK(run.board.app.params().loop.allocator.max_torque_nm == compiled.torque_limit_nm);
    CHECK(run.board.app.params().loop.supervisor.tilt_limit_rad == tilt);
  }
  // WHEN a word of A's flips too THEN it boots the compiled-in header and its status frame says defaults
  stored(regs, 0, config::ParamStore::kHeaderWords + kTilt) ^= 1u;
  {
    Running run(regs);
    CHECK(run.board.param_server.source() == config::StoreSource::kDefaults);
    CHECK_FALSE(run.board.param_server.stored_rejected());  // the CRC refused them before validate()
    run.tick();
    CHECK(run.status_source() == static_cast<uint8_t>(config::StoreSource::kDefaults));
    CHECK(run.board.app.config_error() == nullptr);
    CHECK(run.board.app.params().loop.supervisor.tilt_limit_rad == compiled.tilt_limit_rad);
    CHECK(config::ParamServer::same(run.board.param_server.running(), compiled));
  }
}
