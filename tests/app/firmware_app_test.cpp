// FirmwareApp and its bus parts (CanImu, CanSimpleMotors' accept/collect) against the
// plant's bus node on an in-process loopback bus.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "firmware/app/can_imu.hpp"
#include "firmware/app/firmware_app.hpp"
#include "firmware/loop/sensor_scaling.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/drive_command.hpp"
#include "firmware/protocol/telemetry_frames.hpp"
#include "firmware/protocol/imu_frames.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "firmware/protocol/param_frames.hpp"
#include "firmware/config/firmware_config.hpp"
#include "firmware/config/param_table.hpp"
#include "tests/config/fake_flash.hpp"
#include "platform/linux/loopback_can_bus.hpp"
#include "sim_host/bus/plant_bus_node.hpp"

using namespace twip;
using twip::test::FakeFlash;
namespace od = twip::protocol::odrive;

namespace {

// `count` also dithers the gyro by one LSB, as a real IMU's noise does (CanImu takes a
// sample that repeats exactly for long as stuck).
SensorFrame upright_frame(int32_t count) {
  SensorFrame f;
  f.imu.gyro_radps = {gyro_from_raw(static_cast<int16_t>(3 + (count & 1))), gyro_from_raw(-7), gyro_from_raw(0)};
  f.imu.accel_mps2 = {accel_from_raw(-12), accel_from_raw(1), accel_from_raw(5460)};
  f.imu.fresh = true;
  for (auto& w : f.wheel) {
    w.count = count;
    w.velocity_radps = 0.25f;
    w.fresh = true;
  }
  return f;
}

}  // namespace

TEST_CASE("GIVEN a gyro and an accel frame of one sequence WHEN read THEN one fresh sample with the raw values' floats; halves of different samples are not paired") {
  app::CanImu imu;
  protocol::ImuRaw raw;
  raw.gyro = {100, -200, 300};
  raw.accel = {1, 2, 5460};
  raw.sequence = 7;
  CHECK(imu.accept(protocol::encode_imu_gyro(raw)));
  CHECK_FALSE(imu.read().fresh);  // half a sample
  CHECK(imu.accept(protocol::encode_imu_accel(raw)));
  const ImuSample s = imu.read();
  CHECK(s.fresh);
  CHECK(s.gyro_radps[1] == gyro_from_raw(-200));
  CHECK(s.accel_mps2[2] == accel_from_raw(5460));
  CHECK_FALSE(imu.read().fresh);  // fresh once

  raw.sequence = 8;
  imu.accept(protocol::encode_imu_gyro(raw));
  raw.sequence = 9;
  imu.accept(protocol::encode_imu_accel(raw));
  CHECK_FALSE(imu.read().fresh);
  CHECK(imu.unpaired_frames() == 1u);

  hal::CanFrame bad = protocol::encode_imu_gyro(raw);
  bad.dlc = 6;
  CHECK(imu.accept(bad));
  CHECK(imu.malformed_frames() == 1u);
  hal::CanFrame other;
  other.id = 0x321;
  CHECK_FALSE(imu.accept(other));
}

TEST_CASE("GIVEN the plant node and the firmware app on one loopback bus WHEN ticked in lockstep THEN the firmware arms the drivers, gets every sample as sent and answers each SYNC with both torques") {
  platform::LoopbackHub hub;
  auto plant_port = hub.connect("plant");
  auto fw_port = hub.connect("fw");
  sim::PlantBusNode node(*plant_port, sim::PlantBusNode::Params{}, sim::BusFaults{}, 1);
  app::FirmwareAppParams params;
  params.telemetry.trace = true;
  app::FirmwareApp fw(*fw_port, params);

  fw.start();
  node.drain();
  REQUIRE(node.armed());

  for (uint32_t k = 0; k < 20; ++k) {
    node.publish(k, upright_frame(static_cast<int32_t>(k)), true);
    uint32_t tick = 0;
    REQUIRE(fw.wait_sync(0, tick) == app::SyncWait::kSync);
    CHECK(tick == k);
    fw.step(hal::LoopTiming{}, false);
    REQUIRE(node.wait_torques(0) == sim::PlantBusNode::Wait::kTorques);
    CHECK(node.trace().complete);
  }
  // THEN the loop saw 20 fresh ticks: it left BOOT (10 healthy ticks needed)
  CHECK(node.trace().command.mode == Mode::kStandby);
  CHECK(fw.counters().lost_sync_ticks == 0u);
  CHECK(fw.counters().unknown_frames == 0u);
  CHECK(fw.motors().malformed_frames() == 0u);
  CHECK(fw.drivers_closed_loop());
  // AND standby sends zero torque
  CHECK(node.motor_torque_nm()[0] == 0.0f);
}

