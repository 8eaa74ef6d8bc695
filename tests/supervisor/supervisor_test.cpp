#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/supervisor/supervisor.hpp"

using twip::ActuatorCommand;
using twip::FaultCode;
using twip::Mode;
using twip::ModeRequest;
using twip::SensorFrame;
using twip::Supervisor;

namespace {

constexpr std::array<float, 2> kTorque{3.0f, -2.0f};

// An upright robot at rest with every sensor delivering a new sample this tick.
SensorFrame fresh_frame() {
  SensorFrame f;
  f.imu.accel_mps2 = {0.0f, 0.0f, 9.8f};
  f.imu.fresh = true;
  for (auto& w : f.wheel) w.fresh = true;
  return f;
}

// One tick as the ControlLoop runs it: update, then gate a nonzero controller torque.
ActuatorCommand tick(Supervisor& s, const SensorFrame& f, float theta_b = 0.0f,
                     ModeRequest r = ModeRequest::kNone, std::array<float, 2> torque = kTorque,
                     float demand = kTorque[0] + kTorque[1]) {
  Supervisor::Input in;
  in.theta_b_rad = theta_b;
  in.reference_at_rest = true;
  in.imu_calibrated = true;
  s.update(f, in, r);
  return s.gate(torque, demand);
}

void boot(Supervisor& s) {
  for (uint32_t i = 0; i < s.boot_fresh_ticks(); ++i) tick(s, fresh_frame());
  REQUIRE(s.mode() == Mode::kStandby);
}

void balance(Supervisor& s) {
  boot(s);
  tick(s, fresh_frame(), 0.0f, ModeRequest::kArm);
  REQUIRE(s.mode() == Mode::kBalance);
}

bool torque_off(const ActuatorCommand& c) {
  return !c.enable && c.torque_nm[0] == 0.0f && c.torque_nm[1] == 0.0f;
}

}  // namespace

TEST_CASE("BOOT becomes STANDBY after boot_fresh_s (10 ticks at 1 kHz) of healthy ticks and a stale tick restarts the count") {
  Supervisor s;
  const uint32_t n = s.boot_fresh_ticks();
  // GIVEN n-1 fresh ticks, one tick with the right encoder silent, then n-1 fresh ticks
  for (uint32_t i = 0; i + 1 < n; ++i) CHECK(torque_off(tick(s, fresh_frame())));
  SensorFrame gap = fresh_frame();
  gap.wheel[1].fresh = false;
  tick(s, gap);
  for (uint32_t i = 0; i + 1 < n; ++i) tick(s, fresh_frame());
  // THEN it is still booting, with no torque; one more fresh tick completes the boot
  CHECK(s.mode() == Mode::kBoot);
  CHECK(torque_off(tick(s, fresh_frame())));
  CHECK(s.mode() == Mode::kStandby);
}

TEST_CASE("BOOT waits for late sensors instead of faulting, and ignores a balance request") {
  Supervisor s;
  SensorFrame silent;  // nothing fresh
  for (int i = 0; i < 100; ++i) CHECK(torque_off(tick(s, silent, 0.0f, ModeRequest::kArm)));
  CHECK(s.mode() == Mode::kBoot);
  CHECK(s.fault() == FaultCode::kNone);
}

TEST_CASE("STANDBY holds the torque off and enters BALANCE only on an arm press, fresh, near upright and still") {
  Supervisor s;
  boot(s);
  // WHEN no request is made THEN the torque stays off
  CHECK(torque_off(tick(s, fresh_frame(), 0.1f)));
  CHECK(s.mode() == Mode::kStandby);
  CHECK(s.arm_ready());
  // WHEN arm is pressed beyond the entry angle THEN it is refused
  CHECK(torque_off(tick(s, fresh_frame(), -0.26f, ModeRequest::kArm)));
  CHECK(s.mode() == Mode::kStandby);
  tick(s, fresh_frame());  // released
  // WHEN arm is pressed while an encoder sample is late this tick THEN it is refused
  SensorFrame late = fresh_frame();
  late.wheel[0].fresh = false;
  CHECK(torque_off(tick(s, late, 0.0f, ModeRequest::kArm)));
  CHECK(s.mode() == Mode::kStandby);
  tick(s, fresh_frame());
  // WHEN arm is pressed at the paper's 0.2 rad release THEN the controller's torque passes
  const ActuatorCommand c = tick(s, fresh_frame(), 0.2f, ModeRequest::kArm);
  CHECK(s.mode() == Mode::kBalance);
  CHECK(c.enable);
  CHECK(c.torque_nm == kTorque);
}

