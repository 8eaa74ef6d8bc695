// The firmware app's checks against bus faults (README "Faults"): implausible IMU samples,
// encoder jumps, a driver that leaves closed loop unasked, and stale or overtaken IMU samples.
#include <doctest/doctest.h>

#include "firmware/app/can_imu.hpp"
#include "firmware/app/cansimple_motors.hpp"
#include "firmware/app/encoder_monitor.hpp"
#include "firmware/app/imu_plausibility.hpp"
#include "firmware/loop/sensor_scaling.hpp"
#include "firmware/protocol/imu_frames.hpp"
#include "firmware/protocol/motor_mapping.hpp"
#include "platform/linux/loopback_can_bus.hpp"

using namespace twip;

namespace {

ImuSample imu(float gyro_y, float accel_x) {
  ImuSample s;
  s.gyro_radps = {0.01f, gyro_y, -0.02f};
  s.accel_mps2 = {accel_x, 0.1f, 9.8f};
  s.fresh = true;
  return s;
}

void feed(app::CanImu& imu, const protocol::ImuRaw& raw) {
  imu.accept(protocol::encode_imu_gyro(raw));
  imu.accept(protocol::encode_imu_accel(raw));
}

protocol::ImuRaw raw_sample(uint16_t seq, int16_t gyro) {
  protocol::ImuRaw r;
  r.gyro = {gyro, 2, 3};
  r.accel = {4, 5, 5460};
  r.sequence = seq;
  return r;
}

}  // namespace

TEST_CASE("GIVEN accepted IMU samples WHEN one jumps by more than the step limit THEN it is not fresh, counted, and the next plausible one is used; a level held past reanchor_samples becomes the reference") {
  app::ImuPlausibility check(app::ImuPlausibility::Params{});
  CHECK(check.check(imu(0.1f, 0.2f)).fresh);
  CHECK(check.check(imu(0.15f, 0.3f)).fresh);
  // WHEN the pitch rate jumps by 2 rad/s (limit 0.5 rad/s)
  CHECK_FALSE(check.check(imu(2.15f, 0.3f)).fresh);
  CHECK(check.jump_samples() == 1u);
  // THEN a sample near the last accepted one is used again
  CHECK(check.check(imu(0.2f, 0.3f)).fresh);
  // AND an accel jump of 250 m/s^2 (limit 200) is rejected too
  CHECK_FALSE(check.check(imu(0.2f, 250.3f)).fresh);
  CHECK(check.check(imu(0.2f, 0.3f)).fresh);
  // BUT the 61 m/s^2 steps of a wheel's impacts in paper-piecewise's valley are motion, accepted
  CHECK(check.check(imu(0.2f, 61.3f)).fresh);
  CHECK(check.check(imu(0.2f, 0.3f)).fresh);
  // WHEN a new level holds: 10 rejections in a row, then it is the reference
  int rejected = 0;
  // (with the noise of a live sensor: an exactly repeated sample would be stuck)
  for (int i = 0; i < 12; ++i) rejected += check.check(imu(5.0f + static_cast<float>(i % 2) * gyro_from_raw(1), 0.3f)).fresh ? 0 : 1;
  CHECK(rejected == 10);
  // AND a sample that is not fresh passes through untouched
  ImuSample stale = imu(100.0f, 0.0f);
  stale.fresh = false;
  CHECK_FALSE(check.check(stale).fresh);
}

TEST_CASE("GIVEN accepted IMU samples WHEN the roll or yaw rate steps by 0.8 rad/s THEN it is accepted (a wheel dropping off a bump), a 0.8 rad/s pitch-rate step or a 1.2 rad/s yaw step is not") {
  app::ImuPlausibility check(app::ImuPlausibility::Params{});
  ImuSample s = imu(0.1f, 0.2f);
  CHECK(check.check(s).fresh);
  // WHEN the yaw rate steps by 0.8 rad/s (roll/yaw limit 1.0)
  s.gyro_radps[2] += 0.8f;
  CHECK(check.check(s).fresh);
  // AND the roll rate by 0.8 rad/s
  s.gyro_radps[0] += 0.8f;
  CHECK(check.check(s).fresh);
  // THEN nothing was refused
  CHECK(check.jump_samples() == 0u);
  // BUT the same 0.8 rad/s step on the pitch axis (limit 0.5) is refused
  ImuSample pitch = s;
  pitch.gyro_radps[1] += 0.8f;
  CHECK_FALSE(check.check(pitch).fresh);
  // AND a yaw step past 1.0 rad/s is refused
  ImuSample yaw = s;
  yaw.gyro_radps[2] += 1.2f;
  CHECK_FALSE(check.check(yaw).fresh);
  CHECK(check.jump_samples() == 2u);
}