TEST_CASE("GIVEN an NMT Stop from the time master WHEN waiting for SYNC THEN the app reports the stop; stop() idles both drivers") {
  platform::LoopbackHub hub;
  auto plant_port = hub.connect("plant");
  auto fw_port = hub.connect("fw");
  sim::PlantBusNode node(*plant_port, sim::PlantBusNode::Params{}, sim::BusFaults{}, 1);
  app::FirmwareApp fw(*fw_port, app::FirmwareAppParams{});
  fw.start();
  node.drain();
  node.send_stop();
  uint32_t tick = 0;
  CHECK(fw.wait_sync(0, tick) == app::SyncWait::kStopped);
  CHECK(fw.stop_requested());
  fw.stop();
  node.drain();
  CHECK(node.idled());
  CHECK_FALSE(node.armed());
}

TEST_CASE("GIVEN frames with unknown ids and truncated driver frames WHEN drained THEN each is counted and dropped") {
  platform::LoopbackHub hub;
  auto plant_port = hub.connect("plant");
  auto fw_port = hub.connect("fw");
  app::FirmwareApp fw(*fw_port, app::FirmwareAppParams{});
  hal::CanFrame unknown;
  unknown.id = 0x7F0;
  plant_port->send(unknown);
  hal::CanFrame truncated = od::encode(protocol::kLeftMotorNodeId, od::EncoderEstimates{5.0f, 5.0f});
  truncated.dlc = 3;
  plant_port->send(truncated);
  hal::CanFrame bad_sync;
  bad_sync.id = protocol::kSyncId;
  bad_sync.dlc = 1;
  plant_port->send(bad_sync);
  fw.drain();
  CHECK(fw.counters().unknown_frames == 1u);
  CHECK(fw.motors().malformed_frames() == 1u);
  CHECK(fw.counters().malformed_frames == 1u);
  const ControlOutput out = fw.step(hal::LoopTiming{}, false);
  CHECK(out.telemetry.mode == Mode::kBoot);
  CHECK_FALSE(out.actuator.enable);
}

namespace {

// The plant node, the firmware app and an operator's listener on one loopback bus, ticked
// in lockstep the way twip-plant and twip-fw run.
struct Stand {
  platform::LoopbackHub hub;
  std::unique_ptr<platform::LoopbackCanBus> plant_port = hub.connect("plant");
  std::unique_ptr<platform::LoopbackCanBus> fw_port = hub.connect("fw");
  std::unique_ptr<platform::LoopbackCanBus> listener = hub.connect("operator");
  sim::PlantBusNode node{*plant_port, sim::PlantBusNode::Params{}, sim::BusFaults{}, 1};
  app::FirmwareApp fw;
  uint32_t k = 0;
  protocol::TelemetryStatus status{};  // the latest status frame the listener saw
  protocol::TelemetryLink link{};      // the latest link frame
  bool status_seen = false;
  std::vector<protocol::ParamResponse> answers;  // parameter answers, in order

  explicit Stand(const app::FirmwareAppParams& params) : fw(*fw_port, params) {
    fw.start();
    node.drain();
  }