TEST_CASE("an arm press is refused while the body swings or the wheels roll (limits in Params)") {
  Supervisor s;
  boot(s);
  const auto press = [&](float dtheta_b, float speed) {
    Supervisor::Input in;
    in.dtheta_b_radps = dtheta_b;
    in.speed_mps = speed;
    in.imu_calibrated = true;
    s.update(fresh_frame(), in, ModeRequest::kNone);
    s.update(fresh_frame(), in, ModeRequest::kArm);
    return s.mode();
  };
  const float rate = s.params().arm_max_pitch_rate_radps;
  const float speed = s.params().arm_max_speed_mps;
  CHECK(press(1.01f * rate, 0.0f) == Mode::kStandby);
  CHECK(press(0.0f, -1.01f * speed) == Mode::kStandby);
  CHECK(press(0.99f * rate, 0.99f * speed) == Mode::kBalance);
}

TEST_CASE("GIVEN an upright, still robot in STANDBY WHEN the IMU calibration has not passed THEN it is not ready "
          "and a press is refused; once calibrated a new press arms, and losing calibration never ends BALANCE") {
  Supervisor s;
  boot(s);
  Supervisor::Input uncalibrated;
  s.update(fresh_frame(), uncalibrated, ModeRequest::kNone);
  CHECK_FALSE(s.arm_ready());
  s.update(fresh_frame(), uncalibrated, ModeRequest::kArm);
  CHECK(s.mode() == Mode::kStandby);
  Supervisor::Input calibrated;
  calibrated.imu_calibrated = true;
  s.update(fresh_frame(), calibrated, ModeRequest::kNone);
  CHECK(s.arm_ready());
  s.update(fresh_frame(), calibrated, ModeRequest::kArm);
  REQUIRE(s.mode() == Mode::kBalance);
  for (int i = 0; i < 100; ++i) s.update(fresh_frame(), uncalibrated, ModeRequest::kNone);
  CHECK(s.mode() == Mode::kBalance);
}

TEST_CASE("a held arm is one press: a press refused, then the robot set upright, does not arm by itself") {
  Supervisor s;
  boot(s);
  tick(s, fresh_frame(), 0.4f, ModeRequest::kArm);  // lying on its stand: refused
  for (int i = 0; i < 100; ++i) CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kArm)));
  CHECK(s.mode() == Mode::kStandby);
  CHECK_FALSE(s.arm_ready());
  // WHEN released and pressed again THEN it arms
  tick(s, fresh_frame());
  CHECK(s.arm_ready());
  tick(s, fresh_frame(), 0.0f, ModeRequest::kArm);
  CHECK(s.mode() == Mode::kBalance);
}

TEST_CASE("an arm held through boot is not a press: power-up with the button down stays in STANDBY") {
  Supervisor s;
  for (int i = 0; i < 200; ++i) CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kArm)));
  CHECK(s.mode() == Mode::kStandby);
}

TEST_CASE("a disarm while balancing waits for the reference at rest, holds disarm_hold_s, then turns the torque off") {
  Supervisor::Params p;
  p.dt_s = 0.001f;
  p.disarm_hold_s = 0.05f;  // 50 ticks
  Supervisor s(p);
  balance(s);
  Supervisor::Input moving;
  moving.reference_at_rest = false;
  // WHEN disarm is pressed while the reference still moves THEN the robot keeps balancing
  s.update(fresh_frame(), moving, ModeRequest::kDisarm);
  CHECK(s.disarming());
  for (int i = 0; i < 200; ++i) {
    s.update(fresh_frame(), moving, ModeRequest::kNone);
    REQUIRE(s.gate(kTorque, 1.0f).enable);
  }
  // WHEN the reference is at rest THEN torque stays on for 50 ticks, then goes off
  Supervisor::Input rest;
  rest.reference_at_rest = true;
  for (int i = 0; i < 49; ++i) {
    s.update(fresh_frame(), rest, ModeRequest::kNone);
    REQUIRE(s.gate(kTorque, 1.0f).enable);
  }
  s.update(fresh_frame(), rest, ModeRequest::kNone);
  CHECK(torque_off(s.gate(kTorque, 1.0f)));
  CHECK(s.mode() == Mode::kStandby);
  CHECK(s.fault() == FaultCode::kNone);
  CHECK_FALSE(s.disarming());
}

