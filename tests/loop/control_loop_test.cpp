#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include "firmware/loop/control_loop.hpp"

using twip::Command;
using twip::ControlLoop;
using twip::ControllerKind;
using twip::ControlOutput;
using twip::FaultCode;
using twip::Mode;
using twip::ModeRequest;
using twip::SensorFrame;

namespace {

constexpr float kG = 9.8f;
constexpr ControllerKind kKinds[] = {ControllerKind::kLqr, ControllerKind::kSmc, ControllerKind::kSmcEpe};

// A robot standing still at pitch theta_b: gravity alone on the accelerometer
// (reads (-g sin th, g cos th) on body x, z), no rotation, encoders parked at `count`.
SensorFrame still_frame(float theta_b = 0.0f, int32_t count = 0) {
  SensorFrame f;
  f.imu.accel_mps2 = {-kG * std::sin(theta_b), 0.0f, kG * std::cos(theta_b)};
  f.imu.fresh = true;
  for (auto& w : f.wheel) {
    w.count = count;
    w.fresh = true;
  }
  return f;
}

Command request(ModeRequest r, ControllerKind kind = ControllerKind::kSmcEpe) {
  Command c;
  c.request = r;
  c.controller = kind;
  return c;
}

// Boots on still frames, asks for BALANCE until the IMU calibration lets the robot arm;
// returns once balancing.
void start_balancing(ControlLoop& loop, const SensorFrame& f, ControllerKind kind) {
  for (int i = 0; i < 50; ++i) loop.step(f, request(ModeRequest::kNone, kind));
  ControlOutput out{};
  for (int i = 0; i < 3000 && !out.telemetry.arm_ready; ++i) out = loop.step(f, request(ModeRequest::kNone, kind));
  REQUIRE(out.telemetry.arm_ready);
  REQUIRE(loop.step(f, request(ModeRequest::kArm, kind)).telemetry.mode == Mode::kBalance);
}

uint32_t bits(float v) { return std::bit_cast<uint32_t>(v); }

// Every output field, floats compared by their bits (NaN == NaN, -0 != +0).
bool identical(const ControlOutput& a, const ControlOutput& b) {
  const auto& p = a.telemetry;
  const auto& q = b.telemetry;
  return bits(a.actuator.torque_nm[0]) == bits(b.actuator.torque_nm[0]) &&
         bits(a.actuator.torque_nm[1]) == bits(b.actuator.torque_nm[1]) &&
         a.actuator.enable == b.actuator.enable && p.mode == q.mode && p.fault == q.fault &&
         bits(p.theta_b_rad) == bits(q.theta_b_rad) && bits(p.dtheta_b_radps) == bits(q.dtheta_b_radps) &&
         bits(p.theta_w_rad) == bits(q.theta_w_rad) && bits(p.dtheta_w_radps) == bits(q.dtheta_w_radps) &&
         bits(p.pos_m) == bits(q.pos_m) && bits(p.pos_ref_m) == bits(q.pos_ref_m) &&
         bits(p.vel_mps) == bits(q.vel_mps) && bits(p.vel_ref_mps) == bits(q.vel_ref_mps) &&
         bits(p.theta_b_ref_rad) == bits(q.theta_b_ref_rad) && bits(p.alpha_hat_rad) == bits(q.alpha_hat_rad) &&
         bits(p.tau_cmd_nm) == bits(q.tau_cmd_nm) && p.saturated == q.saturated;
}

// A busy, reproducible sensor stream: a swaying, rolling robot with sensor dropouts, the
// controller switched every second and a speed command, from a fixed-seed LCG.
struct Stream {
  uint32_t state = 12345u;
  float next() {  // uniform in [-1, 1)
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 8388608.0f - 1.0f;
  }
  SensorFrame frame(int k) {
    const float t = 0.001f * static_cast<float>(k);
    SensorFrame f = still_frame(0.05f * std::sin(3.0f * t), static_cast<int32_t>(400.0f * t));
    f.imu.gyro_radps[1] = 0.15f * std::cos(3.0f * t) + 0.01f * next();
    f.imu.accel_mps2[0] += 0.2f * next();
    f.imu.fresh = next() > -0.9f;
    for (auto& w : f.wheel) {
      w.velocity_radps = 0.3f + 0.05f * next();
      w.fresh = next() > -0.9f;
    }
    return f;
  }
  Command command(int k) const {
    // Calibration (two 1 s windows of fresh IMU samples) is done by k = 2500.
    Command c = request(k == 2500 ? ModeRequest::kArm : ModeRequest::kNone, kKinds[(k / 1000) % 3]);
    c.target_speed_mps = 0.2f;
    return c;
  }
};

}  // namespace

