// The firmware's ControlLoop balancing the simulated robot (plant + sensor models), issue 3's
// closed-loop targets. The robot is held still (the plant is not stepped) until the loop has
// booted and accepted the BALANCE request: release time is t = 0.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "firmware/loop/control_loop.hpp"
#include "sim_host/plant/sensors/sensor_suite.hpp"
#include "sim_host/plant/twip_plant.hpp"

using twip::ControlLoop;
using twip::ControllerKind;
using twip::ControlOutput;
using twip::Mode;
using twip::ModeRequest;
using twip::sim::PlantConfig;
using twip::sim::PlantState;
using twip::sim::SensorSuite;
using twip::sim::TwipPlant;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct ClosedLoop {
  PlantConfig config;
  TwipPlant plant;
  SensorSuite sensors;
  ControlLoop loop;
  twip::Command command;
  twip::SensorFrame frame{};
  ControlOutput out{};

  ClosedLoop(const PlantConfig& c, double x0_m, const PlantState& s0, ControllerKind kind,
             const SensorSuite::Params& sensor_params = SensorSuite::Params{})
      : config(c), plant(c, x0_m, s0), sensors(sensor_params, 1), loop(loop_params()) {
    command.controller = kind;
    for (int i = 0; i < 200 && out.telemetry.mode != Mode::kStandby; ++i) tick_held();
    REQUIRE(out.telemetry.mode == Mode::kStandby);
    // Arming waits for the IMU's standstill calibration (two 1 s windows): the operator
    // presses once the status says a press arms.
    for (int i = 0; i < 3000 && !out.telemetry.arm_ready; ++i) tick_held();
    REQUIRE(out.telemetry.arm_ready);
    command.request = ModeRequest::kArm;
    tick_held();
    REQUIRE(out.telemetry.mode == Mode::kBalance);
    command.request = ModeRequest::kNone;
  }

  ControlLoop::Params loop_params() const {
    ControlLoop::Params p = ControlLoop::Params::for_robot(twip::RobotParams{});
    // The loop must decode the counts the encoder model produces.
    p.odometry.counts_per_rev = sensors.params().wheel.counts_per_rev;
    return p;
  }
  void tick_held() {
    frame = sensors.update(plant.state(), plant.kinematics());
    out = loop.step(frame, command);
  }
  // One control tick; the applied torque is held over the plant's tick.
  void tick() {
    tick_held();
    plant.step({out.actuator.torque_nm[0], out.actuator.torque_nm[1]});
  }
  double speed_mps() const { return config.robot.r * plant.state().dtheta_w; }
};

struct Settling {
  double time_s;      // last time after release the robot was outside the band
  int counter_wraps;  // ticks at which the left encoder count wrapped (either way)
};

// The band is |theta_b| < 0.01 rad and |velocity error| < 0.01 m/s; the run is 8 s, so a
// time below the deadline means the robot entered the band and stayed in it.
Settling settle(ControllerKind kind, const SensorSuite::Params& sensor_params = SensorSuite::Params{}) {
  PlantConfig c;  // flat ground, paper robot, 19 N m motors
  PlantState s0;
  s0.theta_b = 0.2;
  ClosedLoop cl(c, 0.0, s0, kind, sensor_params);
  double last_out_s = 0.0;
  double max_tilt = 0.0;
  int wraps = 0;
  for (int k = 1; k <= 8000; ++k) {
    const int32_t count_before = cl.frame.wheel[0].count;
    cl.tick();
    // A wrap is a step of more than half the counter's range between consecutive samples.
    if (std::llabs(static_cast<long long>(cl.frame.wheel[0].count) - count_before) > INT32_MAX) ++wraps;
    REQUIRE(cl.out.telemetry.mode == Mode::kBalance);
    const double vel_err = cl.speed_mps() - static_cast<double>(cl.out.telemetry.vel_ref_mps);
    max_tilt = std::fmax(max_tilt, std::fabs(cl.plant.state().theta_b));
    if (std::fabs(cl.plant.state().theta_b) >= 0.01 || std::fabs(vel_err) >= 0.01) last_out_s = 0.001 * k;
  }
  std::printf("closed loop: controller %d settles after %.3f s (max |theta_b| %.3f rad)\n",
              static_cast<int>(kind), last_out_s, max_tilt);
  return {last_out_s, wraps};
}

double settling_time(ControllerKind kind) { return settle(kind).time_s; }

}  // namespace