TEST_CASE("the radio-glitch failure: arm held, a glitch read as disarm, arm still held does not re-arm nor loop") {
  Supervisor::Params p;
  p.disarm_hold_s = 0.0f;
  Supervisor s(p);
  boot(s);
  tick(s, fresh_frame(), 0.0f, ModeRequest::kArm);
  REQUIRE(s.mode() == Mode::kBalance);
  for (int i = 0; i < 10; ++i) tick(s, fresh_frame(), 0.0f, ModeRequest::kArm);
  // WHEN one frame reads as disarm THEN the robot disarms (torque off once at rest)
  tick(s, fresh_frame(), 0.0f, ModeRequest::kDisarm);
  tick(s, fresh_frame(), 0.0f, ModeRequest::kArm);
  REQUIRE(s.mode() == Mode::kStandby);
  // AND the still-held arm, with more glitches, never brings the torque back
  for (int i = 0; i < 1000; ++i) {
    const ModeRequest r = i % 50 == 7 ? ModeRequest::kDisarm : ModeRequest::kArm;
    CHECK(torque_off(tick(s, fresh_frame(), 0.0f, r)));
  }
  CHECK(s.mode() == Mode::kStandby);
}

TEST_CASE("e-stop from every mode: torque zero in the tick that sees it, latched as kEstop, reset then a new press") {
  // BOOT
  Supervisor s;
  CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kEstop)));
  CHECK(s.fault() == FaultCode::kEstop);
  // STANDBY
  s.reset();
  boot(s);
  CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kEstop)));
  CHECK(s.fault() == FaultCode::kEstop);
  // BALANCE, disarming included
  s.reset();
  balance(s);
  tick(s, fresh_frame(), 0.0f, ModeRequest::kDisarm);
  CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kEstop)));
  CHECK(s.mode() == Mode::kFault);
  CHECK(s.fault() == FaultCode::kEstop);
  // WHEN the e-stop is released and arm pressed THEN nothing: FAULT needs a reset
  tick(s, fresh_frame());
  for (int i = 0; i < 10; ++i) CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kArm)));
  CHECK(s.mode() == Mode::kFault);
  // WHEN reset THEN STANDBY; an arm held from before the reset does not arm; a new press does
  CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kReset)));
  CHECK(s.mode() == Mode::kStandby);
  CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kArm)));
  CHECK(s.mode() == Mode::kStandby);
  tick(s, fresh_frame());
  tick(s, fresh_frame(), 0.0f, ModeRequest::kArm);
  CHECK(s.mode() == Mode::kBalance);
}

TEST_CASE("an e-stop in FAULT keeps the first cause") {
  Supervisor s;
  balance(s);
  tick(s, fresh_frame(), 0.9f);
  REQUIRE(s.fault() == FaultCode::kTilt);
  tick(s, fresh_frame(), 0.0f, ModeRequest::kEstop);
  CHECK(s.fault() == FaultCode::kTilt);
}

TEST_CASE("every fault path in BALANCE zeroes the torque in the tick that sees the cause") {
  struct Case {
    const char* name;
    FaultCode code;
    void (*spoil)(SensorFrame&);
    float theta_b;
  };
  const Case cases[] = {
      {"tilt beyond the limit", FaultCode::kTilt, [](SensorFrame&) {}, -0.81f},
      {"NaN gyro", FaultCode::kNonFiniteInput, [](SensorFrame& f) { f.imu.gyro_radps[1] = NAN; }, 0.0f},
      {"infinite accel", FaultCode::kNonFiniteInput, [](SensorFrame& f) { f.imu.accel_mps2[0] = INFINITY; }, 0.0f},
      {"NaN wheel velocity", FaultCode::kNonFiniteInput, [](SensorFrame& f) { f.wheel[1].velocity_radps = NAN; }, 0.0f},
      {"NaN pitch estimate", FaultCode::kNonFiniteInput, [](SensorFrame&) {}, NAN},
      {"left motor driver error", FaultCode::kMotorDriver, [](SensorFrame& f) { f.wheel[0].driver_fault = true; }, 0.0f},
      {"right motor driver error", FaultCode::kMotorDriver, [](SensorFrame& f) { f.wheel[1].driver_fault = true; }, 0.0f},
  };
  for (const Case& k : cases) {
    CAPTURE(k.name);
    Supervisor s;
    balance(s);
    SensorFrame f = fresh_frame();
    k.spoil(f);
    CHECK(torque_off(tick(s, f, k.theta_b)));
    CHECK(s.mode() == Mode::kFault);
    CHECK(s.fault() == k.code);
  }
}