// The swaying stream's spread would read as motion to the IMU calibration: accept it.
ControlLoop::Params swaying_params() {
  ControlLoop::Params p;
  p.calibration.max_gyro_spread_radps = 1.0f;
  p.calibration.max_accel_spread_mps2 = 1.0f;
  return p;
}

TEST_CASE("two loops fed the same frames and commands give bitwise identical outputs, and so does reset()") {
  ControlLoop a{swaying_params()};
  ControlLoop b{swaying_params()};
  Stream sa, sb;
  int differing = 0;
  bool balanced = false;
  for (int k = 0; k < 3000; ++k) {
    const ControlOutput oa = a.step(sa.frame(k), sa.command(k));
    const ControlOutput ob = b.step(sb.frame(k), sb.command(k));
    if (!identical(oa, ob)) ++differing;
    balanced = balanced || oa.actuator.enable;
  }
  CHECK(balanced);  // the stream exercised the controllers, not only STANDBY
  CHECK(differing == 0);
  // WHEN one loop is reset and replayed THEN it repeats the other's first run exactly
  a.reset();
  ControlLoop c{swaying_params()};
  Stream s1, s2;
  differing = 0;
  for (int k = 0; k < 3000; ++k) {
    if (!identical(a.step(s1.frame(k), s1.command(k)), c.step(s2.frame(k), s2.command(k)))) ++differing;
  }
  CHECK(differing == 0);
}

TEST_CASE("an upright robot at rest gets near-zero torque in BALANCE from every controller") {
  for (ControllerKind kind : kKinds) {
    CAPTURE(static_cast<int>(kind));
    ControlLoop loop{ControlLoop::Params{}};
    // GIVEN encoders parked far from zero (the reference must start where the robot stands)
    const SensorFrame f = still_frame(0.0f, 2000000000);
    start_balancing(loop, f, kind);
    float worst_nm = 0.0f;
    ControlOutput out;
    for (int i = 0; i < 2000; ++i) {
      out = loop.step(f, request(ModeRequest::kNone, kind));
      REQUIRE(out.actuator.enable);
      worst_nm = std::fmax(worst_nm, std::fabs(out.actuator.torque_nm[0]) + std::fabs(out.actuator.torque_nm[1]));
    }
    // THEN over 2 s the torque stays within 0.01 N m (0.03 % of the 38 N m budget): the
    // state is exactly the equilibrium, only float rounding may remain
    CHECK(worst_nm < 0.01f);
    CHECK(out.telemetry.mode == Mode::kBalance);
    CHECK(std::fabs(out.telemetry.pos_ref_m - out.telemetry.pos_m) < 1e-3f);
    CHECK(std::fabs(out.telemetry.alpha_hat_rad) < 0.01f);
  }
}

TEST_CASE("a forward lean makes every controller drive the wheels forward") {
  for (ControllerKind kind : kKinds) {
    CAPTURE(static_cast<int>(kind));
    ControlLoop loop{ControlLoop::Params{}};
    start_balancing(loop, still_frame(0.05f), kind);
    // 12 ticks: past the slew ramp (1 N m per tick per motor, at most 9 ticks for the SMC's
    // 16 N m) and before the slope EKF's first 20-tick window closes. A frame held still
    // while leaning is not physical: the EKF would rightly read the unanswered torque as a
    // slope and SmcEpe would lean back.
    ControlOutput out;
    for (int i = 0; i < 12; ++i) out = loop.step(still_frame(0.05f), request(ModeRequest::kNone, kind));
    CHECK(out.telemetry.theta_b_rad == doctest::Approx(0.05f).epsilon(0.02));
    CHECK(out.actuator.torque_nm[0] > 1.0f);
    CHECK(out.actuator.torque_nm[1] == out.actuator.torque_nm[0]);
    CHECK(out.telemetry.tau_cmd_nm > 2.0f);
  }
}

TEST_CASE("the controller is selected per tick by Command::controller") {
  ControlLoop loop{ControlLoop::Params{}};
  start_balancing(loop, still_frame(0.05f), ControllerKind::kLqr);
  float tau[3] = {};
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 40; ++i) tau[k] = loop.step(still_frame(0.05f), request(ModeRequest::kNone, kKinds[k])).telemetry.tau_cmd_nm;
  }
  // LQR: about K1 * 0.05 = 7.8 N m; SMC's law gives a different value for the same state.
  CHECK(tau[0] == doctest::Approx(156.03f * 0.05f).epsilon(0.05));
  CHECK(std::fabs(tau[1] - tau[0]) > 0.5f);
}