TEST_CASE("released at theta_b = 0.2 rad on flat ground, LQR settles within 3 s") {
  // THEN |theta_b| < 0.01 rad and |velocity error| < 0.01 m/s from 3 s on
  CHECK(settling_time(ControllerKind::kLqr) < 3.0);
}

TEST_CASE("the encoder counters wrapping through INT32_MAX during the run change nothing") {
  // GIVEN both counters start 647 counts (0.25 rad of wheel) below the wrap and the robot rolls back
  // and forth over it while settling
  SensorSuite::Params sensors;
  sensors.wheel.initial_count = INT32_MAX - 647;
  const Settling s = settle(ControllerKind::kLqr, sensors);
  CHECK(s.counter_wraps >= 2);
  CHECK(s.time_s < 3.0);
}

TEST_CASE("released at theta_b = 0.2 rad on flat ground, SMC and SMC+EPE settle within 6 s") {
  CHECK(settling_time(ControllerKind::kSmc) < 6.0);
  CHECK(settling_time(ControllerKind::kSmcEpe) < 6.0);
}

TEST_CASE("driving onto a 10 deg ramp, SMC+EPE's slope estimate is within 0.5 deg of it 2 s later") {
  // GIVEN level ground up to x = 1 m, then a 10 deg ramp, and a 0.3 m/s run from x = 0
  PlantConfig c;
  c.terrain.kind = twip::sim::TerrainKind::kPiecewise;
  const double ramp = 10.0 * kPi / 180.0;
  c.terrain.points = {{-1.0, 0.0}, {1.0, 0.0}, {12.0, 11.0 * std::tan(ramp)}};
  ClosedLoop cl(c, 0.0, PlantState{}, ControllerKind::kSmcEpe);
  cl.command.target_speed_mps = 0.3f;
  double ramp_start_s = -1.0;
  double worst_deg = 0.0;
  double error_at_2s_deg = 0.0;
  for (int k = 1; k <= 12000; ++k) {
    cl.tick();
    REQUIRE(cl.out.telemetry.mode == Mode::kBalance);
    const double t = 0.001 * k;
    const double alpha = cl.plant.kinematics().alpha_rad;
    if (ramp_start_s < 0.0 && alpha > 0.5 * ramp) ramp_start_s = t;
    if (ramp_start_s < 0.0) continue;
    const double err_deg = std::fabs(static_cast<double>(cl.out.telemetry.alpha_hat_rad) - alpha) * 180.0 / kPi;
    if (t >= ramp_start_s + 2.0 && t < ramp_start_s + 2.001) error_at_2s_deg = err_deg;
    if (t >= ramp_start_s + 2.0 && t <= ramp_start_s + 5.0) worst_deg = std::fmax(worst_deg, err_deg);
    if (t > ramp_start_s + 5.0) break;
  }
  std::printf("closed loop: ramp reached at %.3f s, slope error 2 s later %.3f deg, worst over 2..5 s %.3f deg\n",
              ramp_start_s, error_at_2s_deg, worst_deg);
  REQUIRE(ramp_start_s > 0.0);
  // THEN from 2 s after the ramp starts (and for the 3 s after that) the estimate is within 0.5 deg
  CHECK(error_at_2s_deg < 0.5);
  CHECK(worst_deg < 0.5);
}

TEST_CASE("GIVEN SMC driving at 0.3 m/s on flat ground WHEN a 0.05 rad/s gyro offset appears after release THEN "
          "the runaway monitor latches FAULT (kRunaway) and the torque goes off before the robot runs away") {
  PlantConfig c;
  PlantState s0;
  ClosedLoop cl(c, 0.0, s0, ControllerKind::kSmc);
  cl.command.target_speed_mps = 0.3f;
  double max_speed = 0.0;
  int fault_tick = -1;
  for (int k = 1; k <= 30000 && fault_tick < 0; ++k) {
    // A step of the gyro's offset at 1 s (a thermal shift the standstill calibration never saw).
    cl.frame = cl.sensors.update(cl.plant.state(), cl.plant.kinematics());
    if (k > 1000) cl.frame.imu.gyro_radps[1] += 0.05f;
    cl.out = cl.loop.step(cl.frame, cl.command);
    cl.plant.step({cl.out.actuator.torque_nm[0], cl.out.actuator.torque_nm[1]});
    max_speed = std::fmax(max_speed, std::fabs(cl.speed_mps()));
    if (cl.out.telemetry.mode == Mode::kFault) fault_tick = k;
  }
  std::printf("runaway: FAULT %d (cause %d, disagreement %.3f rad) at %.3f s, max |v| %.2f m/s, true tilt %.3f rad\n",
              static_cast<int>(cl.out.telemetry.fault), static_cast<int>(cl.loop.runaway().cause),
              cl.loop.runaway().attitude_disagreement_rad, 0.001 * fault_tick, max_speed, cl.plant.state().theta_b);
  REQUIRE(fault_tick > 0);
  CHECK(cl.out.telemetry.fault == twip::FaultCode::kRunaway);
  CHECK(cl.loop.runaway().tripped());
  CHECK_FALSE(cl.out.actuator.enable);
  // AND it tripped while the robot was still upright (the tilt limit would never have: it reads the estimate)
  CHECK(std::fabs(cl.plant.state().theta_b) < 0.3);
  CHECK(max_speed < 2.0);  // the monitor's 1.5 m/s for 0.5 s, plus what builds up in that time
}