TEST_CASE("a stale IMU or encoder faults on the tick after max_stale_s (5 ticks at 1 kHz) of silent ticks") {
  for (int sensor = 0; sensor < 3; ++sensor) {
    CAPTURE(sensor);
    Supervisor s;
    balance(s);
    SensorFrame f = fresh_frame();
    if (sensor == 0) f.imu.fresh = false; else f.wheel[sensor - 1].fresh = false;
    // GIVEN exactly max_stale_s of silent ticks THEN it keeps balancing
    for (uint32_t i = 0; i < s.max_stale_ticks(); ++i) CHECK(tick(s, f).enable);
    CHECK(s.mode() == Mode::kBalance);
    // WHEN one more passes THEN that tick's torque is zero and the fault names the sensor
    CHECK(torque_off(tick(s, f)));
    CHECK(s.fault() == (sensor == 0 ? FaultCode::kImuStale : FaultCode::kEncoderStale));
  }
}

TEST_CASE("a fresh sample restarts the staleness count, and a NaN in a stale sample is ignored") {
  Supervisor s;
  balance(s);
  SensorFrame late = fresh_frame();
  late.imu.fresh = false;
  late.imu.gyro_radps[0] = NAN;  // not fresh: the loop holds the last valid sample instead
  for (int round = 0; round < 4; ++round) {
    for (uint32_t i = 0; i < s.max_stale_ticks(); ++i) tick(s, late);
    tick(s, fresh_frame());
  }
  CHECK(s.mode() == Mode::kBalance);
}

TEST_CASE("loop overruns fault only when overrun_fault_ticks come in a row") {
  Supervisor s;
  balance(s);
  SensorFrame over = fresh_frame();
  over.overrun = true;
  const uint32_t k = s.params().overrun_fault_ticks;
  // GIVEN bursts of k-1 overruns separated by a clean tick THEN no fault
  for (int round = 0; round < 3; ++round) {
    for (uint32_t i = 0; i + 1 < k; ++i) CHECK(tick(s, over).enable);
    tick(s, fresh_frame());
  }
  CHECK(s.mode() == Mode::kBalance);
  // WHEN k come in a row THEN the k-th tick outputs zero torque
  for (uint32_t i = 0; i + 1 < k; ++i) tick(s, over);
  CHECK(torque_off(tick(s, over)));
  CHECK(s.fault() == FaultCode::kOverrun);
}

TEST_CASE("a non-finite controller torque latches FAULT and is never passed on") {
  Supervisor s;
  balance(s);
  CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kNone, {1.0f, NAN})));
  CHECK(s.fault() == FaultCode::kNonFiniteOutput);
  CHECK(torque_off(tick(s, fresh_frame())));
}

TEST_CASE("a non-finite demand faults even when the allocator has already zeroed the torque") {
  Supervisor s;
  balance(s);
  CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kNone, {0.0f, 0.0f}, -INFINITY)));
  CHECK(s.fault() == FaultCode::kNonFiniteOutput);
}

TEST_CASE("sensor faults are caught in STANDBY too, tilt is not (a parked robot may lean)") {
  Supervisor s;
  boot(s);
  tick(s, fresh_frame(), 1.2f);
  CHECK(s.mode() == Mode::kStandby);
  SensorFrame f = fresh_frame();
  f.wheel[0].driver_fault = true;
  CHECK(torque_off(tick(s, f)));
  CHECK(s.fault() == FaultCode::kMotorDriver);
}