  // One tick; the operator's frame (if any) goes out before the SYNC.
  ControlOutput tick(const hal::CanFrame* operator_frame = nullptr) {
    if (operator_frame != nullptr) plant_port->send(*operator_frame);
    node.publish(k, upright_frame(static_cast<int32_t>(k)), true);
    uint32_t tick = 0;
    REQUIRE(fw.wait_sync(0, tick) == app::SyncWait::kSync);
    const ControlOutput out = fw.step(hal::LoopTiming{}, false);
    REQUIRE(node.wait_torques(0) == sim::PlantBusNode::Wait::kTorques);
    node.drain();  // an idle command follows its torque frame
    hal::CanFrame f;
    while (listener->receive(f, 0) == hal::CanResult::kOk) {
      if (f.id == protocol::kTelemetryLinkId) {
        const auto d = protocol::decode_telemetry_link(f);
        REQUIRE(d.ok());
        link = d.value;
      }
      if (f.id == protocol::kParamResponseId) {
        const auto d = protocol::decode_param_response(f);
        REQUIRE(d.ok());
        answers.push_back(d.value);
      }
      if (f.id != protocol::kTelemetryStatusId) continue;
      const auto d = protocol::decode_telemetry_status(f);
      REQUIRE(d.ok());
      status = d.value;
      status_seen = true;
    }
    ++k;
    return out;
  }
};

hal::CanFrame operator_frame(uint8_t counter, protocol::OperatorRequest r) {
  return protocol::encode_drive_command(protocol::DriveCommand{0.0f, 0.0f, r, counter});
}

// Ticks without an operator until the loop says a press arms (the IMU calibration, ~2 s).
ControlOutput until_ready(Stand& st) {
  ControlOutput out;
  for (int i = 0; i < 3000 && !out.telemetry.arm_ready; ++i) out = st.tick();
  REQUIRE(out.telemetry.mode == Mode::kStandby);
  REQUIRE(out.telemetry.arm_ready);
  return out;
}

}  // namespace

TEST_CASE("GIVEN power-up with no operator WHEN 2.1 s of ticks run THEN the loop waits in STANDBY, every torque the drivers hold is zero, and the status says ready once the IMU calibration is done") {
  Stand st(app::FirmwareAppParams{});
  ControlOutput out;
  int ready_at = -1;
  for (int i = 0; i < 2100; ++i) {
    out = st.tick();
    if (ready_at < 0 && out.telemetry.arm_ready) ready_at = i;
    REQUIRE_FALSE(out.actuator.enable);
    REQUIRE(st.node.motor_torque_nm()[0] == 0.0f);
    REQUIRE(st.node.motor_torque_nm()[1] == 0.0f);
  }
  CHECK(out.telemetry.mode == Mode::kStandby);
  CHECK(ready_at == 1999);  // two 1 s windows of still IMU samples from the first tick
  CHECK(st.status.arm_ready);
  CHECK_FALSE(st.status.link_fresh);
}

TEST_CASE("GIVEN STANDBY WHEN the operator presses arm in a drive frame THEN that tick balances; WHEN e-stop THEN that very tick has zero torque and both drivers go idle") {
  Stand st(app::FirmwareAppParams{});
  ControlOutput out = until_ready(st);
  const hal::CanFrame arm = operator_frame(0, protocol::OperatorRequest::kArm);
  out = st.tick(&arm);
  CHECK(out.telemetry.mode == Mode::kBalance);
  CHECK(out.actuator.enable);
  for (uint8_t c = 1; c < 10; ++c) {
    const hal::CanFrame held = operator_frame(c, protocol::OperatorRequest::kArm);
    out = st.tick(&held);
    REQUIRE(out.actuator.enable);
  }
  CHECK(st.node.armed());
  const hal::CanFrame estop = operator_frame(10, protocol::OperatorRequest::kEstop);
  out = st.tick(&estop);
  CHECK(out.telemetry.mode == Mode::kFault);
  CHECK(out.telemetry.fault == FaultCode::kEstop);
  CHECK_FALSE(out.actuator.enable);
  CHECK(st.node.motor_torque_nm()[0] == 0.0f);
  CHECK(st.node.motor_torque_nm()[1] == 0.0f);
  CHECK(st.node.idled());
  CHECK(st.fw.link().counters().applied == 11u);
}