TEST_CASE("a NaN sample puts the loop in FAULT with zero torque in the same tick, and it recovers after reset") {
  ControlLoop loop{ControlLoop::Params{}};
  start_balancing(loop, still_frame(0.05f), ControllerKind::kLqr);
  for (int i = 0; i < 30; ++i) loop.step(still_frame(0.05f), request(ModeRequest::kNone, ControllerKind::kLqr));
  SensorFrame bad = still_frame(0.05f);
  bad.imu.gyro_radps[1] = NAN;
  const ControlOutput out = loop.step(bad, Command{});
  CHECK(out.telemetry.mode == Mode::kFault);
  CHECK(out.telemetry.fault == FaultCode::kNonFiniteInput);
  CHECK_FALSE(out.actuator.enable);
  CHECK(out.actuator.torque_nm[0] == 0.0f);
  CHECK(out.actuator.torque_nm[1] == 0.0f);
  // AND the NaN never reached the estimators: the fault resets and balancing resumes cleanly
  CHECK(std::isfinite(out.telemetry.theta_b_rad));
  REQUIRE(loop.step(still_frame(0.0f), request(ModeRequest::kReset)).telemetry.mode == Mode::kStandby);
  // (re-arming waits for a fresh standstill calibration; start_balancing releases, then presses)
  start_balancing(loop, still_frame(0.05f), ControllerKind::kLqr);
  ControlOutput again{};
  for (int i = 0; i < 30; ++i) again = loop.step(still_frame(0.05f), request(ModeRequest::kNone, ControllerKind::kLqr));
  CHECK(again.actuator.enable);
  CHECK(std::isfinite(again.actuator.torque_nm[0]));
  CHECK(again.actuator.torque_nm[0] > 1.0f);
}

TEST_CASE("a motor driver error in BALANCE zeroes the torque in the tick that reports it") {
  ControlLoop loop{ControlLoop::Params{}};
  start_balancing(loop, still_frame(0.05f), ControllerKind::kLqr);
  const Command lqr = request(ModeRequest::kNone, ControllerKind::kLqr);
  for (int i = 0; i < 30; ++i) REQUIRE(loop.step(still_frame(0.05f), lqr).actuator.torque_nm[0] > 1.0f);
  SensorFrame f = still_frame(0.05f);
  f.wheel[1].driver_fault = true;
  const ControlOutput out = loop.step(f, lqr);
  CHECK(out.telemetry.fault == FaultCode::kMotorDriver);
  CHECK_FALSE(out.actuator.enable);
  CHECK(out.actuator.torque_nm[0] == 0.0f);
  CHECK(out.telemetry.tau_cmd_nm == 0.0f);
}

TEST_CASE("a sample that is not fresh is replaced by the last valid one") {
  // GIVEN two balancing loops, one of which gets short dropouts carrying garbage values
  ControlLoop clean{ControlLoop::Params{}};
  ControlLoop gappy{ControlLoop::Params{}};
  const SensorFrame f = still_frame(0.03f, 777);
  start_balancing(clean, f, ControllerKind::kSmc);
  start_balancing(gappy, f, ControllerKind::kSmc);
  int differing = 0;
  for (int k = 0; k < 500; ++k) {
    SensorFrame g = f;
    if (k % 7 < 3) {  // 3 stale ticks in 7, within the 5-tick staleness limit
      g.wheel[k % 2].fresh = false;
      g.wheel[k % 2].count = -123456;
      g.wheel[k % 2].velocity_radps = NAN;
    }
    const ControlOutput a = clean.step(f, Command{});
    const ControlOutput b = gappy.step(g, Command{});
    if (!identical(a, b)) ++differing;
  }
  // THEN the encoder gaps change nothing: at rest the held sample is the true one
  CHECK(differing == 0);
  CHECK(gappy.step(f, Command{}).telemetry.mode == Mode::kBalance);
}

TEST_CASE("the slope EKF is frozen outside BALANCE") {
  ControlLoop loop{ControlLoop::Params{}};
  for (int i = 0; i < 100; ++i) loop.step(still_frame(0.1f), Command{});
  CHECK(loop.step(still_frame(0.1f), Command{}).telemetry.mode == Mode::kStandby);
  CHECK(loop.slope_estimate().status == twip::SlopeUpdateStatus::kFrozen);
  CHECK(loop.slope_estimate().alpha_rad == 0.0f);
}