TEST_CASE("FAULT is latched: the cause going away or a balance request does not clear it") {
  Supervisor s;
  balance(s);
  tick(s, fresh_frame(), 0.9f);
  REQUIRE(s.fault() == FaultCode::kTilt);
  for (int i = 0; i < 50; ++i) CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kArm)));
  CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kDisarm)));
  CHECK(s.mode() == Mode::kFault);
  CHECK(s.fault() == FaultCode::kTilt);
}

TEST_CASE("a fault reset is honoured only in FAULT, with the cause gone, and leads to STANDBY") {
  Supervisor s;
  balance(s);
  SensorFrame bad = fresh_frame();
  bad.wheel[1].driver_fault = true;
  tick(s, bad);
  REQUIRE(s.fault() == FaultCode::kMotorDriver);
  // WHEN reset is asked while the driver still reports its error THEN FAULT stays
  CHECK(torque_off(tick(s, bad, 0.0f, ModeRequest::kReset)));
  CHECK(s.mode() == Mode::kFault);
  // WHEN reset is asked with the driver healthy but the robot lying beyond the tilt limit THEN FAULT stays
  tick(s, fresh_frame(), 1.0f, ModeRequest::kReset);
  CHECK(s.mode() == Mode::kFault);
  // WHEN reset is asked with every cause gone THEN STANDBY, torque still off, fault cleared
  CHECK(torque_off(tick(s, fresh_frame(), 0.0f, ModeRequest::kReset)));
  CHECK(s.mode() == Mode::kStandby);
  CHECK(s.fault() == FaultCode::kNone);
  // AND a reset request outside FAULT changes nothing
  tick(s, fresh_frame(), 0.0f, ModeRequest::kReset);
  CHECK(s.mode() == Mode::kStandby);
  tick(s, fresh_frame());
  tick(s, fresh_frame(), 0.0f, ModeRequest::kArm);
  tick(s, fresh_frame(), 0.0f, ModeRequest::kReset);
  CHECK(s.mode() == Mode::kBalance);
}

TEST_CASE("reset() returns to BOOT and forgets the latched fault") {
  Supervisor s;
  balance(s);
  tick(s, fresh_frame(), 1.0f);
  REQUIRE(s.mode() == Mode::kFault);
  s.reset();
  CHECK(s.mode() == Mode::kBoot);
  CHECK(s.fault() == FaultCode::kNone);
}

TEST_CASE("validate names the first bad field") {
  Supervisor::Params p;
  CHECK(p.validate() == nullptr);
  p.boot_fresh_s = 0.0f;
  CHECK(std::string(p.validate()) == "boot_fresh_s");
  p = Supervisor::Params{};
  p.max_stale_s = -0.001f;
  CHECK(std::string(p.validate()) == "max_stale_s");
  p = {};
  p.tilt_limit_rad = NAN;
  CHECK(std::string(p.validate()) == "tilt_limit_rad");
  p = {};
  p.balance_entry_rad = 0.9f;  // beyond the tilt limit: entering BALANCE would fault at once
  CHECK(std::string(p.validate()) == "balance_entry_rad");
  p = {};
  p.overrun_fault_ticks = 0;
  CHECK(std::string(p.validate()) == "overrun_fault_ticks");
  p = {};
  p.disarm_hold_s = -0.1f;
  CHECK(std::string(p.validate()) == "disarm_hold_s");
  p = {};
  p.arm_max_speed_mps = 0.0f;
  CHECK(std::string(p.validate()) == "arm_max_speed_mps");
  p = {};
  p.dt_s = NAN;
  CHECK(std::string(p.validate()) == "dt_s");
}

TEST_CASE("GIVEN the supervisor at 500 Hz WHEN built THEN its durations are the same seconds in its own ticks") {
  Supervisor::Params p;
  p.dt_s = 0.002f;
  p.max_stale_s = 0.006f;
  const Supervisor slow(p);
  CHECK(slow.boot_fresh_ticks() == 5u);
  CHECK(slow.max_stale_ticks() == 3u);
  const Supervisor fast{Supervisor::Params{}};
  CHECK(fast.boot_fresh_ticks() == 10u);
  CHECK(fast.max_stale_ticks() == 5u);
}
