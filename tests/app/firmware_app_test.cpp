// FirmwareApp and its bus parts (CanImu, CanSimpleMotors' accept/collect) against the
// plant's bus node on an in-process loopback bus.
#include <doctest/doctest.h>

#include "firmware/app/can_imu.hpp"
#include "firmware/app/firmware_app.hpp"
#include "firmware/loop/sensor_scaling.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/imu_frames.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "platform/linux/loopback_can_bus.hpp"
#include "sim_host/bus/plant_bus_node.hpp"

using namespace twip;
namespace od = twip::protocol::odrive;

namespace {

SensorFrame upright_frame(int32_t count) {
  SensorFrame f;
  f.imu.gyro_radps = {gyro_from_raw(3), gyro_from_raw(-7), gyro_from_raw(0)};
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
  hal::CanFrame truncated = od::encode(protocol::kLeftMotorNodeId, od::EncoderCount{5, 5});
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