TEST_CASE("STANDBY reports the measured position as the reference and no torque") {
  ControlLoop loop{ControlLoop::Params{}};
  ControlOutput out;
  for (int i = 0; i < 100; ++i) out = loop.step(still_frame(0.0f, 8192), request(ModeRequest::kNone));
  CHECK(out.telemetry.mode == Mode::kStandby);
  CHECK_FALSE(out.actuator.enable);
  CHECK(out.telemetry.pos_ref_m == out.telemetry.pos_m);
  CHECK(out.telemetry.vel_ref_mps == 0.0f);
}

TEST_CASE("validate accepts the defaults and for_robot, and names a component whose tick differs") {
  ControlLoop::Params p;
  CHECK(p.validate() == nullptr);
  twip::RobotParams heavy;
  heavy.m_b = 40.0f;
  CHECK(ControlLoop::Params::for_robot(heavy, 0.002f).validate() == nullptr);
  p.slope.dt_s = 0.002f;
  REQUIRE(p.validate() != nullptr);
  CHECK(std::string(p.validate()) == "slope.dt_s");
  p = ControlLoop::Params{};
  p.supervisor.tilt_limit_rad = -1.0f;
  CHECK(std::string(p.validate()) == "supervisor");
  p = ControlLoop::Params{};
  p.dt_s = 0.0f;
  CHECK(std::string(p.validate()) == "dt_s");
}

TEST_CASE("GIVEN a loop whose one robot is bad WHEN validated THEN the robot is named") {
  ControlLoop::Params p;
  p.robot.m_b = -1.0f;
  CHECK(std::string(p.validate()) == "robot");
  p = ControlLoop::Params{};
  p.robot.g = 0.0f;  // the IMU calibration and the attitude estimator take their g from it
  CHECK(std::string(p.validate()) == "robot");
}

TEST_CASE("GIVEN a loop built on a robot with 12 cm wheels and a 0.6 m track THEN its estimates and its lean use that robot") {
  twip::RobotParams wide;
  wide.r = 0.12f;
  wide.track_m = 0.6f;
  const ControlLoop::Params p = ControlLoop::Params::for_robot(wide);
  REQUIRE(p.validate() == nullptr);
  // WHEN the wheels spin apart at +-1 rad/s with no IMU sample (the heading takes the wheels' rate)
  {
    ControlLoop loop{p};
    SensorFrame f = still_frame();
    f.imu.fresh = false;
    f.wheel[twip::kLeftWheel].velocity_radps = -1.0f;
    f.wheel[twip::kRightWheel].velocity_radps = 1.0f;
    ControlOutput out;
    for (int i = 0; i < 3; ++i) out = loop.step(f, request(ModeRequest::kNone));
    // THEN the yaw rate is r (dphi_R - dphi_L) / track of this robot (0.4 rad/s; the paper's: 0.428)
    CHECK(out.telemetry.yaw_rate_radps == doctest::Approx(wide.r * 2.0f / wide.track_m).epsilon(1e-6));
  }
  // WHEN it balances with smc-epe on a slope of 0.1 rad given to the loop (Command::slope_override)
  ControlLoop loop{p};
  start_balancing(loop, still_frame(0.0f, 4096), ControllerKind::kSmcEpe);
  Command on_slope = request(ModeRequest::kNone, ControllerKind::kSmcEpe);
  on_slope.slope_override = true;
  on_slope.slope_override_rad = 0.1f;
  const ControlOutput out = loop.step(still_frame(0.0f, 4096 + 1000), on_slope);  // the wheels rolled on
  // THEN the lean reference is eq (27) for this robot, and the position is this robot's r theta_w
  REQUIRE(out.telemetry.mode == Mode::kBalance);
  const float lean = twip::EquilibriumPointEstimator(wide).update(0.1f).theta_b_rad;
  CHECK(out.telemetry.theta_b_ref_rad == lean);
  CHECK(lean != twip::EquilibriumPointEstimator(twip::RobotParams{}).update(0.1f).theta_b_rad);
  CHECK(out.telemetry.pos_m == wide.r * out.telemetry.theta_w_rad);
  CHECK(out.telemetry.theta_w_rad != 0.0f);
}