TEST_CASE("GIVEN an IMU WHEN a sample repeats all six values THEN two repeats are used and from the third none is fresh until the values move") {
  app::ImuPlausibility check(app::ImuPlausibility::Params{});
  CHECK(check.check(imu(0.1f, 0.2f)).fresh);
  for (int i = 0; i < 2; ++i) CHECK(check.check(imu(0.1f, 0.2f)).fresh);
  CHECK_FALSE(check.check(imu(0.1f, 0.2f)).fresh);
  CHECK_FALSE(check.check(imu(0.1f, 0.2f)).fresh);
  CHECK(check.stuck_samples() == 2u);
  // THEN one LSB of change is a live sensor again
  CHECK(check.check(imu(0.1f + gyro_from_raw(1), 0.2f)).fresh);
  CHECK(check.stuck_samples() == 2u);
}

TEST_CASE("GIVEN a CAN IMU WHEN a sample repeats all six values THEN CanImu still delivers it (the stuck check is ImuPlausibility's, for every IMU)") {
  app::CanImu imu;
  for (uint16_t seq = 1; seq <= 5; ++seq) {
    feed(imu, raw_sample(seq, 10));
    CHECK(imu.read().fresh);
  }
}

TEST_CASE("GIVEN a CAN IMU WHEN a sample arrives after a newer one (overtaken or duplicated) THEN it is not used and counted") {
  app::CanImu imu;
  feed(imu, raw_sample(10, 1));
  CHECK(imu.read().fresh);
  feed(imu, raw_sample(9, 2));
  CHECK_FALSE(imu.read().fresh);
  CHECK(imu.old_samples() == 1u);
  feed(imu, raw_sample(10, 3));  // the same sequence again
  CHECK_FALSE(imu.read().fresh);
  CHECK(imu.old_samples() == 2u);
  // AND the 16-bit sequence wraps: 0 follows 65535
  feed(imu, raw_sample(65535, 4));
  imu.read();
  app::CanImu wrap;
  feed(wrap, raw_sample(65535, 4));
  CHECK(wrap.read().fresh);
  feed(wrap, raw_sample(0, 5));
  CHECK(wrap.read().fresh);
}

TEST_CASE("GIVEN wheel samples moving with their velocity WHEN a count jumps THEN that wheel's sample is a driver fault on that tick only; a count wrapping past int32 is no jump") {
  app::EncoderMonitor::Params p;  // 8192 counts a turn, 1 ms, 0.05 rad (65 counts)
  app::EncoderMonitor m(p);
  std::array<WheelSample, kWheelCount> w{};
  const float rate = 2.0f;  // rad/s: 2.6 counts a tick
  int32_t left = 2147483647 - 20, right = 0;
  for (int k = 0; k < 20; ++k) {
    left = static_cast<int32_t>(static_cast<uint32_t>(left) + 3u);  // crosses INT32_MAX
    right += 3;
    w[0] = {left, rate, true, false};
    w[1] = {right, rate, true, false};
    m.check(w);
    CHECK_FALSE(w[0].driver_fault);
    CHECK_FALSE(w[1].driver_fault);
  }
  // WHEN the right count jumps by 100
  right += 103;
  w[1] = {right, rate, true, false};
  m.check(w);
  CHECK(w[1].driver_fault);
  CHECK(m.jumps() == 1u);
  // THEN the next sample from there is fine again
  right += 3;
  w[1] = {right, rate, true, false};
  m.check(w);
  CHECK_FALSE(w[1].driver_fault);
  // AND ticks without a sample, or skipped (lockstep SYNC gap), count as time
  m.skip_ticks(10);
  right += 33;
  w[1] = {right, rate, true, false};
  m.check(w);
  CHECK_FALSE(w[1].driver_fault);
}

TEST_CASE("GIVEN both drivers in closed loop WHEN one's heartbeat reports idle unasked THEN that wheel is a driver fault until the drivers are idled or armed again") {
  platform::LoopbackHub hub;
  auto port = hub.connect("fw");
  app::CanSimpleMotorsParams params;
  app::CanSimpleMotors<hal::CanBus> motors(*port, params);
  motors.arm();
  namespace od = protocol::odrive;
  auto beat = [&](size_t w, od::AxisState state) {
    od::Heartbeat hb;
    hb.axis_state = state;
    motors.accept(od::encode(params.motor[w].node_id, hb, params.generation));
  };
  // A heartbeat before the driver is in closed loop is no fault (it is still starting)
  beat(0, od::AxisState::kIdle);
  beat(1, od::AxisState::kIdle);
  CHECK_FALSE(motors.collect()[0].driver_fault);
  beat(0, od::AxisState::kClosedLoopControl);
  beat(1, od::AxisState::kClosedLoopControl);
  CHECK_FALSE(motors.collect()[0].driver_fault);
  CHECK(motors.closed_loop_beats() == 2u);
  // WHEN the right driver reboots: its heartbeat shows idle
  beat(1, od::AxisState::kIdle);
  auto s = motors.collect();
  CHECK(s[1].driver_fault);
  CHECK_FALSE(s[0].driver_fault);
  CHECK(motors.left_closed_loop(1));
  // THEN idling the drivers (FAULT) clears it
  motors.idle();
  CHECK_FALSE(motors.collect()[1].driver_fault);
}