TEST_CASE("GIVEN e-stop latched WHEN reset, released and arm pressed THEN the drivers are back in closed loop and the robot balances") {
  Stand st(app::FirmwareAppParams{});
  until_ready(st);
  uint8_t n = 0;
  const auto send = [&](protocol::OperatorRequest r) {
    const hal::CanFrame f = operator_frame(n, r);
    n = static_cast<uint8_t>((n + 1) % 16);
    return st.tick(&f);
  };
  send(protocol::OperatorRequest::kEstop);
  REQUIRE(st.node.idled());
  CHECK(send(protocol::OperatorRequest::kReset).telemetry.mode == Mode::kStandby);
  st.node.drain();
  CHECK(st.node.armed());
  CHECK_FALSE(send(protocol::OperatorRequest::kArm).actuator.enable);  // reset -> arm is no press
  send(protocol::OperatorRequest::kNone);
  CHECK(send(protocol::OperatorRequest::kArm).telemetry.mode == Mode::kBalance);
}

TEST_CASE("GIVEN bad drive frames WHEN taken THEN they are counted by reason, shown in the link frame, and never arm") {
  Stand st(app::FirmwareAppParams{});
  until_ready(st);
  hal::CanFrame bad = operator_frame(0, protocol::OperatorRequest::kArm);
  bad.data[7] ^= 0xFF;
  CHECK_FALSE(st.tick(&bad).actuator.enable);
  const hal::CanFrame fast = protocol::encode_drive_command(
      protocol::DriveCommand{2.5f, 0.0f, protocol::OperatorRequest::kArm, 0});
  CHECK_FALSE(st.tick(&fast).actuator.enable);
  CHECK(st.fw.link().counters().bad_checksum == 1u);
  CHECK(st.fw.link().counters().out_of_range == 1u);
  CHECK(st.fw.counters().unknown_frames == 0u);
  // THEN the next telemetry set (every 10 ticks) carries the counts
  for (int i = 0; i < 10; ++i) st.tick();
  CHECK(st.link.bad_checksum == 1u);
  CHECK(st.link.out_of_range == 1u);
  CHECK(st.link.skipped_counter == 0u);
}

TEST_CASE("GIVEN parameters that fail validation WHEN run and armed THEN the app never runs the loop, never arms the drivers, and names the bad part in its status") {
  app::FirmwareAppParams bad;
  bad.loop.dt_s = 0.0f;
  REQUIRE(bad.validate() != nullptr);
  Stand st(bad);
  CHECK(std::string(st.fw.config_error()) == "loop");
  CHECK_FALSE(st.node.armed());  // start() did not put the drivers in closed loop
  for (int i = 0; i < 2100; ++i) st.tick();  // past the IMU calibration a valid set would pass
  const hal::CanFrame none = operator_frame(0, protocol::OperatorRequest::kNone);
  st.tick(&none);
  const hal::CanFrame arm = operator_frame(1, protocol::OperatorRequest::kArm);
  const ControlOutput out = st.tick(&arm);
  CHECK(out.telemetry.mode == Mode::kFault);
  CHECK(out.telemetry.fault == FaultCode::kConfigInvalid);
  CHECK_FALSE(out.actuator.enable);
  CHECK(st.node.motor_torque_nm()[0] == 0.0f);
  REQUIRE(st.status_seen);
  CHECK(st.status.config_error == 1);  // 1 = loop
}