TEST_CASE("GIVEN SMC on a body 40 % shorter than its model WHEN it stalls at the foot of a 0.35 rad ramp THEN the "
          "runaway monitor stops it where it stands, balancing (it fell when the stop was torque off); a disarm ends it") {
  PlantConfig c;
  c.robot.l_c *= 0.6;  // the plant only: the firmware keeps the nominal robot
  c.terrain.kind = twip::sim::TerrainKind::kPiecewise;
  c.terrain.points = {{-1.0, 0.0}, {1.0, 0.0}, {12.0, 11.0 * std::tan(0.35)}};
  ClosedLoop cl(c, 0.0, PlantState{}, ControllerKind::kSmc);
  cl.command.target_speed_mps = 0.3f;
  int hold_tick = -1;
  double hold_pos_m = 0.0;
  for (int k = 1; k <= 30000; ++k) {
    cl.tick();
    REQUIRE(cl.out.telemetry.mode == Mode::kBalance);
    if (hold_tick < 0 && cl.out.telemetry.tracking_hold) {
      hold_tick = k;
      hold_pos_m = cl.out.telemetry.pos_m;
    }
  }
  const double pos_m = cl.config.robot.r * cl.plant.state().theta_w;
  std::printf("tracking hold at %.3f s (x = %.3f m, hold cause %d), at 30 s x = %.3f m, tilt %.3f rad\n",
              0.001 * hold_tick, cl.plant.kinematics().x_m, static_cast<int>(cl.loop.runaway().hold_cause), pos_m,
              cl.plant.state().theta_b);
  REQUIRE(hold_tick > 0);
  CHECK(cl.loop.runaway().hold_cause == twip::RunawayCause::kPositionError);
  // THEN 20 s later it still balances with the torque on, at rest where it stopped, whatever the stick says
  CHECK(cl.out.telemetry.tracking_hold);
  CHECK(cl.out.actuator.enable);
  CHECK(cl.out.telemetry.vel_ref_mps == 0.0f);
  CHECK(cl.command.target_speed_mps == 0.3f);
  CHECK(std::fabs(cl.plant.state().theta_b) < 0.5);
  CHECK(std::fabs(cl.out.telemetry.pos_m - hold_pos_m) < 0.5);
  // WHEN the operator disarms THEN it goes to STANDBY (torque off: the operator catches it)
  cl.command.request = ModeRequest::kDisarm;
  for (int k = 0; k < 3000 && cl.out.telemetry.mode == Mode::kBalance; ++k) cl.tick();
  CHECK(cl.out.telemetry.mode == Mode::kStandby);
  CHECK_FALSE(cl.out.telemetry.tracking_hold);
  CHECK_FALSE(cl.out.actuator.enable);
}

TEST_CASE("the runaway monitor stays quiet on a nominal run: lqr-epe 20 s at 1.0 m/s on flat ground") {
  PlantConfig c;
  PlantState s0;
  ClosedLoop cl(c, 0.0, s0, ControllerKind::kLqrEpe);
  cl.command.target_speed_mps = 1.0f;
  for (int k = 1; k <= 20000; ++k) {
    cl.tick();
    REQUIRE(cl.out.telemetry.mode == Mode::kBalance);
  }
  CHECK(cl.speed_mps() == doctest::Approx(1.0).epsilon(0.05));
}