TEST_CASE("a disarm while driving ramps the reference to rest at the acceleration limit, holds disarm_hold_s, then turns the torque off") {
  ControlLoop::Params p;
  p.supervisor.disarm_hold_s = 0.2f;  // 200 ticks at 1 kHz
  ControlLoop loop{p};
  start_balancing(loop, still_frame(0.0f), ControllerKind::kLqr);
  Command drive = request(ModeRequest::kNone, ControllerKind::kLqr);
  drive.target_speed_mps = 0.3f;
  ControlOutput out;
  for (int i = 0; i < 400; ++i) out = loop.step(still_frame(0.0f), drive);
  REQUIRE(out.telemetry.vel_ref_mps == doctest::Approx(0.3f));
  // WHEN disarm is pressed (one tick) while the operator still asks for 0.3 m/s
  Command disarm = drive;
  disarm.request = ModeRequest::kDisarm;
  out = loop.step(still_frame(0.0f), disarm);
  CHECK(out.telemetry.disarming);
  // THEN the reference slows at max_accel (1 m/s^2: 0.3 s to rest) with the torque on
  int ticks_to_rest = 1;
  while (out.telemetry.vel_ref_mps > 0.0f && ticks_to_rest < 1000) {
    out = loop.step(still_frame(0.0f), drive);
    REQUIRE(out.actuator.enable);
    ++ticks_to_rest;
  }
  CHECK(ticks_to_rest == doctest::Approx(300).epsilon(0.01));
  // AND it is held at rest for 200 ticks, then the torque goes off in STANDBY
  int held = 0;
  while (out.actuator.enable && held < 1000) {
    out = loop.step(still_frame(0.0f), drive);
    ++held;
  }
  CHECK(held == doctest::Approx(200).epsilon(0.01));
  CHECK(out.telemetry.mode == Mode::kStandby);
  CHECK_FALSE(out.telemetry.disarming);
}

TEST_CASE("GIVEN a robot standing still from power-up WHEN the operator waits THEN a press arms only once the IMU "
          "calibration has passed two 1 s windows; an earlier press is refused; a rocked robot never gets ready") {
  SUBCASE("still") {
    ControlLoop loop{ControlLoop::Params{}};
    int ready_at = -1;
    for (int k = 0; k < 3000 && ready_at < 0; ++k) {
      const ControlOutput out = loop.step(still_frame(0.1f), request(ModeRequest::kNone, ControllerKind::kLqr));
      if (out.telemetry.arm_ready) ready_at = k;
      // THEN no torque before calibration
      CHECK_FALSE(out.actuator.enable);
    }
    CHECK(ready_at == 1999);  // the 2000th sample closes the second window
    CHECK(loop.calibration().valid());
    CHECK(loop.step(still_frame(0.1f), request(ModeRequest::kArm, ControllerKind::kLqr)).telemetry.mode == Mode::kBalance);
  }
  SUBCASE("pressed before the calibration is done") {
    ControlLoop loop{ControlLoop::Params{}};
    ControlOutput out{};
    for (int k = 0; k < 1000; ++k) out = loop.step(still_frame(0.1f), request(ModeRequest::kNone, ControllerKind::kLqr));
    REQUIRE(out.telemetry.mode == Mode::kStandby);
    CHECK_FALSE(out.telemetry.arm_ready);
    // WHEN the operator presses and holds arm through the rest of the calibration
    for (int k = 0; k < 2000; ++k) {
      out = loop.step(still_frame(0.1f), request(ModeRequest::kArm, ControllerKind::kLqr));
      CHECK_FALSE(out.actuator.enable);
    }
    // THEN the held press never arms (it was refused and consumed), and a new one does
    CHECK(out.telemetry.mode == Mode::kStandby);
    CHECK(loop.calibration().valid());
    loop.step(still_frame(0.1f), request(ModeRequest::kNone, ControllerKind::kLqr));
    CHECK(loop.step(still_frame(0.1f), request(ModeRequest::kArm, ControllerKind::kLqr)).telemetry.mode == Mode::kBalance);
  }
  SUBCASE("rocked on the stand") {
    ControlLoop loop{ControlLoop::Params{}};
    ControlOutput out{};
    for (int k = 0; k < 5000; ++k) {
      SensorFrame f = still_frame(0.1f);
      f.imu.gyro_radps[1] = 0.1f * std::sin(0.01f * static_cast<float>(k));
      out = loop.step(f, request(ModeRequest::kNone, ControllerKind::kLqr));
      CHECK_FALSE(out.telemetry.arm_ready);
    }
    CHECK(out.telemetry.mode == Mode::kStandby);
    CHECK(loop.calibration().status == twip::ImuCalibrationStatus::kMotion);
  }
}