TEST_CASE("GIVEN the robot driven by drive frames WHEN the frames stop THEN the speed reference ramps to zero, it keeps balancing, and a returning held arm does not matter") {
  app::FirmwareAppParams params;
  params.drive.reference = ReferenceMode::kRemote;
  Stand st(params);
  until_ready(st);
  uint8_t n = 0;
  const auto frame = [&](protocol::OperatorRequest r, float speed) {
    const hal::CanFrame f = protocol::encode_drive_command(protocol::DriveCommand{speed, 0.0f, r, n});
    n = static_cast<uint8_t>((n + 1) % 16);
    return f;
  };
  hal::CanFrame f = frame(protocol::OperatorRequest::kArm, 0.0f);
  REQUIRE(st.tick(&f).telemetry.mode == Mode::kBalance);
  ControlOutput out;
  // WHEN driven at 0.4 m/s, a frame every 20 ticks (50 Hz), for 1 s
  for (int i = 0; i < 1000; ++i) {
    if (i % 20 == 0) {
      f = frame(protocol::OperatorRequest::kArm, 0.4f);
      out = st.tick(&f);
    } else {
      out = st.tick();
    }
  }
  CHECK(out.telemetry.vel_ref_mps == doctest::Approx(0.4f).epsilon(1e-3));
  CHECK(st.fw.link().counters().skipped_counter == 0u);
  // WHEN the frames stop (the last one 19 ticks ago): 0.3 s after it at speed, then a ramp
  // to 0 at 1 m/s^2 (0.4 s)
  int ticks = 0;
  while (out.telemetry.vel_ref_mps > 0.0f && ticks < 2000) {
    out = st.tick();
    REQUIRE(out.telemetry.mode == Mode::kBalance);
    ++ticks;
  }
  CHECK(ticks >= 300 + 400 - 19 - 2);
  CHECK(ticks <= 300 + 400 - 19 + 2);
  CHECK_FALSE(st.fw.link().fresh());
  // AND frames coming back with the arm still held change nothing but the speed
  f = frame(protocol::OperatorRequest::kArm, 0.0f);
  CHECK(st.tick(&f).telemetry.mode == Mode::kBalance);
}

TEST_CASE("GIVEN the app serving parameters WHEN a host commits a set in STANDBY THEN that tick runs it (the loop starts over in BOOT, the drivers armed again); WHEN balancing THEN a set is refused and changes nothing") {
  FakeFlash flash(2, 256);
  config::FirmwareConfig defaults;
  config::ParamServer server(flash, defaults);
  REQUIRE(server.boot() == config::StoreSource::kDefaults);
  Stand st(app::with_settings(app::FirmwareAppParams{}, server.booted()));
  st.fw.serve_params(server);
  until_ready(st);
  const auto tilt = static_cast<uint16_t>(config::field_index("supervisor.tilt_limit"));
  const auto request = [&](protocol::ParamOp op, uint8_t seq, uint16_t index, float value) {
    st.listener->send(protocol::encode_param_request({op, seq, index, value}));
  };
  // WHEN set + commit arrive in STANDBY
  request(protocol::ParamOp::kSet, 1, tilt, 0.7f);
  request(protocol::ParamOp::kCommit, 2, 0, 0.0f);
  REQUIRE(st.fw.params().loop.supervisor.tilt_limit_rad == 0.8f);
  const ControlOutput applied = st.tick();
  REQUIRE(st.answers.size() == 2);
  CHECK(st.answers[0].reason == protocol::ParamReason::kOk);
  CHECK(st.answers[1].reason == protocol::ParamReason::kOk);
  CHECK(st.answers[1].seq == 2);
  CHECK(server.running().tilt_limit_rad == 0.7f);
  // THEN that tick runs the new set, from BOOT, with zero torque
  CHECK(applied.telemetry.mode == Mode::kBoot);
  CHECK_FALSE(applied.actuator.enable);
  CHECK(st.fw.params().loop.supervisor.tilt_limit_rad == 0.7f);
  CHECK(st.fw.counters().params_applied == 1u);
  CHECK_FALSE(server.unapplied());
  st.node.drain();
  CHECK(st.node.armed());  // the drivers back in closed loop
  // AND the BOOT ticks of the rebuilt loop still take a save (they count as STANDBY)
  st.answers.clear();
  request(protocol::ParamOp::kSave, 5, 0, 0.0f);
  CHECK(st.tick().telemetry.mode == Mode::kBoot);
  REQUIRE(st.answers.size() == 1);
  CHECK(st.answers[0].reason == protocol::ParamReason::kOk);
  for (int i = 0; i < 10; ++i) st.tick();  // a status frame
  CHECK_FALSE(st.status.params_unapplied);
  CHECK(st.status.config_source == 0);
  // AND the IMU calibration runs again before the robot may arm
  until_ready(st);
  // WHEN the robot balances and a set arrives
  const hal::CanFrame arm = operator_frame(0, protocol::OperatorRequest::kArm);
  REQUIRE(st.tick(&arm).telemetry.mode == Mode::kBalance);
  st.answers.clear();
  request(protocol::ParamOp::kSet, 3, tilt, 0.5f);
  request(protocol::ParamOp::kGet, 4, tilt, 0.0f);
  const hal::CanFrame held = operator_frame(1, protocol::OperatorRequest::kArm);
  st.tick(&held);
  REQUIRE(st.answers.size() == 2);
  CHECK(st.answers[0].reason == protocol::ParamReason::kNotInStandby);
  CHECK(st.answers[0].value == 0.7f);  // the running value, unchanged
  CHECK(st.answers[1].reason == protocol::ParamReason::kOk);
  CHECK(st.answers[1].value == 0.7f);
  CHECK(server.running().tilt_limit_rad == 0.7f);
  CHECK(st.fw.params().loop.supervisor.tilt_limit_rad == 0.7f);
  CHECK(st.fw.counters().params_applied == 1u);
  CHECK(st.fw.counters().unknown_frames == 0u);
  CHECK(st.fw.counters().param_answers_lost == 0u);
  // the plant node takes the firmware's 5 answers; the operator's 5 requests are not its frames
  CHECK(st.node.counters().unknown_frames == 5u);
}

TEST_CASE("GIVEN the app without a parameter server WHEN a parameter request arrives THEN it is counted as unknown and not answered") {
  Stand st(app::FirmwareAppParams{});
  st.listener->send(protocol::encode_param_request({protocol::ParamOp::kInfo, 1, 0, 0.0f}));
  st.tick();
  CHECK(st.answers.empty());
  CHECK(st.fw.counters().unknown_frames == 1u);
}

TEST_CASE("GIVEN a parameter set WHEN turned into the app's Params and read back THEN every setting is the set's (durations to the tick); what the table does not hold stays the base's") {
  config::FirmwareConfig c;
  c.robot.m_b *= 1.2f;
  c.gains = config::derived_gains_keeping_lqr(c);
  c.controller = ControllerKind::kLqr;
  c.motor[0].encoder_cpr = 4096;
  c.motor[1].encoder_cpr = 4096;
  c.torque_limit_nm = 12.5f;
  c.tilt_limit_rad = 0.6f;
  c.heartbeat_timeout_s = 0.25f;
  c.imu_height_m = 0.12f;
  REQUIRE(config::validate(c) == nullptr);
  app::FirmwareAppParams base;
  base.drive.reference = ReferenceMode::kPosition;
  base.drive.target_pos_m = 2.5f;
  base.motors.generation = protocol::odrive::Generation::k05;
  base.telemetry.trace = true;
  const app::FirmwareAppParams p = app::with_settings(base, c);
  CHECK(p.validate() == nullptr);
  const config::FirmwareConfig back = app::settings_of(p);
  for (const config::ParamField& f : config::param_fields()) {
    CAPTURE(f.name);
    if (std::string(f.unit) == "s" && std::string(f.name) != "supervisor.disarm_hold") {
      CHECK(std::abs(f.get(back) - f.get(c)) <= 0.5f * p.loop.dt_s);  // counted in ticks
    } else {
      CHECK(f.get(back) == f.get(c));
    }
  }
  // AND read back once more it is a fixed point
  CHECK(config::ParamServer::same(app::settings_of(app::with_settings(base, back)), back));
  CHECK(p.drive.controller == ControllerKind::kLqr);
  CHECK(p.drive.reference == ReferenceMode::kPosition);
  CHECK(p.drive.target_pos_m == 2.5f);
  CHECK(p.motors.generation == protocol::odrive::Generation::k05);
  CHECK(p.telemetry.trace);
  CHECK(p.loop.odometry.counts_per_rev == 4096);
}
